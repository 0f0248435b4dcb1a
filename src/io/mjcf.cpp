// MJCF loader: MuJoCo parses and compiles, this file walks the compiled mjModel body by body
// and feeds ModelBuilder. Built without MuJoCo (ELDYN_HAVE_MUJOCO undefined) it only says so.
//
// MuJoCo moves a body with joints j_1..j_k (mj_kinematics) as
//   X_world_body = X_world_parent * X(body_pos, body_quat) * J_1 * ... * J_k,
//   J_i = T(p_i) R(a_i, q_i - q0_i) T(-p_i) (hinge),  J_i = T(a_i (q_i - q0_i)) (slide),
// with anchor p_i = jnt_pos, axis a_i = jnt_axis, q0_i = qpos0 (the joint's `ref`). eldyn's
// axis passes through its body frame's origin, so joint i gets a link whose frame sits at
// the anchor: L_i = L_{i-1} * T(-p_{i-1}) * T(p_i) * R(a_i, -q0_i) * R(a_i, q_i), and the MuJoCo
// body frame is L_k * T(-p_k) (a fixed link carrying the body's inertia when p_k != 0).
#include <eldyn/error.hpp>
#include <eldyn/io/mjcf.hpp>

#include "file.hpp"

#if ELDYN_HAVE_MUJOCO
#include <mujoco/mujoco.h>

#include <cstring>
#include <memory>
#include <mutex>
#include <sstream>
#include <vector>
#endif

namespace eldyn {

#if ELDYN_HAVE_MUJOCO
namespace {

using MjModelPtr = std::unique_ptr<mjModel, void (*)(mjModel*)>;

// mj_loadXML keeps the last parsed model in a global (for mj_saveLastXML) and MuJoCo's warning
// handler is global: one load at a time.
std::mutex load_mutex;
std::vector<std::string>* warning_sink = nullptr;

void collect_warning(const char* text) {
  if (warning_sink) warning_sink->push_back(text);
}

// MuJoCo's multi-line message on one line: lines trimmed, joined by "; ".
std::string one_line(const char* text) {
  std::string out, line;
  const auto flush = [&] {
    const size_t b = line.find_first_not_of(" \t\r"), e = line.find_last_not_of(" \t\r");
    if (b != std::string::npos) out += (out.empty() ? "" : "; ") + line.substr(b, e - b + 1);
    line.clear();
  };
  for (const char* c = text; *c; ++c) {
    if (*c == '\n')
      flush();
    else
      line += *c;
  }
  flush();
  return out;
}

// The compiled model and MuJoCo's warnings about it.
struct Compiled {
  MjModelPtr model{nullptr, mj_deleteModel};
  std::vector<std::string> warnings;
};

// mj_loadXML of `file` (from `vfs` when given), or ModelError "<source>: not a valid MJCF: ...".
Compiled compile(const char* file, const mjVFS* vfs, const std::string& source) {
  Compiled c;
  char error[1024] = "";
  {
    std::lock_guard<std::mutex> lock(load_mutex);
    // MuJoCo's warnings go to the model, not to MUJOCO_LOG.TXT and stdout
    void (*previous)(const char*) = mju_user_warning;
    warning_sink = &c.warnings;
    mju_user_warning = collect_warning;
    c.model.reset(mj_loadXML(file, vfs, error, sizeof error));
    mju_user_warning = previous;
    warning_sink = nullptr;
  }
  if (!c.model)
    throw ModelError(source + ": not a valid MJCF: " +
                     (error[0] ? one_line(error) : std::string("MuJoCo rejected it")));
  if (error[0]) c.warnings.push_back(one_line(error));  // a compiler warning
  return c;
}

// The text `xml` compiled from a MuJoCo virtual file system holding it alone.
Compiled compile_text(const std::string& xml, const std::string& source) {
  if (xml.empty()) throw ModelError(source + ": not a valid MJCF: the text is empty");
  if (xml.size() > static_cast<size_t>(detail::kMaxModelFileBytes))
    throw ModelError(source + ": is larger than 64 MiB, too large for a model");
  const auto deleter = [](mjVFS* v) {
    mj_deleteVFS(v);
    delete v;
  };
  std::unique_ptr<mjVFS, decltype(deleter)> vfs(new mjVFS, deleter);  // 2 MB: on the heap
  mj_defaultVFS(vfs.get());
  const char* name = "model.xml";
  const int size = static_cast<int>(xml.size());
  if (mj_makeEmptyFileVFS(vfs.get(), name, size) != 0)
    throw ModelError(source + ": MuJoCo's virtual file system refused the text");
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), name)], xml.data(), xml.size());
  return compile(name, vfs.get(), source);
}

