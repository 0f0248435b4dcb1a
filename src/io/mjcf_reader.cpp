// The compiled mjModel read body by body into a ModelBuilder (mjcf_detail.hpp).
//
// MuJoCo moves a body with joints j_1..j_k (mj_kinematics) as
//   X_world_body = X_world_parent * X(body_pos, body_quat) * J_1 * ... * J_k,
//   J_i = T(p_i) R(a_i, q_i - q0_i) T(-p_i) (hinge),  J_i = T(a_i (q_i - q0_i)) (slide),
// with anchor p_i = jnt_pos, axis a_i = jnt_axis, q0_i = qpos0 (the joint's `ref`). eldyn's
// axis passes through its body frame's origin, so joint i gets a link whose frame sits at
// the anchor: L_i = L_{i-1} * T(-p_{i-1}) * T(p_i) * R(a_i, -q0_i) * R(a_i, q_i), and the MuJoCo
// body frame is L_k * T(-p_k) (a fixed link carrying the body's inertia when p_k != 0).
// Only the bodies the selection keeps (mjcf_select.cpp) are read, below its root.
#if ELDYN_HAVE_MUJOCO
#include <eldyn/error.hpp>
#include <sstream>

#include "mjcf_detail.hpp"

namespace eldyn::detail {
namespace {

Pose pose_of(const mjtNum* pos, const mjtNum* quat) {
  Pose X = Pose::Identity();
  X.linear() =
      Eigen::Quaterniond(quat[0], quat[1], quat[2], quat[3]).normalized().toRotationMatrix();
  X.translation() = Eigen::Vector3d(pos[0], pos[1], pos[2]);
  return X;
}

class Reader {
 public:
  Reader(const mjModel& m, const MjcfOptions& options, const std::string& source)
      : m_(m), options_(options), src_(source), sel_(select_bodies(m, options, source)) {}

  Model build(const std::vector<std::string>& warnings) const {
    check_locked_names();
    check_joint_types();
    ModelBuilder b(m_.names, body_name(sel_.root));  // names[0] is the model name
    b.set_source(src_, "MJCF");
    b.set_gravity(sel_.gravity);
    b.set_root_inertia(inertia_of(sel_.root));
    for (const std::string& w : warnings) b.add_warning(w);
    for (const std::string& w : sel_.warnings) b.add_warning(w);
    warn_ignored_constraints(b);
    for (int body = 1; body < m_.nbody; ++body)
      if (sel_.keep[static_cast<size_t>(body)]) add_body(b, body);
    return b.build(options_.build);
  }

 private:
  std::string body_name(int b) const { return mj_name(m_, mjOBJ_BODY, b); }
  std::string joint_name(int j) const { return mj_name(m_, mjOBJ_JOINT, j); }
  // "joint 'elbow' of body 'arm'", or "joint 3 (unnamed) of body 'arm'"
  std::string joint_label(int j) const {
    const char* name = mj_id2name(&m_, mjOBJ_JOINT, j);
    return (name && *name ? "joint '" + std::string(name) + "'"
                          : "joint " + std::to_string(j) + " (unnamed)") +
           " of body '" + body_name(m_.jnt_bodyid[j]) + "'";
  }
  bool flag_off(int flag) const { return (m_.opt.disableflags & flag) != 0; }
  bool kept(int j) const { return sel_.keep[static_cast<size_t>(m_.jnt_bodyid[j])]; }
  const double* lock_of(int j) const {
    const auto it = options_.locked_joints.find(joint_name(j));
    return it == options_.locked_joints.end() ? nullptr : &it->second;
  }

  // Free and ball joints of the kept bodies are refused, each named with what to do.
  void check_joint_types() const {
    for (int j = 0; j < m_.njnt; ++j) {
      if (!kept(j)) continue;
      if (m_.jnt_type[j] == mjJNT_FREE) throw ModelError(free_joint_message(j));
      if (m_.jnt_type[j] == mjJNT_BALL)
        throw ModelError(src_ + ": " + joint_label(j) +
                         " is a ball joint: eldyn reads hinge and slide joints only (write it as "
                         "three hinge joints in the same body)");
    }
  }

