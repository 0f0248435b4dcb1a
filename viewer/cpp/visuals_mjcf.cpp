// MJCF geoms from MuJoCo's compiled model (mj_loadXML): each geom is fixed to a MuJoCo body,
// which is a frame of the eldyn model named as the body (io/mjcf.hpp), so the geom sits at
// pose(body frame) * (geom_pos, geom_quat) in its eldyn body. Groups 0-2 are drawn (MuJoCo's
// viewer's default; Menagerie puts visual meshes in 2, collision shapes in 3). Meshes are the
// compiled vertices and triangles (already in the geom's frame, as MuJoCo re-centres them).
#include "view.hpp"

#if ELDYN_HAVE_MUJOCO
#include <mujoco/mujoco.h>

#include <memory>
#endif

namespace eldyn::view {

#if ELDYN_HAVE_MUJOCO
namespace {

// the frame named as MuJoCo body b (the world's is the root's, `world`), -2 when the model left
// it out (above --root, off the --tip paths)
int body_frame(const Model& model, const mjModel& m, int b) {
  const char* name = mj_id2name(&m, mjOBJ_BODY, b);
  const std::string s = name ? name : "";
  for (size_t i = 0; i < model.frames().size(); ++i)
    if (model.frames()[i].name == s) return static_cast<int>(i);
  return -2;
}

// type and size of geom i in the page's terms (full box sides, cylinder and capsule length);
// false for planes and height fields
bool geom_shape(const mjModel& m, int i, Visual& v) {
  const mjtNum* s = m.geom_size + 3 * i;
  switch (m.geom_type[i]) {
    case mjGEOM_SPHERE:
      v.type = "sphere", v.size = {s[0]};
      return true;
    case mjGEOM_CAPSULE:
      v.type = "capsule", v.size = {s[0], 2 * s[1]};
      return true;
    case mjGEOM_CYLINDER:
      v.type = "cylinder", v.size = {s[0], 2 * s[1]};
      return true;
    case mjGEOM_ELLIPSOID:
      v.type = "ellipsoid", v.size = {s[0], s[1], s[2]};
      return true;
    case mjGEOM_BOX:
      v.type = "box", v.size = {2 * s[0], 2 * s[1], 2 * s[2]};
      return true;
    case mjGEOM_MESH:
      v.type = "mesh";
      return m.geom_dataid[i] >= 0;
    default:
      return false;
  }
}

// mesh k of the compiled model: vertices (nv x 3 float32), faces (nf x 3 int32), base64
Mesh compiled_mesh(const mjModel& m, int k) {
  const char* name = mj_id2name(&m, mjOBJ_MESH, k);
  const float* vert = m.mesh_vert + 3 * m.mesh_vertadr[k];
  const int* face = m.mesh_face + 3 * m.mesh_faceadr[k];
  return {name ? name : "mesh" + std::to_string(k), "raw", "",
          base64(vert, sizeof(float) * 3 * static_cast<size_t>(m.mesh_vertnum[k])),
          base64(face, sizeof(int) * 3 * static_cast<size_t>(m.mesh_facenum[k]))};
}

// the geom's colour: its material's when it has one, else its own rgba
Eigen::Vector4d geom_colour(const mjModel& m, int i) {
  const float* c = m.geom_matid[i] >= 0 ? m.mat_rgba + 4 * m.geom_matid[i] : m.geom_rgba + 4 * i;
  return Eigen::Vector4d(c[0], c[1], c[2], c[3]);
}

// geom i's pose in its body frame
Pose geom_pose(const mjModel& m, int i) {
  const mjtNum* p = m.geom_pos + 3 * i;
  const mjtNum* q = m.geom_quat + 4 * i;
  Pose X = Pose::Identity();
  X.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
  X.linear() = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
  return X;
}

}  // namespace

Geometry mjcf_geometry(const Model& model, const std::string& path, const Options& options) {
  Geometry g;
  char error[1000] = "";
  std::unique_ptr<mjModel, void (*)(mjModel*)> m(mj_loadXML(path.c_str(), nullptr, error, 1000),
                                                 mj_deleteModel);
  if (!m) return g;
  std::vector<int> mesh_index(static_cast<size_t>(m->nmesh), -1);
  for (int i = 0; i < m->ngeom; ++i) {
    Visual v;
    const int f = body_frame(model, *m, m->geom_bodyid[i]);
    if (m->geom_group[i] > 2 || f == -2 || !geom_shape(*m, i, v)) continue;
    if (v.type == "mesh") {
      if (!options.meshes) continue;
      // each compiled mesh embedded once
      int& k = mesh_index[static_cast<size_t>(m->geom_dataid[i])];
      if (k < 0)
        k = static_cast<int>(g.meshes.size()),
        g.meshes.push_back(compiled_mesh(*m, m->geom_dataid[i]));
      v.mesh = k;
    }
    const Frame* frame = f >= 0 ? &model.frames()[static_cast<size_t>(f)] : nullptr;
    v.body = frame ? frame->body : -1;
    v.pose = (frame ? Pose(frame->pose) : Pose::Identity()) * geom_pose(*m, i);
    v.color = geom_colour(*m, i);
    g.visuals.push_back(v);
  }
  return g;
}
#else
Geometry mjcf_geometry(const Model&, const std::string&, const Options&) {
  return {};
}
#endif

}  // namespace eldyn::view
