// URDF <visual> elements (urdfdom reads them) on eldyn's bodies: each URDF link is a frame of
// the model, attached to a body with a fixed pose (links welded by fixed joints are merged into
// the body they hang from), so a visual sits at pose(link frame) * <visual><origin> in its body.
// Meshes are resolved (package://NAME/... by --package NAME=DIR or an enclosing directory named
// NAME; file:// and relative paths next to the file) and embedded in base64.
#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "view.hpp"

namespace eldyn::view {
namespace {

namespace fs = std::filesystem;

// the directory that package NAME stands for: --package, else the nearest enclosing directory
// of the file named NAME or holding a package.xml that names it
std::optional<fs::path> package_dir(const std::string& name, const fs::path& file,
                                    const Options& options) {
  if (auto it = options.packages.find(name); it != options.packages.end()) return it->second;
  for (fs::path d = fs::absolute(file).parent_path(); !d.empty(); d = d.parent_path()) {
    std::ifstream xml(d / "package.xml");
    std::stringstream text;
    text << xml.rdbuf();
    if (d.filename() == name || text.str().find("<name>" + name + "</name>") != std::string::npos)
      return d;
    if (d == d.root_path()) break;
  }
  return std::nullopt;
}

// the file a mesh's filename names; an unknown package is an error naming it
fs::path mesh_file(const std::string& uri, const fs::path& file, const Options& options) {
  const std::string pkg = "package://", local = "file://";
  if (uri.rfind(pkg, 0) == 0) {
    const std::string rest = uri.substr(pkg.size());
    const std::string name = rest.substr(0, rest.find('/'));
    const auto dir = package_dir(name, file, options);
    if (!dir)
      throw std::invalid_argument(file.string() + ": mesh '" + uri + "': unknown package '" + name +
                                  "' (give --package " + name + "=DIR)");
    return *dir / rest.substr(std::min(rest.size(), name.size() + 1));
  }
  if (uri.rfind(local, 0) == 0) return uri.substr(local.size());
  return fs::path(uri).is_absolute() ? fs::path(uri) : fs::absolute(file).parent_path() / uri;
}

// "stl", "dae" or "obj" from the extension (any case); else an error
std::string mesh_format(const std::string& uri, const fs::path& file) {
  std::string ext = fs::path(uri).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  if (ext == ".stl" || ext == ".dae" || ext == ".obj") return ext.substr(1);
  throw std::invalid_argument(file.string() + ": mesh '" + uri +
                              "': not an STL, Collada (.dae) or OBJ file");
}

// the mesh's index in `g.meshes`, read and embedded on its first use
int embed_mesh(Geometry& g, const std::string& uri, const fs::path& file, const Options& options) {
  for (size_t i = 0; i < g.meshes.size(); ++i)
    if (g.meshes[i].name == uri) return static_cast<int>(i);
  const std::string format = mesh_format(uri, file);
  const fs::path p = mesh_file(uri, file, options);
  std::ifstream in(p, std::ios::binary);
  if (!fs::is_regular_file(p) || !in)
    throw std::invalid_argument(file.string() + ": mesh '" + uri + "': no such file (" +
                                p.string() + ")");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  g.meshes.push_back({uri, format, base64(bytes.data(), bytes.size()), "", ""});
  return static_cast<int>(g.meshes.size()) - 1;
}

// urdfdom's pose as eldyn's
Pose pose_of(const urdf::Pose& p) {
  Pose X = Pose::Identity();
  X.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  X.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  return X;
}

// the visual's colour: its material's, inline or named at the top level
std::optional<Eigen::Vector4d> colour(const urdf::Visual& v, const urdf::ModelInterface& robot) {
  urdf::MaterialSharedPtr m = v.material;
  if (!m && !v.material_name.empty()) m = robot.getMaterial(v.material_name);
  if (!m) return std::nullopt;
  const urdf::Color& c = m->color;
  return Eigen::Vector4d(c.r, c.g, c.b, c.a);
}

// the shape of a visual into `out` (type, size, mesh); false when it is left out
bool shape(const urdf::Geometry& geo, Visual& out, Geometry& g, const fs::path& file,
           const Options& options) {
  switch (geo.type) {
    case urdf::Geometry::BOX: {
      const auto& d = static_cast<const urdf::Box&>(geo).dim;
      out.type = "box", out.size = {d.x, d.y, d.z};
      return true;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& c = static_cast<const urdf::Cylinder&>(geo);
      out.type = "cylinder", out.size = {c.radius, c.length};
      return true;
    }
    case urdf::Geometry::SPHERE:
      out.type = "sphere", out.size = {static_cast<const urdf::Sphere&>(geo).radius};
      return true;
    case urdf::Geometry::MESH: {
      if (!options.meshes) return false;
      const auto& m = static_cast<const urdf::Mesh&>(geo);
      out.type = "mesh", out.mesh = embed_mesh(g, m.filename, file, options);
      out.scale = Eigen::Vector3d(m.scale.x, m.scale.y, m.scale.z);
      return true;
    }
  }
  return false;
}

// the URDF's text: the one given (an expanded xacro), else the file's
std::string urdf_text(const std::string& path, const Options& options) {
  if (!options.urdf_text.empty()) return options.urdf_text;
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// urdfdom's model of the text, its complaints silenced (eldyn's reader reported the model's)
urdf::ModelInterfaceSharedPtr parse_quietly(const std::string& text) {
  const console_bridge::LogLevel level = console_bridge::getLogLevel();
  console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_NONE);
  urdf::ModelInterfaceSharedPtr robot = urdf::parseURDF(text);
  console_bridge::setLogLevel(level);
  return robot;
}

// the frame of a link, or -1 when the model left the link out (above --root, off the --tip paths)
int link_frame(const Model& model, const std::string& name) {
  const auto& frames = model.frames();
  for (size_t i = 0; i < frames.size(); ++i)
    if (frames[i].name == name) return static_cast<int>(i);
  return -1;
}

}  // namespace

Geometry urdf_geometry(const Model& model, const std::string& path, const Options& options) {
  Geometry g;
  // urdfdom refuses what eldyn's reader mends (docs/formats.md): then no visuals, links drawn
  const urdf::ModelInterfaceSharedPtr robot = parse_quietly(urdf_text(path, options));
  if (!robot) return g;
  std::vector<urdf::LinkSharedPtr> links;
  robot->getLinks(links);
  for (const urdf::LinkSharedPtr& link : links) {
    const int f = link_frame(model, link->name);
    if (f < 0) continue;
    const Frame& frame = model.frames()[static_cast<size_t>(f)];
    // each visual at the link frame's pose in its body, then its own origin
    for (const urdf::VisualSharedPtr& v : link->visual_array) {
      Visual out;
      if (!v || !v->geometry || !shape(*v->geometry, out, g, path, options)) continue;
      out.body = frame.body;
      out.pose = Pose(frame.pose) * pose_of(v->origin);
      out.color = colour(*v, *robot);
      g.visuals.push_back(out);
    }
  }
  return g;
}

}  // namespace eldyn::view
