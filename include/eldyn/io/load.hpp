// Loading a Model from any supported file, chosen by extension and, for .xml, by the root
// element: .urdf and .xml with <robot> (URDF), .mjcf and .xml with <mujoco> (MJCF),
// .yaml / .yml (DH table). SDF (.sdf, .xml with <sdf>) is not read.
#pragma once

#include <eldyn/io/dh.hpp>
#include <eldyn/io/mjcf.hpp>
#include <eldyn/io/urdf.hpp>

namespace eldyn {

/// The formats eldyn reads.
enum class ModelFormat {
  urdf,     ///< .urdf, .xml whose root element is <robot>
  mjcf,     ///< .mjcf, .xml whose root element is <mujoco> (MuJoCo's XML; docs/formats.md)
  dh_yaml,  ///< .yaml, .yml: a standard or modified DH table (docs/formats.md)
  unknown,  ///< any other extension, an .xml with another root element or that cannot be read
};

/// The format of the file at `path`, from its extension (case-insensitive); an .xml file is
/// opened and its root element decides. Throws nothing.
ELDYN_API ModelFormat model_format(const std::string& path);

struct LoadOptions {
  UrdfOptions urdf;  ///< root, tips, locked joints (URDF only)
  MjcfOptions mjcf;  ///< locked joints (MJCF only)
  BuildOptions build;
};

/// Loads the file in its format (model_format). Throws ModelError naming the file when it is
/// missing, not a regular file, larger than 64 MiB, unreadable, of an unknown format (SDF
/// included) or bad.
ELDYN_API Model load_model(const std::string& path, const LoadOptions& options = {});

}  // namespace eldyn