  // A free joint: of a floating robot, whose body the root makes fixed; or of a loose body
  // beside a robot, which the robot's tips leave out (or, beside a floating robot, its root).
  std::string free_joint_message(int j) const {
    const bool cli = options_.build.vocabulary == Vocabulary::command_line;
    const std::string body = body_name(m_.jnt_bodyid[j]);
    const std::string what = src_ + ": " + joint_label(j) + " is a free joint (a free-flying ";
    const Beside beside = robots_beside(m_.jnt_bodyid[j]);
    if (!beside.is_base && beside.tips.empty() && beside.bases.empty())  // a drone, a box
      return what +
             "body), and no body of the file has a hinge or a slide joint: a rigid body, with no "
             "joint dynamics to compute";
    if (beside.is_base)
      return what +
             "base): eldyn models fixed-base robots; to load the tree below it with its body "
             "fixed, make '" +
             body + "' the root (" + (cli ? "--root " + body : "MjcfOptions::root") + ")";
    std::string flags;
    for (const std::string& t : beside.tips)
      flags += (flags.empty() ? "" : cli ? " " : ", ") + (cli ? "--tip " + t : t);
    std::string ways;
    if (!flags.empty())
      ways = "keep the robot from its root to its tips (" +
             (cli ? flags : "MjcfOptions::tips = {" + flags + "}") + ")";
    if (!beside.bases.empty()) {
      const std::string& base = beside.bases.front();
      ways += std::string(ways.empty() ? "" : "; or ") +
              "load the free-flying robot with its base '" + base + "' fixed (" +
              (cli ? "--root " + base : "MjcfOptions::root") + ")";
    }
    return what + "body beside the robot): eldyn models fixed-base robots; to leave it out, " +
           ways;
  }

  // What is beside the free body `free`: whether it is itself a robot's base (a body below it
  // has a hinge or a slide), the tips of the robots fixed to the world (the deepest bodies with a
  // hinge or a slide, no free joint above them), the bases of the free-flying robots.
  struct Beside {
    bool is_base = false;
    std::vector<std::string> tips, bases;
  };
  Beside robots_beside(int free) const {
    const auto has = [&](int b, int type) {
      for (int j = m_.body_jntadr[b]; j < m_.body_jntadr[b] + m_.body_jntnum[b]; ++j)
        if (m_.jnt_type[j] == type) return true;
      return false;
    };
    const auto moves = [&](int b) { return has(b, mjJNT_HINGE) || has(b, mjJNT_SLIDE); };
    // moving_below[b]: a body below b moves (the bodies come after their parents)
    std::vector<bool> moving_below(static_cast<size_t>(m_.nbody), false);
    for (int b = m_.nbody - 1; b > 0; --b)
      if (moves(b) || moving_below[static_cast<size_t>(b)])
        moving_below[static_cast<size_t>(m_.body_parentid[b])] = true;
    Beside out;
    out.is_base = moving_below[static_cast<size_t>(free)];
    if (out.is_base) return out;
    for (int b = 1; b < m_.nbody; ++b) {
      int floating = -1;  // the free body above b (or b), if any
      for (int a = b; a != 0; a = m_.body_parentid[a])
        if (has(a, mjJNT_FREE)) floating = a;
      if (floating == free) continue;
      if (floating == b && moving_below[static_cast<size_t>(b)]) out.bases.push_back(body_name(b));
      if (floating < 0 && moves(b) && !moving_below[static_cast<size_t>(b)])
        out.tips.push_back(body_name(b));
    }
    return out;
  }

