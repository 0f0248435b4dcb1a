// Loading a Model from MJCF (MuJoCo's XML), parsed and compiled by MuJoCo itself (libmujoco,
// an optional dependency: a build without it reads no MJCF, and load_mjcf says so).
//
// What is read is MuJoCo's compiled model (mjModel), so MuJoCo's defaults, classes, frames,
// angle units and inertias computed from geoms are all applied as MuJoCo applies them:
// - bodies: pose in the parent (body_pos, body_quat), mass, centre of mass and principal
//   inertia in the inertial frame (body_mass, body_ipos, body_iquat, body_inertia).
// - joints: hinge is revolute, slide is prismatic, about / along jnt_axis. A hinge turns about
//   its anchor jnt_pos: the eldyn body frame is placed at the anchor (eldyn's axes pass through
//   the body frame's origin), and the MuJoCo body frame is a fixed frame, named after the body,
//   at -jnt_pos from it. q is MuJoCo's qpos (the joint reference `ref` is taken into account).
// - a body without joints is welded to its parent (lumped, as a fixed joint); a body with k > 1
//   joints becomes a chain of k links, the first k - 1 massless, named "<body>/<joint>".
// - dof_armature is the rotor inertia (added to M_ii, as MuJoCo adds it), dof_damping the
//   viscous friction, dof_frictionloss the Coulomb friction +f (qd > 0) / -f (qd < 0).
// - jnt_limited / jnt_range are the position limits; MuJoCo has no velocity or effort limit.
// - gravity is opt.gravity (0 when the file disables gravity); the model name is the file's.
// - free and ball joints are refused (a ModelError naming the joint); joint stiffness (springs)
//   is not modelled and becomes a warning; contacts, tendons, actuators, equality constraints,
//   sensors and geoms other than for their inertia are ignored.
// The root is MuJoCo's world body, "world". Joint order (= order of q) is MuJoCo's dof order,
// which is the depth-first order of the bodies in the file.
// Errors: "<path>: not a valid MJCF: <MuJoCo's error text>", the joints eldyn does not read,
// unknown locked joints, and everything ModelBuilder::build rejects. MuJoCo's compiler warnings
// are in Model::warnings(). Loads are serialised: mj_loadXML keeps the last model in a global,
// and MuJoCo's warning handler (mju_user_warning) is replaced while it runs. Tested with
// MuJoCo 2.2.2 (Debian libmujoco-dev).
#pragma once

#include <eldyn/model.hpp>
#include <eldyn/model_builder.hpp>
#include <map>
#include <string>

namespace eldyn {

struct MjcfOptions {
  /// Joints held at a given qpos (rad or m) and treated as fixed (a free or ball joint cannot be
  /// locked). Naming a joint that does not exist is an error.
  std::map<std::string, double> locked_joints;
  BuildOptions build;
};

/// True when this build reads MJCF (it was linked with MuJoCo).
ELDYN_API bool mjcf_supported();

/// Loads an MJCF file; <include> files and meshes are found as MuJoCo finds them (relative to
/// the file). Throws ModelError "<path>: <what is wrong>".
ELDYN_API Model load_mjcf(const std::string& path, const MjcfOptions& options = {});

/// Loads MJCF text (a self-contained model: no <include>, no mesh or height-field file);
/// `source` names it in error messages.
ELDYN_API Model load_mjcf_string(const std::string& xml, const MjcfOptions& options = {},
                                 const std::string& source = "<mjcf string>");

}  // namespace eldyn