// The text of an MJCF document must have <mujoco> as its root: MuJoCo would read a URDF too.
void check_root_element(const std::string& xml, const std::string& source) {
  const std::string root = detail::xml_root_element(xml);
  if (!root.empty() && root != "mujoco")
    throw ModelError(source + ": not an MJCF file: its root element is <" + root +
                     ">, not <mujoco>");
}

Pose pose_of(const mjtNum* pos, const mjtNum* quat) {
  Pose X = Pose::Identity();
  X.linear() =
      Eigen::Quaterniond(quat[0], quat[1], quat[2], quat[3]).normalized().toRotationMatrix();
  X.translation() = Eigen::Vector3d(pos[0], pos[1], pos[2]);
  return X;
}

// The compiled model, read into a ModelBuilder.
class Reader {
 public:
  Reader(const mjModel& m, const MjcfOptions& options, const std::string& source)
      : m_(m), options_(options), src_(source) {}

  Model build(const std::vector<std::string>& compiler_warnings) const {
    check_joint_types();
    check_locked_names();
    ModelBuilder b(m_.names, body_name(0));  // names[0] is the model name
    b.set_source(src_, "MJCF");
    b.set_gravity(gravity());
    for (const std::string& w : compiler_warnings) b.add_warning(src_ + ": MuJoCo: " + w);
    warn_ignored_constraints(b);
    for (int body = 1; body < m_.nbody; ++body) add_body(b, body);
    return b.build(options_.build);
  }

 private:
  std::string name_or(mjtObj type, int id, const std::string& fallback) const {
    const char* name = mj_id2name(&m_, type, id);
    return name && *name ? name : fallback;
  }
  std::string body_name(int b) const { return name_or(mjOBJ_BODY, b, "body" + std::to_string(b)); }
  std::string joint_name(int j) const {
    return name_or(mjOBJ_JOINT, j, "joint" + std::to_string(j));
  }
  // "joint 'elbow' of body 'arm'", or "joint 3 (unnamed) of body 'arm'"
  std::string joint_label(int j) const {
    const char* name = mj_id2name(&m_, mjOBJ_JOINT, j);
    return (name && *name ? "joint '" + std::string(name) + "'"
                          : "joint " + std::to_string(j) + " (unnamed)") +
           " of body '" + body_name(m_.jnt_bodyid[j]) + "'";
  }
  bool flag_off(int flag) const { return (m_.opt.disableflags & flag) != 0; }

  // Free and ball joints are refused, each named.
  void check_joint_types() const {
    for (int j = 0; j < m_.njnt; ++j) {
      const int type = m_.jnt_type[j];
      if (type == mjJNT_FREE)
        throw ModelError(src_ + ": " + joint_label(j) +
                         " is a free joint: eldyn reads hinge and slide joints only (a floating "
                         "base is not modelled: delete the <freejoint/> or <joint type=\"free\"/> "
                         "to fix the base to the world)");
      if (type == mjJNT_BALL)
        throw ModelError(src_ + ": " + joint_label(j) +
                         " is a ball joint: eldyn reads hinge and slide joints only (write it as "
                         "three hinge joints in the same body)");
    }
  }

  void check_locked_names() const {
    for (const auto& [name, value] : options_.locked_joints)
      if (mj_name2id(&m_, mjOBJ_JOINT, name.c_str()) < 0)
        throw ModelError(src_ + ": locked joint '" + name + "' does not exist");
  }

  Eigen::Vector3d gravity() const {
    if (flag_off(mjDSBL_GRAVITY)) return Eigen::Vector3d::Zero();
    return {m_.opt.gravity[0], m_.opt.gravity[1], m_.opt.gravity[2]};
  }

  // Mass properties in the body frame: I = R diag(body_inertia) R^T, R = body_iquat.
  RigidInertia inertia_of(int b) const {
    const Pose X = pose_of(m_.body_ipos + 3 * b, m_.body_iquat + 4 * b);
    const Eigen::Vector3d d(m_.body_inertia[3 * b], m_.body_inertia[3 * b + 1],
                            m_.body_inertia[3 * b + 2]);
    RigidInertia I;
    I.mass = m_.body_mass[b];
    I.com = X.translation();
    I.inertia = X.linear() * d.asDiagonal() * X.linear().transpose();
    return I;
  }

