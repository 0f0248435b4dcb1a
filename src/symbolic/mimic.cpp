// A model with mimic joints (docs/derive.md, "Mimic joints"): derived on its full model (every
// joint a coordinate: the bodies' joint positions theta), then theta = G q + b substituted
// (for a revolute joint of integer gain G, sin(G q_k + b) and cos(G q_k + b) as polynomials in
// s_k, c_k), M = G^T M_theta G, J_i = J_theta,i G, tau_f = G^T tau_f,theta(G qd) and P reduced;
// the Lagrange equations from the reduced M and P.
#include <cmath>
#include <cstdio>
#include <eldyn/error.hpp>
#include <eldyn/symbolic/derivation.hpp>
#include <string>
#include <utility>

#include "derivation_steps.hpp"

namespace eldyn::symbolic {

using GiNaC::ex;
using GiNaC::numeric;
using GiNaC::symbol;

namespace {

// a revolute mimic joint of a fractional gain, or one above 8, is refused: the sine of a
// fractional multiple of q is not a polynomial in s, c
void check_gains(const Model& model) {
  constexpr double kMaxMimicGain = 8;
  const Model& full = model.full_model();
  for (const Mimic& m : model.coupling()->mimics)
    if (full.body(m.body).joint_type == JointType::revolute &&
        (m.gain != std::round(m.gain) || std::abs(m.gain) > kMaxMimicGain)) {
      char g[32];
      std::snprintf(g, sizeof g, "%g", m.gain);
      throw ArgumentError(model.source() + ": joint '" + m.joint + "' follows '" +
                          model.coordinate_joint(m.coordinate).joint_name + "' with gain " + g +
                          ": the symbolic engine derives revolute mimic joints of integer gains "
                          "up to 8 only (the sine of a fractional multiple of q is not a "
                          "polynomial in s, c); lock it to derive the rest");
    }
}

// the model's numbers and parameter symbols: the full model's
void copy_parameters(const Derivation& f, Derivation& d) {
  d.symbolic_parameters = f.symbolic_parameters;
  d.parameters = f.parameters;
  d.placement_R = f.placement_R;
  d.placement_p = f.placement_p;
  d.axis = f.axis;
  d.mass = f.mass;
  d.com = f.com;
  d.inertia = f.inertia;
  d.rotor_inertia = f.rotor_inertia;
  d.viscous = f.viscous;
  d.coulomb_pos = f.coulomb_pos;
  d.coulomb_neg = f.coulomb_neg;
  d.friction_offset = f.friction_offset;
  d.gravity = f.gravity;
}

// the coordinates: each the joint of a body of the full model, its type and its Coulomb
// friction's form, with the coordinate's own symbols
void coordinates(const Coupling& cp, const Derivation& f, Derivation& d) {
  for (int k = 0; k < d.n; ++k) {
    const size_t j = static_cast<size_t>(cp.coordinate_body[static_cast<size_t>(k)]);
    d.types.push_back(f.types[j]);
    add_coordinate_symbols(d, k);
    CoulombSymbols cs = f.coulomb[j];
    set_coulomb_symbols(cs, k);
    d.coulomb.push_back(cs);
  }
}

// sin and cos of G q + b as polynomials in s, c (G an integer): cos(G q) + i sin(G q) = (c +
// i s)^G, then turned by the offset b
std::pair<ex, ex> sin_cos_of_multiple(const ex& s, const ex& c, double G, double b) {
  ex Cg = 1, Sg = 0;
  for (int e = 0; e < std::abs(static_cast<int>(G)); ++e) {
    const ex C2 = Cg * c - Sg * s;
    Sg = (Sg * c + Cg * s).expand();
    Cg = C2.expand();
  }
  if (G < 0) Sg = -Sg;
  const numeric cb = geometric(std::cos(b)), sb = geometric(std::sin(b));
  return {Sg * cb + Cg * sb, Cg * cb - Sg * sb};
}

// theta_j = G_j q_k + b_j, k the coordinate body j follows: the full model's symbols of body
// j in the coordinates' (velocities, accelerations, Coulomb signs, sines and cosines or q)
GiNaC::exmap theta_of_q(const Coupling& cp, const Derivation& f, const Derivation& d) {
  GiNaC::exmap theta;
  for (size_t j = 0; j < f.types.size(); ++j) {
    const size_t k = static_cast<size_t>(cp.coordinate[j]);
    const double G = cp.gain[j], b = cp.offset[j];
    const numeric Gx = exact(G);
    theta[f.qd[j]] = Gx * d.qd[k];
    theta[f.qdd[j]] = Gx * d.qdd[k];
    // a negative gain swaps the signs of the Coulomb indicators
    const CoulombSymbols& cf = f.coulomb[j];
    const CoulombSymbols& cq = d.coulomb[k];
    theta[cf.sign] = (G > 0 ? 1 : -1) * cq.sign;
    theta[cf.positive] = G > 0 ? cq.positive : cq.negative;
    theta[cf.negative] = G > 0 ? cq.negative : cq.positive;
    if (f.types[j] == JointType::revolute) {
      const auto [sin_theta, cos_theta] = sin_cos_of_multiple(d.s[k], d.c[k], G, b);
      theta[f.s[j]] = sin_theta;
      theta[f.c[j]] = cos_theta;
    } else {
      theta[f.q[j]] = Gx * d.q[k] + geometric(b);
    }
  }
  return theta;
}

// the bodies' kinematics at theta(q), in canonical form
void kinematics(const Derivation& f, Derivation& d, const GiNaC::exmap& theta) {
  const auto at = [&](const ex& e) { return d.reduce(e.subs(theta)); };
  const auto vec = [&](const Vec3& v) { return Vec3{at(v[0]), at(v[1]), at(v[2])}; };
  const auto mat = [&](const Mat3& m) { return Mat3{vec(m[0]), vec(m[1]), vec(m[2])}; };
  for (size_t j = 0; j < f.types.size(); ++j) {
    d.R_local.push_back(mat(f.R_local[j]));
    d.p_local.push_back(vec(f.p_local[j]));
    d.R.push_back(mat(f.R[j]));
    d.o.push_back(vec(f.o[j]));
    d.z.push_back(vec(f.z[j]));
    d.p_c.push_back(vec(f.p_c[j]));
  }
}

// J_i = J_theta,i G, M = G^T M_theta G, tau_f = G^T tau_f,theta: each body's column j added
// into its coordinate's column, then everything in canonical form
void reduce_by_gains(const Coupling& cp, const Derivation& f, Derivation& d,
                     const GiNaC::exmap& theta) {
  const size_t N = static_cast<size_t>(d.n), NB = f.types.size();
  d.Jv.assign(NB, ExMatrix(3, std::vector<ex>(N, ex(0))));
  d.Jw = d.Jv;
  d.M.assign(N, std::vector<ex>(N, ex(0)));
  d.tau_f.assign(N, ex(0));
  for (size_t j = 0; j < NB; ++j) {
    const size_t k = static_cast<size_t>(cp.coordinate[j]);
    const numeric G = exact(cp.gain[j]);
    for (size_t i = 0; i < NB; ++i)
      for (size_t r = 0; r < 3; ++r) {
        d.Jv[i][r][k] += G * f.Jv[i][r][j].subs(theta);
        d.Jw[i][r][k] += G * f.Jw[i][r][j].subs(theta);
      }
    for (size_t i = 0; i < NB; ++i)
      d.M[static_cast<size_t>(cp.coordinate[i])][k] +=
          exact(cp.gain[i]) * G * f.M[i][j].subs(theta);
    d.tau_f[k] += G * f.tau_f[j].subs(theta);
  }
  for (size_t i = 0; i < NB; ++i)
    for (size_t r = 0; r < 3; ++r)
      for (size_t k = 0; k < N; ++k) {
        d.Jv[i][r][k] = d.reduce(d.Jv[i][r][k]);
        d.Jw[i][r][k] = d.reduce(d.Jw[i][r][k]);
      }
  for (size_t a = 0; a < N; ++a) {
    for (size_t b = 0; b < N; ++b) d.M[a][b] = d.reduce(d.M[a][b]);
    d.tau_f[a] = d.reduce(d.tau_f[a]);
  }
}

// true when the full model's joint sum `a` is a sum of coordinates: each of its joints the
// coordinate's own (gain 1, offset 0), consecutive coordinates
bool of_coordinates(const Coupling& cp, const AngleSum& a) {
  bool independent = true;
  for (int j = a.first; j <= a.last; ++j) {
    const size_t u = static_cast<size_t>(j);
    independent = independent && cp.gain[u] == 1 && cp.offset[u] == 0 &&
                  cp.coordinate_body[static_cast<size_t>(cp.coordinate[u])] == j &&
                  cp.coordinate[u] - cp.coordinate[static_cast<size_t>(a.first)] == j - a.first;
  }
  return independent;
}

// the joint sums of independent joints, renumbered by coordinate
void joint_sums(const Coupling& cp, const Derivation& f, Derivation& d) {
  const bool wide = d.n >= 10;
  for (const AngleSum& a : f.sums) {
    if (!of_coordinates(cp, a)) continue;
    const int first = cp.coordinate[static_cast<size_t>(a.first)],
              last = cp.coordinate[static_cast<size_t>(a.last)];
    std::string name, tex;
    for (int i = first; i <= last; ++i) {
      name += num(i) + (i < last ? "_" : "");
      tex += num(i) + (wide && i < last ? "," : "");
    }
    d.sums.push_back({first, last, symbol("s" + name, "s_{" + tex + "}"),
                      symbol("c" + name, "c_{" + tex + "}")});
  }
}

}  // namespace

Derivation derive_mimic(const Model& model, const DerivationOptions& options) {
  check_gains(model);
  const Coupling& cp = *model.coupling();
  // theta: the bodies' joint positions, the full model's coordinates
  DerivationOptions body_options = options;
  body_options.closed_form_dynamics = false;
  const Derivation f = derive(model.full_model(), body_options);
  Derivation d;
  d.n = model.n();
  copy_parameters(f, d);
  coordinates(cp, f, d);
  // everything at theta(q), reduced with G, then the Lagrange equations
  const GiNaC::exmap theta = theta_of_q(cp, f, d);
  kinematics(f, d, theta);
  reduce_by_gains(cp, f, d, theta);
  d.P = d.reduce(f.P.subs(theta));
  joint_sums(cp, f, d);
  lagrange_equations(d, options);
  return d;
}

}  // namespace eldyn::symbolic
