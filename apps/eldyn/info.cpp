// eldyn info MODEL: what the model is made of (joints in q order, bodies, frames, warnings).
#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>

#include "common.hpp"

namespace eldyn::cli {
namespace {

// "x y z" of a 3-vector, 10 digits
std::string vec3(const Eigen::Vector3d& v) {
  return fmt(v.x()) + " " + fmt(v.y()) + " " + fmt(v.z());
}

// a limit that is absent (infinite) prints as "-"
std::string limit(double x) {
  return std::isinf(x) ? "-" : fmt(x);
}

// "b=... c+=... c-=... off=..." or "-" for no friction
std::string friction(const Friction& f) {
  if (f.is_zero()) return "-";
  std::string s;
  if (f.viscous != 0) s += " b=" + fmt(f.viscous);
  if (f.coulomb_pos != 0 || f.coulomb_neg != 0)
    s += " c+=" + fmt(f.coulomb_pos) + " c-=" + fmt(f.coulomb_neg);
  if (f.offset != 0) s += " off=" + fmt(f.offset);
  return s.substr(1);
}

// name of body i, or of the root for -1
std::string body_name(const Model& m, int i) {
  return i < 0 ? m.root_name() : m.body(i).name;
}

// the joint table, in q order
std::string joint_table(const Model& m) {
  Table t({"#", "joint", "type", "axis", "parent", "lower", "upper", "velocity", "effort", "rotor",
           "friction"},
          {true, false, false, false, false, true, true, true, true, true, false});
  for (int i = 0; i < m.n(); ++i) {
    const Body& b = m.body(i);
    const bool cont = !b.limits.has_position;
    t.add_row({std::to_string(i), b.joint_name, to_string(b.joint_type), vec3(b.axis),
               body_name(m, b.parent), cont ? "continuous" : limit(b.limits.lower),
               cont ? "" : limit(b.limits.upper), limit(b.limits.velocity), limit(b.limits.effort),
               fmt(b.rotor_inertia), friction(b.friction)});
  }
  return t.str();
}

// the body table: lumped mass and centre of mass in the body frame
std::string body_table(const Model& m) {
  Table t({"#", "body", "moved by", "mass", "com (body frame)"}, {true, false, false, true, false});
  for (int i = 0; i < m.n(); ++i) {
    const Body& b = m.body(i);
    t.add_row({std::to_string(i), b.name, b.joint_name, fmt(b.inertia.mass), vec3(b.inertia.com)});
  }
  return t.str();
}

// the named frames and the body each is attached to
std::string frame_table(const Model& m) {
  Table t({"frame", "attached to"});
  for (const Frame& f : m.frames()) t.add_row({f.name, body_name(m, f.body)});
  return t.str();
}

// the whole report
std::string report(const Model& m) {
  double total = 0;
  for (const Body& b : m.bodies()) total += b.inertia.mass;
  std::ostringstream os;
  os << "model:       " << m.name() << "\n"
     << "source:      " << m.source() << "\n"
     << "convention:  " << m.convention() << "\n"
     << "root:        " << m.root_name() << "\n"
     << "n:           " << m.n() << "\n"
     << "gravity:     " << vec3(m.gravity()) << " m/s^2\n\n"
     << "joints (q order; limits in rad or m, rad/s or m/s, N m or N; '-' = none):\n"
     << joint_table(m) << "\n"
     << "bodies (lumped with the links welded to them; kg, m):\n"
     << body_table(m) << "\n"
     << "total mass of moving bodies: " << fmt(total) << " kg\n\n"
     << "frames:\n"
     << frame_table(m) << "\n"
     << "warnings:" << (m.warnings().empty() ? " none" : "") << "\n";
  for (const std::string& w : m.warnings()) os << "  " << w << "\n";
  return os.str();
}

}  // namespace

void add_info(CLI::App& app, int& status) {
  auto opts = std::make_shared<ModelOptions>();
  CLI::App* sub = app.add_subcommand("info", "print the model: joints, bodies, frames, warnings");
  add_model_options(*sub, *opts);
  sub->callback([opts, &status] {
    const Model model = load(*opts);
    std::cout << report(model);
    status = 0;
  });
}

}  // namespace eldyn::cli