  Eigen::Vector3d axis_of(int j) const {
    return Eigen::Vector3d(m_.jnt_axis[3 * j], m_.jnt_axis[3 * j + 1], m_.jnt_axis[3 * j + 2])
        .normalized();
  }
  // The point the joint's eldyn frame sits at, in the MuJoCo body frame: a hinge's anchor; a
  // slide moves the same wherever its anchor is, so its frame stays where it is.
  Eigen::Vector3d anchor_of(int j) const {
    if (m_.jnt_type[j] != mjJNT_HINGE) return Eigen::Vector3d::Zero();
    return Eigen::Vector3d(m_.jnt_pos[3 * j], m_.jnt_pos[3 * j + 1], m_.jnt_pos[3 * j + 2]);
  }
  // The joint's motion by `value` (rad or m) about / along its axis.
  Pose motion(int j, double value) const {
    if (m_.jnt_type[j] == mjJNT_SLIDE) return Pose(Eigen::Translation3d(value * axis_of(j)));
    return Pose(Eigen::AngleAxisd(value, axis_of(j)));
  }

  // The active joint equality that couples joint j to another (<equality><joint joint1="j"
  // joint2="k" polycoef="c0 c1 0 0 0"/>): q_j - q0_j = c0 + c1 (q_k - q0_k), linear; -1 if none.
  int joint_equality(int j) const {
    for (int e = 0; e < m_.neq; ++e)
      if (m_.eq_active[e] && m_.eq_type[e] == mjEQ_JOINT && m_.eq_obj1id[e] == j && is_linear(e))
        return e;
    return -1;
  }
  bool is_linear(int e) const {
    const mjtNum* c = m_.eq_data + mjNEQDATA * e;
    return c[2] == 0 && c[3] == 0 && c[4] == 0;
  }

  // What eldyn does not model is said: other equality constraints, nonlinear joint couplings,
  // tendons.
  void warn_ignored_constraints(ModelBuilder& b) const {
    for (int e = 0; e < m_.neq; ++e) {
      if (!m_.eq_active[e]) continue;
      if (m_.eq_type[e] == mjEQ_JOINT && is_linear(e)) continue;
      const std::string what = m_.eq_type[e] == mjEQ_JOINT
                                   ? "a joint coupling with a nonlinear polycoef"
                                   : "an equality constraint (connect, weld, tendon or distance)";
      b.add_warning(src_ + ": equality " + std::to_string(e) + ": " + what +
                    " is not modelled by eldyn (a tree with linear joint couplings only); "
                    "ignored");
    }
    if (m_.ntendon > 0)
      b.add_warning(src_ + ": " + std::to_string(m_.ntendon) +
                    " tendon(s) not modelled by eldyn; ignored");
  }

  // The JointSpec of MuJoCo joint j, its frame at `placement` (before the joint's reference):
  // type, axis, armature, damping, frictionloss, limits; a locked joint is fixed at its value.
  JointSpec joint_spec(int j, const Pose& placement) const {
    const int dof = m_.jnt_dofadr[j];
    const double q0 = m_.qpos0[m_.jnt_qposadr[j]];
    JointSpec s;
    s.name = joint_name(j);
    // q = qpos: at q = 0 the joint has turned by -q0 from the pose the file gives
    s.placement = placement * motion(j, -q0);
    if (const auto locked = options_.locked_joints.find(s.name);
        locked != options_.locked_joints.end()) {
      s.placement = s.placement * motion(j, locked->second);
      return s;
    }
    s.type = m_.jnt_type[j] == mjJNT_SLIDE ? JointKind::prismatic : JointKind::revolute;
    s.axis = axis_of(j);
    s.rotor_inertia = m_.dof_armature[dof];
    // passive damping and dry friction, unless the file switches them off
    if (!flag_off(mjDSBL_PASSIVE)) s.friction.viscous = m_.dof_damping[dof];
    if (!flag_off(mjDSBL_FRICTIONLOSS)) {
      s.friction.coulomb_pos = m_.dof_frictionloss[dof];
      s.friction.coulomb_neg = -m_.dof_frictionloss[dof];
    }
    if (m_.jnt_limited[j]) {
      s.limits.has_position = true;
      s.limits.lower = m_.jnt_range[2 * j];
      s.limits.upper = m_.jnt_range[2 * j + 1];
    }
    // a linear joint equality makes j a mimic joint: q_j = c1 q_k + (q0_j + c0 - c1 q0_k)
    if (const int e = joint_equality(j); e >= 0) {
      const mjtNum* c = m_.eq_data + mjNEQDATA * e;
      const int k = m_.eq_obj2id[e];
      if (k < 0) {  // joint2 absent: q_j held at q0_j + c0
        s.type = JointKind::fixed;
        s.placement = s.placement * motion(j, q0 + c[0]);
        return s;
      }
      const double q0k = m_.qpos0[m_.jnt_qposadr[k]];
      s.mimic = joint_name(k);
      s.mimic_multiplier = c[1];
      s.mimic_offset = q0 + c[0] - c[1] * q0k;
    }
    return s;
  }

