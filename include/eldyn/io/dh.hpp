// Loading a Model from a Denavit-Hartenberg table in YAML (format: docs/formats.md).
//
// Two conventions, named explicitly in the file (`convention: standard_dh` or `modified_dh`);
// a table without one is rejected, never guessed:
// - standard DH (distal; Spong, Corke): T_{i-1,i} = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i),
//   joint i moves about/along z_{i-1};
// - modified DH (proximal; Craig, Khalil): T_{i-1,i} = Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(theta_i)
// Tz(d_i),
//   joint i moves about/along z_i. Row i of the file holds alpha_{i-1}, a_{i-1}, theta_i, d_i.
// The joint variable is never a key: revolute theta_i = q_i + theta_offset_i (d_i constant),
// prismatic d_i = q_i + d_offset_i (theta_i constant).
// Link i's centre of mass and inertia are given in DH frame i.
//
// Frames of the model (Model::frames(), Model::frame_index):
// - "base": the root (world) frame; gravity is given in it.
// - "link0": DH frame 0, placed in "base" by the optional `base: {xyz, rpy}` (identity if absent).
// - "<link name>" (default "link<i>"): DH frame i, for both conventions.
// - "tool": the optional `tool: {xyz, rpy}` pose in DH frame n.
// Moving bodies (Model::bodies(); the body frame is the joint frame of model.hpp, joint axis z):
// - standard DH: body i is named "<link name>_joint" and is DH frame i-1 turned by the joint:
//     revolute:  body_i = DH_{i-1} Rz(theta_offset) Rz(q_i),  DH_i = body_i Tz(d) Tx(a) Rx(alpha)
//     prismatic: body_i = DH_{i-1} Rz(theta) Tz(d_offset) Tz(q_i),  DH_i = body_i Tx(a) Rx(alpha)
//   (so the body frame coincides with the usual URDF link frame "DH frame i-1 moved by q_i");
// - modified DH: body i is named "<link name>" and is DH frame i itself:
//     body_i = DH_i = DH_{i-1} Rx(alpha) Tx(a) Rz(theta_offset) Tz(d) Rz(q_i)       (revolute)
//     body_i = DH_i = DH_{i-1} Rx(alpha) Tx(a) Rz(theta) Tz(d_offset) Tz(q_i)       (prismatic)
// The COM and inertia given in DH frame i are carried into the body frame
// (RigidInertia::transformed). Model::convention() is "standard DH" or "modified DH",
// Model::source() the file path.
// Motor data: reflected rotor inertia G^2 Jm; motor-side friction B, Tc_pos, Tc_neg becomes
// joint viscous B G^2 and Coulomb |G| Tc_pos (qd > 0), |G| Tc_neg (qd < 0), as the Robotics
// Toolbox does.
#pragma once

#include <eldyn/model.hpp>
#include <eldyn/model_builder.hpp>
#include <string>

namespace eldyn {

struct DhOptions {
  BuildOptions build;
  /// false: ignore rotor inertia (motor.Jm, rotor_inertia), e.g. to compare the rigid-body part
  /// with a URDF of the same arm.
  bool include_rotor_inertia = true;
  /// false: ignore friction (motor.B / Tc_*, friction).
  bool include_friction = true;
};

/// Loads a DH / modified-DH YAML file. Throws ModelError, one line:
/// "<path>: line L: link i ('name'): <what is wrong>" (line when known, link when inside one).
ELDYN_API Model load_dh_yaml(const std::string& path, const DhOptions& options = {});

/// Loads YAML text; `source` names it in error messages.
ELDYN_API Model load_dh_yaml_string(const std::string& yaml, const DhOptions& options = {},
                                    const std::string& source = "<yaml string>");

}  // namespace eldyn
