// Loading a Model from any supported file, chosen by extension: .urdf / .xml (URDF),
// .yaml / .yml (DH table).
#pragma once

#include <eldyn/io/dh.hpp>
#include <eldyn/io/urdf.hpp>

namespace eldyn {

struct LoadOptions {
  UrdfOptions urdf;  ///< root, tips, locked joints (URDF only)
  BuildOptions build;
};

/// Throws ModelError naming the file when it is missing, unreadable, of an unknown kind or bad.
ELDYN_API Model load_model(const std::string& path, const LoadOptions& options = {});

}  // namespace eldyn