  // A joint spring is not modelled: said in the warnings.
  void warn_stiffness(ModelBuilder& b, int j) const {
    if (m_.jnt_stiffness[j] == 0 || flag_off(mjDSBL_PASSIVE) ||
        options_.locked_joints.count(joint_name(j)))
      return;
    std::ostringstream k;
    k << m_.jnt_stiffness[j] << (m_.jnt_type[j] == mjJNT_SLIDE ? " N/m" : " N m/rad");
    b.add_warning(src_ + ": " + joint_label(j) + ": stiffness " + k.str() +
                  " (a spring) is not modelled by eldyn; ignored");
  }

  // Body b: one link per joint (frame at the joint's anchor), the last one named after the body
  // when its anchor is the body frame's origin; otherwise (and for a body without joints) a
  // fixed link named after the body, at the body frame, carries the inertia.
  void add_body(ModelBuilder& b, int body) const {
    const std::string name = body_name(body);
    std::string parent = body_name(m_.body_parentid[body]);
    Pose X = pose_of(m_.body_pos + 3 * body, m_.body_quat + 4 * body);  // next link in parent
    Eigen::Vector3d anchor = Eigen::Vector3d::Zero();  // the parent link's origin in the body
    const int first = m_.body_jntadr[body], k = m_.body_jntnum[body];
    for (int j = first; j < first + k; ++j) {
      const Eigen::Vector3d p = anchor_of(j);
      const bool is_body = j == first + k - 1 && p.isZero(0);
      LinkSpec link;
      link.name = is_body ? name : name + "/" + joint_name(j);
      link.parent = parent;
      link.joint = joint_spec(j, X * Eigen::Translation3d(p - anchor));
      if (is_body) link.inertia = inertia_of(body);
      warn_stiffness(b, j);
      b.add_link(std::move(link));
      parent = name + "/" + joint_name(j);
      X = Pose::Identity();
      anchor = p;
      if (is_body) return;
    }
    // welded to its parent (no joint), or at -p_k from the last joint's frame
    LinkSpec link;
    link.name = name;
    link.parent = parent;
    link.joint.name = name + (k == 0 ? "/weld" : "/origin");
    link.joint.placement = X * Eigen::Translation3d(-anchor);
    link.inertia = inertia_of(body);
    b.add_link(std::move(link));
  }

  const mjModel& m_;
  const MjcfOptions& options_;
  const std::string& src_;
};

}  // namespace

bool mjcf_supported() {
  return true;
}

Model load_mjcf_string(const std::string& xml, const MjcfOptions& options,
                       const std::string& source) {
  check_root_element(xml, source);
  const Compiled c = compile_text(xml, source);
  return Reader(*c.model, options, source).build(c.warnings);
}

Model load_mjcf(const std::string& path, const MjcfOptions& options) {
  // the checks every loader makes (a regular file of at most 64 MiB), then MuJoCo reads the
  // file itself, so that its <include> files and meshes are found next to it
  check_root_element(detail::read_model_file(path), path);
  const Compiled c = compile(path.c_str(), nullptr, path);
  return Reader(*c.model, options, path).build(c.warnings);
}

#else  // built without MuJoCo

namespace {
[[noreturn]] void no_mjcf(const std::string& source) {
  throw ModelError(source +
                   ": this build of eldyn has no MJCF support (MuJoCo, libmujoco, was not found "
                   "when it was built)");
}
}  // namespace

bool mjcf_supported() {
  return false;
}

Model load_mjcf_string(const std::string&, const MjcfOptions&, const std::string& source) {
  no_mjcf(source);
}

Model load_mjcf(const std::string& path, const MjcfOptions&) {
  no_mjcf(path);
}

#endif

}  // namespace eldyn
