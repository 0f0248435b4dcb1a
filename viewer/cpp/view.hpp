// The page of `eldyn view` (private to the tool and the Python module): one self-contained
// HTML file showing a model and, optionally, a run. Every pose in it comes from eldyn's forward
// kinematics (include/eldyn/kinematics.hpp); the page (viewer/src/, bundled at build time) only
// places what it is given. docs/view.md.
//
// Errors are std::invalid_argument with one line "<file>: <problem>" (a mesh that cannot be
// read, an unknown package, a run whose columns do not match the model): exit code 2 in the
// tool, ValueError in Python.
#pragma once

#include <Eigen/Core>
#include <eldyn/eldyn.hpp>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace eldyn::view {

/// One piece of visual geometry, fixed to a body (or the root, body -1).
struct Visual {
  int body = -1;                 ///< eldyn body, -1 = root
  Pose pose = Pose::Identity();  ///< the shape's frame in the body frame
  std::string type;              ///< box, cylinder, sphere, capsule, ellipsoid, mesh
  std::vector<double> size;      ///< box: 3 full sides; cylinder, capsule: radius,
                                 ///< length; sphere: radius; ellipsoid: 3 radii
  int mesh = -1;                 ///< index in Geometry::meshes (type mesh)
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();  ///< of a mesh
  std::optional<Eigen::Vector4d> color;             ///< rgba; none: the mesh's own
};

/// A mesh file embedded in the page: its bytes in base64 (stl, dae, obj), or MuJoCo's compiled
/// vertices (float32 x 3) and triangles (int32 x 3) in base64 (raw).
struct Mesh {
  std::string name, format, data, vertices, faces;
};

/// What the page draws for a model.
struct Geometry {
  std::vector<Visual> visuals;
  std::vector<Mesh> meshes;
};

/// How the model's files are found and what is left out.
struct Options {
  std::map<std::string, std::string> packages;  ///< package://NAME/... -> DIR (--package)
  bool meshes = true;                           ///< false: mesh visuals left out (--no-meshes)
  std::string
      urdf_text;  ///< the URDF the model was read from (an expanded .xacro); empty: the file
};

/// A run: the CSV's columns (by name) and values, column by column (columns x samples).
struct Run {
  std::string path;
  std::vector<std::string> columns;
  std::vector<std::vector<double>> values;
  int t = -1;          ///< the column of t
  std::vector<int> q;  ///< (n) the column of q_<joint> for each coordinate
};

/// The URDF's <visual> elements of the links the model keeps, on their eldyn bodies
/// (visuals_urdf.cpp). Meshes are read (unless options.meshes is false) and embedded.
Geometry urdf_geometry(const Model& model, const std::string& path, const Options& options);

/// The geoms of the MJCF file (groups 0-2, as MuJoCo's viewer shows) from MuJoCo's compiled
/// model, meshes as MuJoCo compiled them (visuals_mjcf.cpp). Empty without MuJoCo or when
/// MuJoCo cannot compile the file alone (the model reader mends what it lacks).
Geometry mjcf_geometry(const Model& model, const std::string& path, const Options& options);

/// The links drawn as cylinders between the joint frames, and each joint as a short cylinder
/// along its axis (visuals_links.cpp): DH tables and files without visuals.
Geometry link_geometry(const Model& model);

/// A characteristic length of the model: the farthest frame origin from the root at q = 0, at
/// least 0.2 m (the size of the axes, the camera's distance).
double length_scale(const Model& model);

/// Reads a run CSV and checks it against the model: a `t` column, a `q_<joint>` column for every
/// coordinate and none for another joint, numbers everywhere, t increasing (run.cpp).
Run read_run(const std::string& path, const Model& model);

/// The whole page (page.cpp). `model_path` is the file the model was read from.
std::string page(const Model& model, const std::string& model_path, const Options& options,
                 const Run* run = nullptr);

/// True when this build embeds the page's script (Node.js and the npm modules were there).
bool available();
/// Why it does not, one line (empty when it does).
std::string unavailable_reason();
/// The bundled script (viewer/src/ bundled by esbuild).
const char* bundle();

/// Base64 of bytes (encode.cpp).
std::string base64(const void* bytes, size_t size);

}  // namespace eldyn::view
