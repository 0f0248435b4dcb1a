// DH / modified-DH tables in YAML (format: docs/formats.md), read with yaml-cpp and turned
// into ModelBuilder links. The mapping to body frames is explained in include/eldyn/io/dh.hpp.
#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <eldyn/error.hpp>
#include <eldyn/io/dh.hpp>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <iterator>
#include <numbers>
#include <set>

#include "file.hpp"

namespace eldyn {
namespace {

using Eigen::Isometry3d;
using Eigen::Vector3d;

// Where a message points: the file, and the element ("link 3 ('link3')") inside it.
struct Ctx {
  std::string source;
  std::string element;
};

// Throws "<file>: line L: <element>: <what>" (line when yaml-cpp knows it).
[[noreturn]] void fail(const Ctx& ctx, const YAML::Node& at, const std::string& what) {
  std::string msg = ctx.source + ": ";
  const YAML::Mark mark = at.IsDefined() ? at.Mark() : YAML::Mark::null_mark();
  if (!mark.is_null()) msg += "line " + std::to_string(mark.line + 1) + ": ";
  if (!ctx.element.empty()) msg += ctx.element + ": ";
  throw ModelError(msg + what);
}

std::string kind(const YAML::Node& node) {
  if (node.IsSequence()) return "a list";
  if (node.IsMap()) return "a map";
  if (node.IsNull()) return "nothing";
  return "'" + node.Scalar() + "'";
}

std::string joined(std::initializer_list<const char*> keys) {
  std::string s;
  for (const char* k : keys) s += (s.empty() ? "" : ", ") + std::string(k);
  return s;
}

// YAML's .nan / .inf spellings, then a plain decimal number (the whole scalar).
bool parse_double(std::string s, double& x) {
  std::string lower = s;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (lower == ".nan") return x = std::numeric_limits<double>::quiet_NaN(), true;
  if (lower == ".inf" || lower == "+.inf") return x = std::numeric_limits<double>::infinity(), true;
  if (lower == "-.inf") return x = -std::numeric_limits<double>::infinity(), true;
  if (!s.empty() && s[0] == '+') s.erase(0, 1);
  const char* end = s.data() + s.size();
  const auto [ptr, ec] = std::from_chars(s.data(), end, x);
  return ec == std::errc() && ptr == end && !s.empty();
}

// A finite number from a plain (unquoted) scalar; `what` names it in messages.
double to_number(const Ctx& ctx, const YAML::Node& node, const std::string& what) {
  if (!node.IsScalar()) fail(ctx, node, "'" + what + "' must be a number, got " + kind(node));
  const std::string& s = node.Scalar();
  if (node.Tag() == "!")
    fail(ctx, node, "'" + what + "' must be a number, got the quoted string \"" + s + "\"");
  double x = 0;
  if (!parse_double(s, x)) fail(ctx, node, "'" + what + "' must be a number, got '" + s + "'");
  if (!std::isfinite(x))
    fail(ctx, node, "'" + what + "' is " + s + "; only finite numbers are allowed");
  return x;
}

// The map's keys must be among `allowed` and appear once; `where` names the map.
void check_keys(const Ctx& ctx, const YAML::Node& map, std::initializer_list<const char*> allowed,
                const std::string& where) {
  std::set<std::string> seen;
  for (auto it = map.begin(); it != map.end(); ++it) {
    const YAML::Node key = it->first;
    if (!key.IsScalar()) fail(ctx, key, where + ": a key must be a plain name, got " + kind(key));
    const std::string& k = key.Scalar();
    if (std::none_of(allowed.begin(), allowed.end(), [&](const char* a) { return k == a; }))
      fail(ctx, key, "unknown key '" + k + "' in " + where + " (allowed: " + joined(allowed) + ")");
    if (!seen.insert(k).second) fail(ctx, key, "key '" + k + "' appears twice in " + where);
  }
}

void require_map(const Ctx& ctx, const YAML::Node& node, const std::string& what) {
  if (!node.IsMap()) fail(ctx, node, "'" + what + "' must be a map of keys, got " + kind(node));
}

bool has(const YAML::Node& map, const char* key) {
  return static_cast<bool>(map[key]);
}

// Required number `key` of `map` (`prefix` + key in messages).
double number(const Ctx& ctx, const YAML::Node& map, const char* key,
              const std::string& prefix = "") {
  if (!has(map, key)) fail(ctx, map, "missing required key '" + prefix + key + "'");
  return to_number(ctx, map[key], prefix + key);
}

double number_or(const Ctx& ctx, const YAML::Node& map, const char* key, double fallback,
                 const std::string& prefix = "") {
  return has(map, key) ? to_number(ctx, map[key], prefix + key) : fallback;
}

// [x, y, z] of finite numbers.
Vector3d vector3(const Ctx& ctx, const YAML::Node& node, const std::string& what) {
  if (!node.IsSequence() || node.size() != 3)
    fail(ctx, node,
         "'" + what + "' must be a list of 3 numbers [x, y, z], got " +
             (node.IsSequence() ? std::to_string(node.size()) + " entries" : kind(node)));
  Vector3d v;
  for (int k = 0; k < 3; ++k)
    v[k] = to_number(ctx, node[static_cast<size_t>(k)], what + "[" + std::to_string(k) + "]");
  return v;
}

std::string text(const Ctx& ctx, const YAML::Node& map, const char* key,
                 const std::string& fallback) {
  if (!has(map, key)) return fallback;
  const YAML::Node node = map[key];
  if (!node.IsScalar() || node.Scalar().empty())
    fail(ctx, node, "'" + std::string(key) + "' must be a non-empty name, got " + kind(node));
  return node.Scalar();
}

bool boolean(const Ctx& ctx, const YAML::Node& map, const char* key) {
  if (!has(map, key)) return false;
  bool b = false;
  if (!map[key].IsScalar() || !YAML::convert<bool>::decode(map[key], b))
    fail(ctx, map[key], "'" + std::string(key) + "' must be true or false, got " + kind(map[key]));
  return b;
}

Isometry3d Rx(double a) {
  return Isometry3d(Eigen::AngleAxisd(a, Vector3d::UnitX()));
}
Isometry3d Rz(double a) {
  return Isometry3d(Eigen::AngleAxisd(a, Vector3d::UnitZ()));
}
Isometry3d Tx(double a) {
  return Isometry3d(Eigen::Translation3d(a, 0, 0));
}
Isometry3d Tz(double d) {
  return Isometry3d(Eigen::Translation3d(0, 0, d));
}

// {xyz: [x, y, z], rpy: [roll, pitch, yaw]}: translation, then R = Rz(yaw) Ry(pitch) Rx(roll).
Isometry3d pose(const Ctx& ctx, const YAML::Node& node, const std::string& what) {
  require_map(ctx, node, what);
  check_keys(ctx, node, {"xyz", "rpy"}, "'" + what + "'");
  const Vector3d xyz =
      has(node, "xyz") ? vector3(ctx, node["xyz"], what + ".xyz") : Vector3d::Zero();
  const Vector3d rpy =
      has(node, "rpy") ? vector3(ctx, node["rpy"], what + ".rpy") : Vector3d::Zero();
  Isometry3d X = Isometry3d::Identity();
  X.translation() = xyz;
  X.linear() =
      (Eigen::AngleAxisd(rpy[2], Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy[1], Vector3d::UnitY()) *
       Eigen::AngleAxisd(rpy[0], Vector3d::UnitX()))
          .toRotationMatrix();
  return X;
}

// One row of the table, as read. `theta` and `d` are their values at q = 0: for a revolute
// joint theta = theta_offset (theta_i = q_i + theta_offset), for a prismatic joint d = d_offset
// (d_i = q_i + d_offset).
struct DhRow {
  std::string name, joint, element;
  JointKind type = JointKind::revolute;
  double a = 0, alpha = 0, d = 0, theta = 0;
  RigidInertia inertia;  // in DH frame i
  double rotor_inertia = 0;
  Friction friction;
  JointLimits limits;
  bool allow_nonphysical = false;
};

// inertia: {xx, yy, zz, xy, yz, xz}, tensor entries about the COM (products default 0).
Eigen::Matrix3d inertia_tensor(const Ctx& ctx, const YAML::Node& node) {
  require_map(ctx, node, "inertia");
  check_keys(ctx, node, {"xx", "yy", "zz", "xy", "yz", "xz"}, "'inertia'");
  const std::string p = "inertia.";
  const double xx = number(ctx, node, "xx", p), yy = number(ctx, node, "yy", p),
               zz = number(ctx, node, "zz", p), xy = number_or(ctx, node, "xy", 0, p),
               yz = number_or(ctx, node, "yz", 0, p), xz = number_or(ctx, node, "xz", 0, p);
  Eigen::Matrix3d I;
  I << xx, xy, xz, xy, yy, yz, xz, yz, zz;
  return I;
}

// limits: {lower, upper | lower_deg, upper_deg, velocity, effort}.
JointLimits joint_limits(const Ctx& ctx, const YAML::Node& node, JointKind type) {
  require_map(ctx, node, "limits");
  check_keys(ctx, node, {"lower", "upper", "lower_deg", "upper_deg", "velocity", "effort"},
             "'limits'");
  const std::string p = "limits.";
  JointLimits L;
  const bool deg = has(node, "lower_deg") || has(node, "upper_deg");
  if (deg && (has(node, "lower") || has(node, "upper")))
    fail(ctx, node,
         "give the position limits either in rad/m (lower, upper) or in degrees "
         "(lower_deg, upper_deg), not both");
  if (deg && type == JointKind::prismatic)
    fail(ctx, node,
         "lower_deg / upper_deg are for revolute joints; a prismatic joint's limits "
         "are 'lower' and 'upper' in m");
  const char* lo = deg ? "lower_deg" : "lower";
  const char* hi = deg ? "upper_deg" : "upper";
  if (has(node, lo) != has(node, hi))
    fail(ctx, node, std::string("give both '") + lo + "' and '" + hi + "', or neither");
  if (has(node, lo)) {
    const double scale = deg ? std::numbers::pi / 180 : 1.0;
    L.has_position = true;
    L.lower = number(ctx, node, lo, p) * scale;
    L.upper = number(ctx, node, hi, p) * scale;
    if (L.lower > L.upper) fail(ctx, node, "limits: lower limit exceeds upper limit");
  }
  L.velocity = number_or(ctx, node, "velocity", L.velocity, p);
  L.effort = number_or(ctx, node, "effort", L.effort, p);
  if (L.velocity < 0 || L.effort < 0)
    fail(ctx, node, "limits: velocity and effort limits must be >= 0");
  return L;
}

// motor: {Jm, G, B, Tc_pos, Tc_neg} (motor side) -> rotor inertia G^2 Jm and joint friction
// viscous B G^2, Coulomb |G| Tc_pos (qd > 0), |G| Tc_neg (qd < 0), as the Robotics Toolbox.
void motor(const Ctx& ctx, const YAML::Node& node, DhRow& row, bool& has_friction) {
  require_map(ctx, node, "motor");
  check_keys(ctx, node, {"Jm", "G", "B", "Tc_pos", "Tc_neg"}, "'motor'");
  const std::string p = "motor.";
  const double G = number(ctx, node, "G", p);
  const double Jm = number_or(ctx, node, "Jm", 0, p);
  if (Jm < 0) fail(ctx, node["Jm"], "motor.Jm must be >= 0");
  row.rotor_inertia = G * G * Jm;
  if (!has(node, "B") && !has(node, "Tc_pos") && !has(node, "Tc_neg")) return;
  has_friction = true;
  const double B = number_or(ctx, node, "B", 0, p);
  if (B < 0) fail(ctx, node["B"], "motor.B must be >= 0");
  row.friction.viscous = B * G * G;
  row.friction.coulomb_pos = std::abs(G) * number_or(ctx, node, "Tc_pos", 0, p);
  row.friction.coulomb_neg = std::abs(G) * number_or(ctx, node, "Tc_neg", 0, p);
}

// friction: {viscous, coulomb_pos, coulomb_neg, offset}, joint side.
Friction joint_friction(const Ctx& ctx, const YAML::Node& node) {
  require_map(ctx, node, "friction");
  check_keys(ctx, node, {"viscous", "coulomb_pos", "coulomb_neg", "offset"}, "'friction'");
  const std::string p = "friction.";
  Friction f;
  f.viscous = number_or(ctx, node, "viscous", 0, p);
  f.coulomb_pos = number_or(ctx, node, "coulomb_pos", 0, p);
  f.coulomb_neg = number_or(ctx, node, "coulomb_neg", 0, p);
  f.offset = number_or(ctx, node, "offset", 0, p);
  if (f.viscous < 0) fail(ctx, node, "friction.viscous must be >= 0");
  return f;
}

// Rotor inertia and friction: motor side (motor:) or joint side (rotor_inertia:, friction:).
void drive(const Ctx& ctx, const YAML::Node& node, DhRow& row) {
  bool motor_friction = false;
  if (has(node, "motor")) motor(ctx, node["motor"], row, motor_friction);
  if (has(node, "rotor_inertia")) {
    if (has(node, "motor") && has(node["motor"], "Jm"))
      fail(ctx, node["rotor_inertia"], "give either 'rotor_inertia' or 'motor.Jm', not both");
    row.rotor_inertia = to_number(ctx, node["rotor_inertia"], "rotor_inertia");
    if (row.rotor_inertia < 0) fail(ctx, node["rotor_inertia"], "rotor_inertia must be >= 0");
  }
  if (has(node, "friction")) {
    if (motor_friction)
      fail(ctx, node["friction"],
           "give friction either joint side ('friction') or motor side "
           "('motor.B', 'motor.Tc_pos', 'motor.Tc_neg'), not both");
    row.friction = joint_friction(ctx, node["friction"]);
  }
}

// Link i (1-based) of the table.
DhRow parse_row(const std::string& source, const YAML::Node& node, int i) {
  Ctx ctx{source, "link " + std::to_string(i)};
  if (!node.IsMap()) fail(ctx, node, "a link must be a map of keys, got " + kind(node));
  DhRow row;
  row.name = text(ctx, node, "name", "link" + std::to_string(i));
  ctx.element = row.element = "link " + std::to_string(i) + " ('" + row.name + "')";
  row.joint = text(ctx, node, "joint", "joint" + std::to_string(i));
  // joint type, then the keys it allows (the joint variable itself is not a key)
  const std::string type = text(ctx, node, "type", "");
  if (type != "revolute" && type != "prismatic")
    fail(ctx, has(node, "type") ? node["type"] : node,
         type.empty() ? "missing required key 'type' (revolute or prismatic)"
                      : "type '" + type + "' is not allowed; expected revolute or prismatic");
  const bool revolute = type == "revolute";
  row.type = revolute ? JointKind::revolute : JointKind::prismatic;
  if (revolute && has(node, "theta"))
    fail(ctx, node["theta"],
         "'theta' is the joint variable of a revolute joint (theta = q + "
         "theta_offset); give its constant part as 'theta_offset'");
  if (!revolute && has(node, "d"))
    fail(ctx, node["d"],
         "'d' is the joint variable of a prismatic joint (d = q + d_offset); "
         "give its constant part as 'd_offset'");
  if (revolute)
    check_keys(
        ctx, node,
        {"name", "joint", "type", "a", "alpha", "d", "theta_offset", "mass", "com", "inertia",
         "limits", "motor", "rotor_inertia", "friction", "allow_nonphysical_inertia"},
        "the link");
  else
    check_keys(
        ctx, node,
        {"name", "joint", "type", "a", "alpha", "theta", "d_offset", "mass", "com", "inertia",
         "limits", "motor", "rotor_inertia", "friction", "allow_nonphysical_inertia"},
        "the link");
  // DH parameters
  row.a = number(ctx, node, "a");
  row.alpha = number(ctx, node, "alpha");
  row.d = revolute ? number(ctx, node, "d") : number_or(ctx, node, "d_offset", 0);
  row.theta = revolute ? number_or(ctx, node, "theta_offset", 0) : number(ctx, node, "theta");
  // mass properties in DH frame i
  row.inertia.mass = number(ctx, node, "mass");
  if (row.inertia.mass < 0)
    fail(ctx, node["mass"], "mass must be >= 0, got " + node["mass"].Scalar());
  if (!has(node, "com")) fail(ctx, node, "missing required key 'com'");
  row.inertia.com = vector3(ctx, node["com"], "com");
  if (!has(node, "inertia")) fail(ctx, node, "missing required key 'inertia'");
  row.inertia.inertia = inertia_tensor(ctx, node["inertia"]);
  // limits, drive, and the knowing acceptance of published non-physical tensors
  if (has(node, "limits")) row.limits = joint_limits(ctx, node["limits"], row.type);
  drive(ctx, node, row);
  row.allow_nonphysical = boolean(ctx, node, "allow_nonphysical_inertia");
  return row;
}

// Link and joint names are unique.
void check_names(const std::string& source, const YAML::Node& links,
                 const std::vector<DhRow>& rows) {
  for (size_t i = 0; i < rows.size(); ++i)
    for (size_t j = 0; j < i; ++j) {
      const Ctx ctx{source, rows[i].element};
      if (rows[i].name == rows[j].name)
        fail(ctx, links[i],
             "link name '" + rows[i].name + "' is already used by link " + std::to_string(j + 1));
      if (rows[i].joint == rows[j].joint)
        fail(ctx, links[i],
             "joint name '" + rows[i].joint + "' is already used by link " + std::to_string(j + 1));
    }
}

// The moving body of a row: its joint moves about / along z of the body frame.
LinkSpec body_spec(const DhRow& row, const DhOptions& options, std::string name, std::string parent,
                   const Isometry3d& placement, const Isometry3d& X_body_dh) {
  LinkSpec link;
  link.name = std::move(name);
  link.parent = std::move(parent);
  link.joint.name = row.joint;
  link.joint.type = row.type;
  link.joint.placement = placement;
  link.joint.axis = Vector3d::UnitZ();
  link.joint.rotor_inertia = options.include_rotor_inertia ? row.rotor_inertia : 0.0;
  link.joint.friction = options.include_friction ? row.friction : Friction{};
  link.joint.limits = row.limits;
  link.inertia = row.inertia.transformed(X_body_dh);
  link.allow_nonphysical_inertia = row.allow_nonphysical;
  link.element = row.element;
  return link;
}

// Standard DH: body i = DH frame i-1 * Rz(theta_offset) * Rz(q)             (revolute)
//                     = DH frame i-1 * Rz(theta) * Tz(d_offset) * Tz(q)    (prismatic),
// DH frame i = body i * Tz(d) Tx(a) Rx(alpha) (revolute) or body i * Tx(a) Rx(alpha) (prismatic).
void add_standard(ModelBuilder& b, const std::vector<DhRow>& rows, const DhOptions& options) {
  std::string dh_prev = "link0";
  for (const DhRow& row : rows) {
    const bool revolute = row.type == JointKind::revolute;
    const Isometry3d placement = revolute ? Rz(row.theta) : Rz(row.theta) * Tz(row.d);
    const Isometry3d G =
        (revolute ? Tz(row.d) : Isometry3d::Identity()) * Tx(row.a) * Rx(row.alpha);
    const std::string body = row.name + "_joint";
    b.add_link(body_spec(row, options, body, dh_prev, placement, G));
    b.add_frame(row.name, body, G);
    dh_prev = row.name;
  }
}

// Modified DH: body i = DH frame i = DH frame i-1 * Rx(alpha) Tx(a) Rz(theta) Tz(d) * motion(q).
void add_modified(ModelBuilder& b, const std::vector<DhRow>& rows, const DhOptions& options) {
  std::string dh_prev = "link0";
  for (const DhRow& row : rows) {
    const Isometry3d placement = Rx(row.alpha) * Tx(row.a) * Rz(row.theta) * Tz(row.d);
    b.add_link(body_spec(row, options, row.name, dh_prev, placement, Isometry3d::Identity()));
    dh_prev = row.name;
  }
}

// The whole document -> Model.
Model build_model(const YAML::Node& doc, const DhOptions& options, const std::string& source) {
  const Ctx ctx{source, ""};
  if (doc.IsNull()) fail(ctx, doc, "the file is empty");
  if (!doc.IsMap())
    fail(
        ctx, doc,
        "the file must be a YAML map with the keys convention, name, links, ...; got " + kind(doc));
  check_keys(ctx, doc, {"convention", "name", "gravity", "base", "tool", "links"}, "the file");
  // convention: never guessed
  if (!has(doc, "convention"))
    fail(ctx, doc, "missing required key 'convention' (standard_dh or modified_dh)");
  const std::string convention = text(ctx, doc, "convention", "");
  if (convention != "standard_dh" && convention != "modified_dh")
    fail(ctx, doc["convention"],
         "convention '" + convention + "' is not allowed; expected standard_dh or modified_dh");
  if (!has(doc, "name")) fail(ctx, doc, "missing required key 'name'");
  ModelBuilder b(text(ctx, doc, "name", ""), "base");
  b.set_source(source, convention == "standard_dh" ? "standard DH" : "modified DH");
  if (has(doc, "gravity")) b.set_gravity(vector3(ctx, doc["gravity"], "gravity"));
  // links
  if (!has(doc, "links")) fail(ctx, doc, "missing required key 'links'");
  const YAML::Node links = doc["links"];
  if (!links.IsSequence()) fail(ctx, links, "'links' must be a list of links, got " + kind(links));
  if (links.size() == 0) fail(ctx, links, "'links' is empty; a DH table needs at least one link");
  std::vector<DhRow> rows;
  for (size_t i = 0; i < links.size(); ++i)
    rows.push_back(parse_row(source, links[i], static_cast<int>(i) + 1));
  check_names(source, links, rows);
  // frames: link0 = DH frame 0 placed by `base`, the links, and `tool` in DH frame n
  b.add_frame("link0", "base",
              has(doc, "base") ? pose(ctx, doc["base"], "base") : Isometry3d::Identity());
  if (convention == "standard_dh")
    add_standard(b, rows, options);
  else
    add_modified(b, rows, options);
  if (has(doc, "tool")) b.add_frame("tool", rows.back().name, pose(ctx, doc["tool"], "tool"));
  return b.build(options.build);
}

}  // namespace

Model load_dh_yaml_string(const std::string& yaml, const DhOptions& options,
                          const std::string& source) {
  YAML::Node doc;
  try {
    doc = YAML::Load(yaml);
  } catch (const YAML::DeepRecursion& e) {  // yaml-cpp says only "bad file"
    throw ModelError(source + ": line " + std::to_string(e.mark.line + 1) + ": YAML nested " +
                     std::to_string(e.depth()) +
                     " levels deep, the parser's limit: not a DH table");
  } catch (const YAML::Exception& e) {
    throw ModelError(source + ": line " + std::to_string(e.mark.line + 1) +
                     ": malformed YAML: " + e.msg);
  }
  try {
    return build_model(doc, options, source);
  } catch (const YAML::Exception& e) {
    // yaml-cpp complaining while reading an odd document: keep its line and text
    throw ModelError(source +
                     (e.mark.is_null() ? "" : ": line " + std::to_string(e.mark.line + 1)) + ": " +
                     e.msg);
  }
}

Model load_dh_yaml(const std::string& path, const DhOptions& options) {
  return load_dh_yaml_string(detail::read_model_file(path), options, path);
}

}  // namespace eldyn
