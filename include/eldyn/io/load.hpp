// Loading a Model from any supported file, chosen by extension: .urdf / .xml (URDF),
// .yaml / .yml (DH table).
#pragma once

#include <eldyn/io/dh.hpp>
#include <eldyn/io/urdf.hpp>

namespace eldyn {

/// The formats eldyn reads, told by the file name's extension (case-insensitive).
enum class ModelFormat {
  urdf,     ///< .urdf, .xml
  dh_yaml,  ///< .yaml, .yml: a standard or modified DH table (docs/formats.md)
  unknown,
};

/// The format of the file at `path`, from its extension alone (the file is not opened).
ELDYN_API ModelFormat model_format(const std::string& path);

struct LoadOptions {
  UrdfOptions urdf;  ///< root, tips, locked joints (URDF only)
  BuildOptions build;
};

/// Loads the file in its format (model_format). Throws ModelError naming the file when it is
/// missing, not a regular file, larger than 64 MiB, unreadable, of an unknown format or bad.
ELDYN_API Model load_model(const std::string& path, const LoadOptions& options = {});

}  // namespace eldyn
