#include <eldyn/error.hpp>
#include <eldyn/io/load.hpp>
#include <filesystem>

namespace eldyn {

ModelFormat model_format(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".urdf" || ext == ".xml") return ModelFormat::urdf;
  if (ext == ".yaml" || ext == ".yml") return ModelFormat::dh_yaml;
  return ModelFormat::unknown;
}

Model load_model(const std::string& path, const LoadOptions& options) {
  switch (model_format(path)) {
    case ModelFormat::urdf: {
      UrdfOptions u = options.urdf;
      u.build = options.build;
      return load_urdf(path, u);
    }
    case ModelFormat::dh_yaml: {
      DhOptions d;
      d.build = options.build;
      return load_dh_yaml(path, d);
    }
    case ModelFormat::unknown:
      break;
  }
  throw ModelError(path + ": unknown model format '" +
                   std::filesystem::path(path).extension().string() +
                   "' (eldyn reads URDF: .urdf, .xml; DH tables in YAML: .yaml, .yml)");
}

}  // namespace eldyn
