// Loading models into eldyn._eldyn: files by format and text in a named format (what pickling
// rebuilds from), the loader options of a Python call, and what this build supports (MJCF, the
// kernel variants).
#include <cctype>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include "common.hpp"

namespace eldyn::python {

namespace {

// the text of a file (empty when it cannot be read: the loader has reported that already)
std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// the format of its name ("urdf", "mjcf", "dh_yaml"; anything else: unknown)
ModelFormat format_of(const std::string& name) {
  for (ModelFormat f : {ModelFormat::urdf, ModelFormat::mjcf, ModelFormat::dh_yaml})
    if (name == to_string(f)) return f;
  return ModelFormat::unknown;
}

// The loader options of a Python call as the C++ loaders take them.
struct Loading {
  LoadOptions load;  ///< URDF, MJCF and build options
  DhOptions dh;      ///< DH table options
  /// gravity to set after loading: the formats whose loader has no option for it (not URDF)
  std::optional<Eigen::Vector3d> gravity_after;
};

// an option of the dict, None when absent
py::object option(const py::dict& o, const char* key) {
  return o.contains(key) ? py::object(o[key]) : py::object(py::none());
}

// an option for some formats only, given for another
void refuse(const py::dict& o, const char* key, const char* kind, const std::string& format) {
  if (!option(o, key).is_none())
    throw ArgumentError(std::string(key) + ": a " + kind + " option (the model is " + format + ")");
}

// The loader options of a Python call (keys checked by eldyn.load) as the C++ structs, checked
// against the format by the library (LoadOptions::check, the rules the CLI and load_model
// apply); the DH table's own options, which LoadOptions does not carry, are checked here.
Loading loader_options(const py::dict& o, const std::string& format) {
  Loading l;
  BuildOptions& build = l.load.build;
  if (!option(o, "allow_nonphysical_inertia").is_none())
    build.allow_nonphysical_inertia = option(o, "allow_nonphysical_inertia").cast<bool>();
  if (!option(o, "ignore_friction").is_none())
    build.ignore_friction = option(o, "ignore_friction").cast<bool>();
  UrdfOptions& urdf = l.load.urdf;
  // root and tips: the URDF loader's for URDF, else the MJCF loader's (a DH table refuses them)
  std::string& root = format == "urdf" ? urdf.root : l.load.mjcf.root;
  std::vector<std::string>& tips = format == "urdf" ? urdf.tips : l.load.mjcf.tips;
  if (!option(o, "root").is_none()) root = option(o, "root").cast<std::string>();
  if (!option(o, "tips").is_none()) tips = option(o, "tips").cast<std::vector<std::string>>();
  if (!option(o, "locked_joints").is_none()) {
    urdf.locked_joints = option(o, "locked_joints").cast<std::map<std::string, double>>();
    l.load.mjcf.locked_joints = urdf.locked_joints;
  }
  // $(find NAME) and $(arg NAME) of a .xacro file (unused by the other formats, as on the
  // command line)
  if (!option(o, "packages").is_none())
    l.load.xacro.packages = option(o, "packages").cast<std::map<std::string, std::string>>();
  if (!option(o, "xacro_args").is_none())
    l.load.xacro.args = option(o, "xacro_args").cast<std::map<std::string, std::string>>();
  // root, tips and locked joints: URDF and MJCF
  l.load.check(format_of(format), "");
  // gravity: the URDF loader's option, set after loading for the others
  if (!option(o, "gravity").is_none()) {
    urdf.gravity = vector3("gravity", option(o, "gravity"));
    if (format != "urdf") l.gravity_after = urdf.gravity;
  }
  urdf.build = l.load.mjcf.build = l.dh.build = build;
  // the DH table's own options, refused for URDF and MJCF (an unknown format is the caller's)
  if (format == "dh_yaml") {
    if (!option(o, "include_rotor_inertia").is_none())
      l.dh.include_rotor_inertia = option(o, "include_rotor_inertia").cast<bool>();
    if (!option(o, "include_friction").is_none())
      l.dh.include_friction = option(o, "include_friction").cast<bool>();
  } else if (format == "urdf" || format == "mjcf") {
    refuse(o, "include_rotor_inertia", "DH", format);
    refuse(o, "include_friction", "DH", format);
  }
  return l;
}

// the model from text in a format
Model load_text(const std::string& text, const std::string& format, const std::string& source,
                const py::dict& o) {
  const Loading l = loader_options(o, format);
  Model m = [&] {
    if (format == "urdf") return load_urdf_string(text, l.load.urdf, source);
    if (format == "dh_yaml") return load_dh_yaml_string(text, l.dh, source);
    if (format == "mjcf") return load_mjcf_string(text, l.load.mjcf, source);
    throw ArgumentError("format: expected 'urdf', 'mjcf' or 'dh_yaml', got '" + format + "'");
  }();
  if (l.gravity_after) return m.with_gravity(*l.gravity_after);
  return m;
}

// a .xacro file (by its extension, as load_model tells it)
bool is_xacro(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".xacro";
}

// the model of a file (the C++ file loaders, so that messages and includes are theirs), with its
// text for pickling: for a .xacro file the URDF it expands to (a worker has neither its includes
// nor its packages), without the xacro options
PyModel load_file(const std::string& path, const py::dict& o) {
  const std::string format = to_string(model_format(path));
  if (format == "unknown") load_model(path);  // throws the loader's ModelError
  const Loading l = loader_options(o, format);
  if (is_xacro(path)) {
    const std::string urdf = expand_xacro(path, l.load.xacro);
    Model m = load_urdf_string(urdf, l.load.urdf, path);
    py::dict kept;
    for (const auto& [key, value] : o)
      if (key.cast<std::string>() != "packages" && key.cast<std::string>() != "xacro_args")
        kept[key] = value;
    return PyModel(std::move(m), format, urdf, kept);
  }
  Model m = format == "dh_yaml" ? load_dh_yaml(path, l.dh) : load_model(path, l.load);
  if (l.gravity_after) m = m.with_gravity(*l.gravity_after);
  return PyModel(std::move(m), format, read_text(path), o);
}

}  // namespace

// loading (eldyn._load, _load_string: eldyn.load and pickling call them), formats, the build
void bind_io(py::module_& m) {
  m.def(
      "_load",
      [](const std::string& path, const py::dict& o) {
        return std::make_shared<PyModel>(load_file(path, o));
      },
      py::arg("path"), py::arg("options"));
  m.def(
      "_load_string",
      [](const py::bytes& text, const std::string& format, const std::string& source,
         const py::dict& o) {
        const std::string t = text;
        return std::make_shared<PyModel>(load_text(t, format, source, o), format, t, o);
      },
      py::arg("text"), py::arg("format"), py::arg("source"), py::arg("options"));
  m.def(
      "model_format", [](const std::string& path) { return to_string(model_format(path)); },
      py::arg("path"), "'urdf', 'mjcf', 'dh_yaml' or 'unknown': the format of a file.");
  // what this build supports
  m.def("mjcf_supported", &mjcf_supported, "True when this build reads MJCF (MuJoCo).");
  m.def("kernel_variant", &kernel_variant,
        "The kernel variant this process runs ('x86-64-v4', ...).");
  m.def("kernel_variants", &kernel_variants, "Every kernel variant compiled into the library.");
}

}  // namespace eldyn::python