  // Locked joints exist, and are hinges or slides.
  void check_locked_names() const {
    for (const auto& [name, value] : options_.locked_joints) {
      const int j = mj_name2id(&m_, mjOBJ_JOINT, name.c_str());
      if (j < 0) throw ModelError(src_ + ": locked joint '" + name + "' does not exist");
      if (m_.jnt_type[j] == mjJNT_FREE || m_.jnt_type[j] == mjJNT_BALL)
        throw ModelError(src_ + ": locked joint '" + name + "' is a " +
                         (m_.jnt_type[j] == mjJNT_FREE ? "free" : "ball") +
                         " joint: only hinge and slide joints can be locked");
    }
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
  double qpos0(int j) const { return m_.qpos0[m_.jnt_qposadr[j]]; }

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
    int tendons = 0;  // those that touch a body the model keeps (the tips drop the others)
    for (int t = 0; t < m_.ntendon; ++t) tendons += touches_kept_body(t) ? 1 : 0;
    if (tendons > 0)
      b.add_warning(src_ + ": " + std::to_string(tendons) +
                    " tendon(s) not modelled by eldyn; ignored");
  }
  // Does tendon t pass a joint, site or geom of a body the model keeps?
  bool touches_kept_body(int t) const {
    for (int w = m_.tendon_adr[t]; w < m_.tendon_adr[t] + m_.tendon_num[t]; ++w) {
      const int id = m_.wrap_objid[w];
      int body = -1;
      if (m_.wrap_type[w] == mjWRAP_JOINT) body = m_.jnt_bodyid[id];
      if (m_.wrap_type[w] == mjWRAP_SITE) body = m_.site_bodyid[id];
      if (m_.wrap_type[w] == mjWRAP_SPHERE || m_.wrap_type[w] == mjWRAP_CYLINDER)
        body = m_.geom_bodyid[id];
      if (body >= 0 && sel_.keep[static_cast<size_t>(body)]) return true;
    }
    return false;
  }

  // The JointSpec of MuJoCo joint j, its frame at `placement` (before the joint's reference):
  // type, axis, armature, damping, frictionloss, limits, coupling; a locked joint is fixed at
  // its value.
  JointSpec joint_spec(int j, const Pose& placement, ModelBuilder& b) const {
    const int dof = m_.jnt_dofadr[j];
    JointSpec s;
    s.name = joint_name(j);
    // q = qpos: at q = 0 the joint has turned by -q0 from the pose the file gives
    s.placement = placement * motion(j, -qpos0(j));
    if (const double* locked = lock_of(j)) {
      s.placement = s.placement * motion(j, *locked);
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
    couple(j, s, b);
    return s;
  }

  // A linear joint equality makes j a mimic joint: q_j = c1 q_k + (q0_j + c0 - c1 q0_k); held
  // at its value when k is locked, moving on its own when the selection drops k.
  void couple(int j, JointSpec& s, ModelBuilder& b) const {
    const int e = joint_equality(j);
    if (e < 0) return;
    const mjtNum* c = m_.eq_data + mjNEQDATA * e;
    const int k = m_.eq_obj2id[e];
    const double q0 = qpos0(j), q0k = k < 0 ? 0.0 : qpos0(k);
    const double* locked = k < 0 ? nullptr : lock_of(k);
    if (k < 0 || locked) {  // joint2 absent (q_j held at q0_j + c0), or locked
      const double value = q0 + c[0] + (locked ? c[1] * (*locked - q0k) : 0.0);
      JointSpec held;
      held.name = s.name;
      held.placement = s.placement * motion(j, value);
      s = held;
      return;
    }
    if (!kept(k)) {
      b.add_warning(src_ + ": " + joint_label(j) + " follows joint '" + joint_name(k) +
                    "' (an equality), which the selection drops: it moves on its own");
      return;
    }
    s.mimic = joint_name(k);
    s.mimic_multiplier = c[1];
    s.mimic_offset = q0 + c[0] - c[1] * q0k;
  }

  // A joint spring is not modelled: said in the warnings.
  void warn_stiffness(ModelBuilder& b, int j) const {
    if (m_.jnt_stiffness[j] == 0 || flag_off(mjDSBL_PASSIVE) || lock_of(j)) return;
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
      link.joint = joint_spec(j, X * Eigen::Translation3d(p - anchor), b);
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
  const Selection sel_;
};

}  // namespace

Model read_mjcf_model(const mjModel& m, const MjcfOptions& options, const std::string& src,
                      const std::vector<std::string>& warnings) {
  return Reader(m, options, src).build(warnings);
}

}  // namespace eldyn::detail
#endif
