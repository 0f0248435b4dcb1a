// Loading a model file by its format (io/load.hpp), and which options each format takes.
#include <eldyn/error.hpp>
#include <eldyn/io/load.hpp>
#include <filesystem>
#include <string>

#include "file.hpp"

namespace eldyn {
namespace {

const char* const kFormatsRead =
    "eldyn reads URDF (.urdf, .xml with <robot>, and xacro: .xacro), MJCF (.xml with <mujoco>, "
    ".mjcf) and DH tables in YAML (.yaml, .yml)";

// The extension of `path`, lower case, with its dot.
std::string extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

// The format an XML document's root element names.
ModelFormat xml_format(const std::string& root) {
  if (root == "robot") return ModelFormat::urdf;
  if (root == "mujoco") return ModelFormat::mjcf;
  return ModelFormat::unknown;
}

[[noreturn]] void not_read(const std::string& path, const std::string& what) {
  throw ModelError(path + ": " + what + "; " + kFormatsRead);
}

Model load_urdf_text(const std::string& text, const std::string& path, const LoadOptions& options) {
  UrdfOptions u = options.urdf;
  u.build = options.build;
  return load_urdf_string(text, u, path);
}

// a .xacro file expanded to URDF text, its messages in the options' vocabulary
std::string expand(const std::string& path, const LoadOptions& options) {
  XacroOptions x = options.xacro;
  x.vocabulary = options.build.vocabulary;
  return expand_xacro(path, x);
}

Model load_mjcf_file(const std::string& path, const LoadOptions& options) {
  MjcfOptions m = options.mjcf;
  m.build = options.build;
  return load_mjcf(path, m);
}

// root and tips given for a model of another format, in the library's words
void refuse_urdf_options(const LoadOptions& o, ModelFormat format) {
  const std::string is = " (the model is " + to_string(format) + ")";
  if (!o.urdf.root.empty()) throw ArgumentError("root: a URDF option" + is);
  if (!o.urdf.tips.empty()) throw ArgumentError("tips: a URDF option" + is);
}

// An .xml file: its root element says which format it is.
Model load_xml(const std::string& path, const LoadOptions& options) {
  const std::string text = detail::read_model_file(path);
  const std::string root = detail::xml_root_element(text);
  options.check(xml_format(root), path);
  switch (xml_format(root)) {
    case ModelFormat::urdf:
      return load_urdf_text(text, path, options);
    case ModelFormat::mjcf:
      return load_mjcf_file(path, options);
    default:
      break;
  }
  if (root == "sdf") not_read(path, "SDF is not read");
  if (root.empty()) not_read(path, "not an XML model file (no root element)");
  not_read(path, "the XML root element <" + root + "> is neither <robot> nor <mujoco>");
}

}  // namespace

std::string to_string(ModelFormat format) {
  switch (format) {
    case ModelFormat::urdf:
      return "urdf";
    case ModelFormat::mjcf:
      return "mjcf";
    case ModelFormat::dh_yaml:
      return "dh_yaml";
    case ModelFormat::unknown:
      break;
  }
  return "unknown";
}

void LoadOptions::check(ModelFormat format, const std::string& source) const {
  // an unknown format is refused by the loader, whatever the options
  if (format == ModelFormat::urdf || format == ModelFormat::unknown) return;
  const bool cuts =
      !urdf.root.empty() || !urdf.tips.empty() || !mjcf.root.empty() || !mjcf.tips.empty();
  const bool locks = !urdf.locked_joints.empty() || !mjcf.locked_joints.empty();
  if (build.vocabulary == Vocabulary::command_line) {
    // DH tables take none of --root, --tip and --lock; URDF and MJCF all three
    if (format == ModelFormat::dh_yaml && (cuts || locks))
      throw ArgumentError(source + ": --root, --tip and --lock apply to URDF and MJCF models only");
    return;
  }
  // MJCF has its own root and tips (mjcf.root, mjcf.tips)
  refuse_urdf_options(*this, format);
  if (format != ModelFormat::dh_yaml) return;
  if (!mjcf.root.empty())
    throw ArgumentError("root: a URDF and MJCF option (the model is a DH table)");
  if (!mjcf.tips.empty())
    throw ArgumentError("tips: a URDF and MJCF option (the model is a DH table)");
  if (locks) throw ArgumentError("locked_joints: a URDF and MJCF option (the model is a DH table)");
}

ModelFormat model_format(const std::string& path) {
  const std::string ext = extension(path);
  if (ext == ".urdf" || ext == ".xacro") return ModelFormat::urdf;
  if (ext == ".mjcf") return ModelFormat::mjcf;
  if (ext == ".yaml" || ext == ".yml") return ModelFormat::dh_yaml;
  if (ext != ".xml") return ModelFormat::unknown;
  try {
    return xml_format(detail::xml_root_element(detail::read_model_file(path)));
  } catch (const std::exception&) {  // missing, not a regular file, unreadable
    return ModelFormat::unknown;
  }
}

Model load_model(const std::string& path, const LoadOptions& options) {
  const std::string ext = extension(path);
  if (ext == ".xml") return load_xml(path, options);
  if (ext == ".sdf") not_read(path, "SDF is not read");
  const ModelFormat format = model_format(path);
  options.check(format, path);
  switch (format) {
    case ModelFormat::urdf:
      return load_urdf_text(ext == ".xacro" ? expand(path, options) : detail::read_model_file(path),
                            path, options);
    case ModelFormat::mjcf:
      return load_mjcf_file(path, options);
    case ModelFormat::dh_yaml: {
      DhOptions d;
      d.build = options.build;
      return load_dh_yaml(path, d);
    }
    case ModelFormat::unknown:
      break;
  }
  not_read(path, "unknown model format '" + std::filesystem::path(path).extension().string() + "'");
}

}  // namespace eldyn
