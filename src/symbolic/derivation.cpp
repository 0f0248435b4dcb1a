// The textbook Euler-Lagrange derivation (src/lagrange/, docs/theory.md) on GiNaC symbols in
// the canonical form of include/eldyn/symbolic/derivation.hpp. Each step mirrors the numeric
// path's: forward kinematics (kinematics.cpp), the centre-of-mass Jacobians, M
// (mass_matrix.cpp), P and g (energy.cpp), dM/dq, c_ijk, C, Mdot (christoffel.cpp), tau
// (dynamics.cpp). tests/symbolic/ evaluates every result against that path.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <eldyn/error.hpp>
#include <eldyn/symbolic/derivation.hpp>
#include <string>

namespace eldyn::symbolic {

using GiNaC::ex;
using GiNaC::numeric;
using GiNaC::symbol;

numeric exact(double x) {
  if (!std::isfinite(x)) throw ArgumentError("symbolic: a parameter is not finite");
  if (x == 0) return 0;
  // 12 significant digits: the decimals of the source, not the binary rounding of the loader
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.11e", x);  // d.ddddddddddde[+-]xx
  const std::string s(buf);
  const size_t e = s.find('e');
  std::string mant;
  for (size_t i = 0; i < e; ++i)
    if (std::isdigit(static_cast<unsigned char>(s[i]))) mant += s[i];
  const int exp10 = std::stoi(s.substr(e + 1)) - 11;
  numeric m(mant.c_str());
  if (s[0] == '-') m = -m;
  return exp10 >= 0 ? m * numeric(10).power(exp10) : m / numeric(10).power(-exp10);
}

namespace {

// a geometric number: |x| < 1e-12 is a rounding residue (cos(pi/2) = 6.1e-17) and becomes 0
numeric geometric(double x) {
  return std::abs(x) < 1e-12 ? numeric(0) : exact(x);
}

std::string num(int i) {
  return std::to_string(i + 1);
}

// prefix + i + 1 and its TeX name prefix_{i + 1}; appended piece by piece: g++ 12 warns falsely
// (-Wrestrict, GCC bug 105651) on "literal" + std::string
symbol indexed(const char* prefix, const char* tex_prefix, int i) {
  std::string name(prefix), tex(tex_prefix);
  name += num(i);
  tex += "_{";
  tex += num(i);
  tex += "}";
  return symbol(name, tex);
}

const char* axis_name(int r) {
  return r == 0 ? "x" : (r == 1 ? "y" : "z");
}

Vec3 zero3() {
  return {ex(0), ex(0), ex(0)};
}

Mat3 identity3() {
  Mat3 m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m[r][c] = r == c ? 1 : 0;
  return m;
}

// The model's numbers, or symbols for the nonzero ones (options.symbolic_parameters).
class Parameters {
 public:
  Parameters(Derivation& d, bool symbolic) : d_(d), symbolic_(symbolic) {}
  ex operator()(double value, const std::string& name, const std::string& tex,
                const std::string& meaning, bool geometric_value = false) {
    const numeric v = geometric_value ? geometric(value) : exact(value);
    if (!symbolic_ || v.is_zero()) return v;
    Parameter p{symbol(name, tex), value, meaning};
    d_.parameters.push_back(p);
    return p.symbol;
  }

 private:
  Derivation& d_;
  bool symbolic_;
};

}  // namespace

// --- the canonical form ---

size_t Derivation::terms(const ex& e) {
  if (e.is_zero()) return 0;
  return GiNaC::is_a<GiNaC::add>(e) ? e.nops() : 1;
}

namespace {

// r (expanded) with s^k = s^(k mod 2) (1 - c^2)^(k div 2)
ex reduce_joint(const ex& r, const symbol& s, const symbol& c) {
  const int deg = r.degree(s);
  if (deg < 2) return r;
  const ex one_minus_c2 = 1 - GiNaC::pow(c, 2);
  ex out = r.coeff(s, 0) + r.coeff(s, 1) * s;
  for (int k = 2; k <= deg; ++k)
    out += r.coeff(s, k) * GiNaC::pow(s, k % 2) * GiNaC::pow(one_minus_c2, k / 2);
  return out.expand();
}

}  // namespace

size_t Derivation::size(const ex& e) {
  if (e.is_zero()) return 0;
  if (GiNaC::is_a<GiNaC::add>(e)) {
    size_t n = 0;
    for (size_t i = 0; i < e.nops(); ++i) n += size(e.op(i));
    return n;
  }
  if (GiNaC::is_a<GiNaC::mul>(e)) {
    size_t n = 1;
    for (size_t i = 0; i < e.nops(); ++i) n *= std::max<size_t>(1, size(e.op(i)));
    return n;
  }
  return 1;
}

ex Derivation::reduce(const ex& e) const {
  ex r = e.expand();
  for (int i = 0; i < n; ++i)
    if (types[static_cast<size_t>(i)] == JointType::revolute)
      r = reduce_joint(r, s[static_cast<size_t>(i)], c[static_cast<size_t>(i)]);
  return r;
}

ex Derivation::diff_q(const ex& e, int k) const {
  const size_t u = static_cast<size_t>(k);
  if (types[u] == JointType::prismatic) return e.diff(q[u]).expand();
  // d/dq f(s, c) = df/ds c - df/dc s: of e's sines only s_k can reach degree 2
  return reduce_joint((e.diff(s[u]) * c[u] - e.diff(c[u]) * s[u]).expand(), s[u], c[u]);
}

ex Derivation::canonical(const ex& e) const {
  if (sums.empty()) return reduce(e);
  // a joint sum in terms of the joints' own sines and cosines, the shorter sums first
  GiNaC::exmap m;
  for (const AngleSum& a : sums) {
    ex sa = s[static_cast<size_t>(a.first)], ca = c[static_cast<size_t>(a.first)];
    for (int j = a.first + 1; j <= a.last; ++j) {
      const ex sj = s[static_cast<size_t>(j)], cj = c[static_cast<size_t>(j)];
      const ex sn = (sa * cj + ca * sj).expand(), cn = (ca * cj - sa * sj).expand();
      sa = sn;
      ca = cn;
    }
    m[a.s] = sa;
    m[a.c] = ca;
  }
  return reduce(e.subs(m));
}

ex Derivation::pretty(const ex& e0) const {
  ex e = reduce(e0);
  // joint sums: c_a c_k -> c_{a+k} + s_a s_k, s_a c_k -> s_{a+k} - c_a s_k, kept when shorter
  for (const AngleSum& a : sums) {
    // the sum a.first..a.last - 1 (a joint or a shorter sum) and the last joint
    ex sp = s[static_cast<size_t>(a.first)], cp = c[static_cast<size_t>(a.first)];
    for (const AngleSum& b : sums)
      if (b.first == a.first && b.last == a.last - 1) sp = b.s, cp = b.c;
    const ex sk = s[static_cast<size_t>(a.last)], ck = c[static_cast<size_t>(a.last)];
    GiNaC::lst rules;
    rules.append(cp * ck == a.c + sp * sk);
    rules.append(sp * ck == a.s - cp * sk);
    const ex t = e.subs(rules, GiNaC::subs_options::algebraic).expand();
    if (terms(t) <= terms(e)) e = t;
  }
  // collect over the sines and cosines; factor the small coefficients
  GiNaC::lst trig;
  for (int i = 0; i < n; ++i)
    if (types[static_cast<size_t>(i)] == JointType::revolute) {
      trig.append(c[static_cast<size_t>(i)]);
      trig.append(s[static_cast<size_t>(i)]);
    }
  for (const AngleSum& a : sums) {
    trig.append(a.c);
    trig.append(a.s);
  }
  if (trig.nops() == 0 || terms(e) < 2) return e;
  const ex collected = GiNaC::collect(e, trig, true);
  if (!GiNaC::is_a<GiNaC::add>(collected)) return collected;
  ex out = 0;
  for (size_t t = 0; t < collected.nops(); ++t) {
    const ex term = collected.op(t);
    // the term = coefficient * trig monomial; factor the coefficient when it is a small sum
    ex coeff = 1, mono = 1;
    const ex factors = GiNaC::is_a<GiNaC::mul>(term) ? term : GiNaC::lst{term};
    for (size_t f = 0; f < factors.nops(); ++f) {
      const ex x = factors.op(f);
      bool is_trig = false;
      for (size_t k = 0; k < trig.nops() && !is_trig; ++k)
        is_trig = x.is_equal(trig.op(k)) ||
                  (GiNaC::is_a<GiNaC::power>(x) && x.op(0).is_equal(trig.op(k)));
      (is_trig ? mono : coeff) *= x;
    }
    if (!GiNaC::is_a<GiNaC::numeric>(coeff) && !GiNaC::is_a<GiNaC::symbol>(coeff) &&
        terms(coeff.expand()) > 1 && terms(coeff.expand()) <= 12)
      coeff = GiNaC::factor(coeff.expand());
    out += coeff * mono;
  }
  return out;
}

// --- the derivation ---

namespace {

Mat3 mul(const Derivation& d, const Mat3& A, const Mat3& B) {
  Mat3 C;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      C[r][c] = d.reduce(A[r][0] * B[0][c] + A[r][1] * B[1][c] + A[r][2] * B[2][c]);
  return C;
}

Vec3 mul(const Derivation& d, const Mat3& A, const Vec3& v) {
  Vec3 w;
  for (int r = 0; r < 3; ++r) w[r] = d.reduce(A[r][0] * v[0] + A[r][1] * v[1] + A[r][2] * v[2]);
  return w;
}

Vec3 cross(const Derivation& d, const Vec3& a, const Vec3& b) {
  return {d.reduce(a[1] * b[2] - a[2] * b[1]), d.reduce(a[2] * b[0] - a[0] * b[2]),
          d.reduce(a[0] * b[1] - a[1] * b[0])};
}

ex dot(const Vec3& a, const Vec3& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// Rodrigues: R = c E + s [a]x + (1 - c) a a^T
Mat3 joint_rotation(const Vec3& a, const ex& s, const ex& c) {
  Mat3 R;
  const ex k[3][3] = {{0, -a[2], a[1]}, {a[2], 0, -a[0]}, {-a[1], a[0], 0}};
  for (int r = 0; r < 3; ++r)
    for (int col = 0; col < 3; ++col)
      R[r][col] = ((r == col ? c : ex(0)) + s * k[r][col] + (1 - c) * a[r] * a[col]).expand();
  return R;
}

}  // namespace

namespace {

// tau_f,k = b_k qd_k + the Coulomb term + the offset
ex friction(const Derivation& d, size_t k) {
  const CoulombSymbols& cs = d.coulomb[k];
  const ex coulomb = cs.symmetric ? d.coulomb_pos[k] * cs.sign
                                  : d.coulomb_pos[k] * cs.positive + d.coulomb_neg[k] * cs.negative;
  return (d.viscous[k] * d.qd[k] + coulomb + d.friction_offset[k]).expand();
}

// From d.M, d.P and d.tau_f (n coordinates): K = 1/2 qd^T M qd, g = dP/dq and, with the
// closed-form dynamics, dM/dq_k, c_ijk, C, Mdot and tau = M qdd + C qd + g + tau_f.
void lagrange_equations(Derivation& d, const DerivationOptions& options) {
  const int n = d.n;
  const size_t N = static_cast<size_t>(n);
  ex K = 0;
  for (size_t a = 0; a < N; ++a)
    for (size_t b = 0; b < N; ++b) K += d.M[a][b] * d.qd[a] * d.qd[b];
  d.K = (K / 2).expand();
  for (int k = 0; k < n; ++k) d.g.push_back(d.diff_q(d.P, k));
  if (!options.closed_form_dynamics) return;
  // dM/dq_k, c_ijk, C, Mdot
  d.dM.assign(N, ExMatrix(N, std::vector<ex>(N, ex(0))));
  for (int k = 0; k < n; ++k)
    for (size_t a = 0; a < N; ++a)
      for (size_t b = a; b < N; ++b) {
        const size_t v = static_cast<size_t>(k);
        d.dM[v][a][b] = d.dM[v][b][a] = d.diff_q(d.M[a][b], k);
      }
  d.christoffel.assign(N, ExMatrix(N, std::vector<ex>(N, ex(0))));
  for (size_t i = 0; i < N; ++i)
    for (size_t j = i; j < N; ++j)
      for (size_t k = 0; k < N; ++k)  // c_jik = c_ijk: one expression, shared
        d.christoffel[i][j][k] = d.christoffel[j][i][k] =
            ((d.dM[i][k][j] + d.dM[j][k][i] - d.dM[k][i][j]) / 2).expand();
  d.C.assign(N, std::vector<ex>(N, ex(0)));
  d.Mdot = d.C;
  for (size_t k = 0; k < N; ++k)
    for (size_t j = 0; j < N; ++j) {
      ex Ckj = 0, Mdot = 0;
      for (size_t i = 0; i < N; ++i) {
        Ckj += d.christoffel[i][j][k] * d.qd[i];
        Mdot += d.dM[i][k][j] * d.qd[i];
      }
      d.C[k][j] = Ckj;  // not expanded: they share the symbols' memory (Derivation::size)
      d.Mdot[k][j] = Mdot;
    }
  // tau = M qdd + C qd + g + tau_f
  for (size_t k = 0; k < N; ++k) {
    ex t = d.g[k] + d.tau_f[k];
    for (size_t j = 0; j < N; ++j) t += d.M[k][j] * d.qdd[j] + d.C[k][j] * d.qd[j];
    d.tau.push_back(t);
  }
}

Derivation derive_mimic(const Model& model, const DerivationOptions& options);

}  // namespace

Derivation derive(const Model& model, const DerivationOptions& options) {
  if (model.has_mimic_joints()) return derive_mimic(model, options);
  Derivation d;
  const int n = model.n();
  const size_t N = static_cast<size_t>(n);
  d.n = n;
  d.symbolic_parameters = options.symbolic_parameters;
  Parameters param(d, options.symbolic_parameters);
  const bool standard_dh = model.convention() == "standard DH";
  const bool wide = n >= 10;  // joint sums name their joints with commas: s_{10,11}
  // the coordinates
  for (int i = 0; i < n; ++i) {
    const Body& b = model.body(i);
    d.types.push_back(b.joint_type);
    d.s.push_back(indexed("s", "s", i));
    d.c.push_back(indexed("c", "c", i));
    d.q.push_back(indexed("q", "q", i));
    d.qd.push_back(indexed("qd", "\\dot{q}", i));
    d.qdd.push_back(indexed("qdd", "\\ddot{q}", i));
  }
  // the parameters, body by body
  for (int i = 0; i < n; ++i) {
    const Body& b = model.body(i);
    const std::string k = num(i);
    Mat3 R;
    Vec3 p, a, com;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) R[r][c] = geometric(b.placement.linear()(r, c));
      a[r] = geometric(b.axis[r]);
      // the joint's offset from its parent's frame: a_{i-1}, d_{i-1} of a standard DH row
      std::string name = "p" + k + axis_name(r), tex = "p_{" + k + "," + axis_name(r) + "}";
      if (standard_dh && i > 0 && r != 1) {
        name = r == 0 ? "a" : "d";
        name += num(i - 1);
        tex = name.substr(0, 1) + "_{" + num(i - 1) + "}";
      }
      p[r] = param(b.placement.translation()[r], name, tex,
                   "offset of joint " + k + " in its parent's frame, " + axis_name(r), true);
      com[r] =
          param(b.inertia.com[r], "rc" + k + axis_name(r), "r_{c" + k + "," + axis_name(r) + "}",
                "centre of mass of body " + k + ", " + axis_name(r) + " (body frame)", true);
    }
    Mat3 I;
    for (int r = 0; r < 3; ++r)
      for (int c = r; c < 3; ++c) {
        const std::string ax = std::string(axis_name(r)) + axis_name(c);
        I[r][c] = param(b.inertia.inertia(r, c), "I" + k + ax, "I_{" + k + "," + ax + "}",
                        "inertia of body " + k + " about its centre of mass, " + ax, true);
        I[c][r] = I[r][c];
      }
    d.placement_R.push_back(R);
    d.placement_p.push_back(p);
    d.axis.push_back(a);
    d.com.push_back(com);
    d.inertia.push_back(I);
    d.mass.push_back(param(b.inertia.mass, "m" + k, "m_{" + k + "}", "mass of body " + k));
    d.rotor_inertia.push_back(param(b.rotor_inertia, "Ir" + k, "I_{r," + k + "}",
                                    "reflected rotor inertia of joint " + k));
    d.viscous.push_back(
        param(b.friction.viscous, "b" + k, "b_{" + k + "}", "viscous friction of joint " + k));
    const bool symmetric = b.friction.coulomb_pos == -b.friction.coulomb_neg;
    CoulombSymbols cs;
    cs.symmetric = symmetric;
    cs.sign = symbol("sgn_qd" + k, "\\operatorname{sgn}(\\dot{q}_{" + k + "})");
    cs.positive = symbol("pos_qd" + k, "[\\dot{q}_{" + k + "}>0]");
    cs.negative = symbol("neg_qd" + k, "[\\dot{q}_{" + k + "}<0]");
    d.coulomb.push_back(cs);
    if (symmetric) {
      const ex f = param(b.friction.coulomb_pos, "fc" + k, "f_{c," + k + "}",
                         "Coulomb friction of joint " + k);
      d.coulomb_pos.push_back(f);
      d.coulomb_neg.push_back(-f);
    } else {
      d.coulomb_pos.push_back(param(b.friction.coulomb_pos, "fcp" + k, "f^{+}_{c," + k + "}",
                                    "Coulomb friction of joint " + k + ", qd > 0"));
      d.coulomb_neg.push_back(param(b.friction.coulomb_neg, "fcn" + k, "f^{-}_{c," + k + "}",
                                    "Coulomb friction of joint " + k + ", qd < 0 (signed)"));
    }
    d.friction_offset.push_back(
        param(b.friction.offset, "fo" + k, "f_{o," + k + "}", "friction offset of joint " + k));
  }
  // gravity: g_0 times its direction when it lies along an axis
  {
    const Eigen::Vector3d g0 = model.gravity();
    int nonzero = 0, along = 0;
    for (int r = 0; r < 3; ++r)
      if (g0[r] != 0) ++nonzero, along = r;
    if (options.symbolic_parameters && nonzero == 1) {
      const ex g = param(std::abs(g0[along]), "g0", "g_{0}", "gravity acceleration");
      d.gravity = zero3();
      d.gravity[along] = g0[along] > 0 ? g : -g;
    } else {
      for (int r = 0; r < 3; ++r)
        d.gravity[r] =
            param(g0[r], std::string("g0") + axis_name(r), std::string("g_{0") + axis_name(r) + "}",
                  std::string("gravity, ") + axis_name(r));
    }
  }
  // joint sums: consecutive revolute joints, the child's axis parallel to (and along) the
  // parent's, so that the child's rotation in the root frame is about the same axis
  for (int j = 0; j + 1 < n;) {
    int last = j;
    while (last + 1 < n && model.parent(last + 1) == last &&
           d.types[static_cast<size_t>(last)] == JointType::revolute &&
           d.types[static_cast<size_t>(last + 1)] == JointType::revolute) {
      const Vec3 za = mul(d, d.placement_R[static_cast<size_t>(last + 1)],
                          d.axis[static_cast<size_t>(last + 1)]);
      bool parallel = true;
      for (int r = 0; r < 3; ++r)
        parallel = parallel && (za[r] - d.axis[static_cast<size_t>(last)][r]).expand().is_zero();
      if (!parallel) break;
      ++last;
    }
    for (int k = j + 1; k <= last; ++k) {
      std::string idx, tex;
      for (int i = j; i <= k; ++i) {
        idx += num(i) + (i < k ? "_" : "");
        tex += num(i) + (wide && i < k ? "," : "");
      }
      d.sums.push_back(
          {j, k, symbol("s" + idx, "s_{" + tex + "}"), symbol("c" + idx, "c_{" + tex + "}")});
    }
    j = last + 1;
  }
  // forward kinematics: R_i = R_parent R_tree R_J(q_i), o_i, z_i = R_i a_i, p_c,i
  d.R.resize(N);
  d.o.resize(N);
  d.z.resize(N);
  d.p_c.resize(N);
  std::vector<Mat3>& R_local = d.R_local;  // R_tree R_J(q_i): body i in its parent's axes
  R_local.resize(N);
  d.p_local.resize(N);
  for (int i = 0; i < n; ++i) {
    const size_t u = static_cast<size_t>(i);
    const int parent = model.parent(i);
    const Mat3 R_parent = parent < 0 ? identity3() : d.R[static_cast<size_t>(parent)];
    const Vec3 o_parent = parent < 0 ? zero3() : d.o[static_cast<size_t>(parent)];
    const bool revolute = d.types[u] == JointType::revolute;
    const Mat3 Rj = revolute ? joint_rotation(d.axis[u], d.s[u], d.c[u]) : identity3();
    R_local[u] = mul(d, d.placement_R[u], Rj);
    const Mat3 R_before = mul(d, R_parent, d.placement_R[u]);  // the frame before the joint
    d.R[u] = mul(d, R_parent, R_local[u]);
    d.z[u] = mul(d, R_before, d.axis[u]);
    Vec3 o = mul(d, R_parent, d.placement_p[u]);
    for (int r = 0; r < 3; ++r)
      o[r] = d.reduce(o_parent[r] + o[r] + (revolute ? ex(0) : d.z[u][r] * d.q[u]));
    d.o[u] = o;
    const Vec3 a_parent = mul(d, d.placement_R[u], d.axis[u]);  // the axis in the parent's axes
    for (int r = 0; r < 3; ++r)
      d.p_local[u][r] = (d.placement_p[u][r] + (revolute ? ex(0) : a_parent[r] * d.q[u])).expand();
    const Vec3 Rc = mul(d, d.R[u], d.com[u]);
    for (int r = 0; r < 3; ++r) d.p_c[u][r] = d.reduce(o[r] + Rc[r]);
  }
  // the centre-of-mass Jacobians, root frame (what the report shows). Joint v's column of body
  // u, z_v x (p_c,u - o_v), is formed as R_v (a_v x x_vu): x_vu = R_v^T (p_c,u - o_v), the
  // centre of mass in body v's axes, carried up from x_uu = c_u by x_pu = p_v + R_v,local x_vu,
  // holds only the joints between v and u, so R_v multiplies it without anything to cancel (the
  // root-frame difference p_c,u - o_v held all of u's joints, and its product with z_v
  // cancelled down: 150 s and more for a gripper 10 joints deep, against 0.4 s for the rest of
  // the kinematics). The same polynomials either way, after reduce.
  d.Jv.assign(N, ExMatrix(3, std::vector<ex>(N, ex(0))));
  d.Jw = d.Jv;
  for (int i = 0; i < n; ++i) {
    const size_t u = static_cast<size_t>(i);
    Vec3 x_vu = d.com[u];
    for (int k = i; k >= 0; k = model.parent(k)) {
      const size_t v = static_cast<size_t>(k);
      Vec3 lin, ang = zero3();
      if (d.types[v] == JointType::revolute) {
        lin = mul(d, d.R[v], cross(d, d.axis[v], x_vu));
        ang = d.z[v];
      } else {
        lin = d.z[v];
      }
      for (int x = 0; x < 3; ++x) {
        d.Jv[u][static_cast<size_t>(x)][v] = lin[x];
        d.Jw[u][static_cast<size_t>(x)][v] = ang[x];
      }
      if (model.parent(k) < 0) break;
      // x_pu = p_v + R_v,local x_vu: the centre of mass in the parent's axes
      const Vec3 Rx = mul(d, R_local[v], x_vu);
      for (int x = 0; x < 3; ++x) x_vu[x] = d.reduce(d.p_local[v][x] + Rx[x]);
    }
  }
  // M = sum_i m_i J_v,i^T J_v,i + J_w,i^T R_i I_i R_i^T J_w,i + diag(rotor inertia), summed
  // the way the composite-rigid-body algorithm sums it, so that no product of two long
  // Jacobian columns is ever expanded: M_ab = S_a^T X_ab^* (I^c_b S_b), with I^c_b the
  // inertia of body b and every body after it, in b's axes about b's origin (docs/theory.md).
  // An inertia about a frame's origin: mass m, first moment h = m c, I_O = I_c + m(|c|^2 E - c
  // c^T).
  struct Inertia {
    ex m;
    Vec3 h;
    Mat3 I;
  };
  std::vector<Inertia> Ic(N);
  for (size_t i = 0; i < N; ++i) {
    const Vec3& c = d.com[i];
    const ex cc = dot(c, c);
    Ic[i].m = d.mass[i];
    for (int r = 0; r < 3; ++r) {
      Ic[i].h[r] = (d.mass[i] * c[r]).expand();
      for (int k = 0; k < 3; ++k)
        Ic[i].I[r][k] =
            d.reduce(d.inertia[i][r][k] + d.mass[i] * ((r == k ? cc : ex(0)) - c[r] * c[k]));
    }
  }
  // children into parents (a child's index is larger): in the parent's axes, about its origin,
  // with R, p the child's frame in the parent's:
  //   h' = R h + m p,  I' = R I R^T + m(|p|^2 E - p p^T) + 2 (p . Rh) E - Rh p^T - p Rh^T
  for (int i = n - 1; i >= 0; --i) {
    const int parent = model.parent(i);
    if (parent < 0) continue;
    const size_t u = static_cast<size_t>(i), w = static_cast<size_t>(parent);
    const Mat3& R = R_local[u];
    const Vec3& p = d.p_local[u];
    const Inertia& in = Ic[u];
    const Vec3 Rh = mul(d, R, in.h);
    Mat3 Rt;
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) Rt[r][k] = R[k][r];
    const Mat3 RIRt = mul(d, R, mul(d, in.I, Rt));
    const ex pp = dot(p, p), pRh = dot(p, Rh);
    Inertia& out = Ic[w];
    out.m = (out.m + in.m).expand();
    for (int r = 0; r < 3; ++r) {
      out.h[r] = d.reduce(out.h[r] + Rh[r] + in.m * p[r]);
      for (int k = 0; k < 3; ++k)
        out.I[r][k] =
            d.reduce(out.I[r][k] + RIRt[r][k] + in.m * ((r == k ? pp : ex(0)) - p[r] * p[k]) +
                     (r == k ? 2 * pRh : ex(0)) - Rh[r] * p[k] - p[r] * Rh[k]);
    }
  }
  // the joint's unit motion in its own body's axes: revolute w = a, v = 0; prismatic w = 0, v = a
  const auto project = [&](size_t j, const Vec3& f, const Vec3& nm) {
    return d.reduce(d.types[j] == JointType::revolute ? dot(d.axis[j], nm) : dot(d.axis[j], f));
  };
  d.M.assign(N, std::vector<ex>(N, ex(0)));
  for (int b = 0; b < n; ++b) {
    const size_t v = static_cast<size_t>(b);
    const Inertia& in = Ic[v];
    const Vec3& a = d.axis[v];
    // F = I^c_b S_b: the force f = m v + w x h and the moment n = I_O w + h x v
    Vec3 f, nm;
    if (d.types[v] == JointType::revolute) {
      f = cross(d, a, in.h);
      nm = mul(d, in.I, a);
    } else {
      for (int r = 0; r < 3; ++r) f[r] = (in.m * a[r]).expand();
      nm = cross(d, in.h, a);
    }
    d.M[v][v] = (project(v, f, nm) + d.rotor_inertia[v]).expand();
    // up the tree: f' = R f, n' = R n + p x f'
    for (int j = b; model.parent(j) >= 0; j = model.parent(j)) {
      const size_t u = static_cast<size_t>(j);
      const Vec3 f2 = mul(d, R_local[u], f);
      Vec3 n2 = mul(d, R_local[u], nm);
      const Vec3 pf = cross(d, d.p_local[u], f2);
      for (int r = 0; r < 3; ++r) n2[r] = (n2[r] + pf[r]).expand();
      f = f2;
      nm = n2;
      const size_t pa = static_cast<size_t>(model.parent(j));
      d.M[pa][v] = d.M[v][pa] = project(pa, f, nm);
    }
  }
  // P = -sum m_i g0^T p_c,i; the rest from M, P and the friction
  ex P = 0;
  for (size_t i = 0; i < N; ++i) P -= d.mass[i] * dot(d.gravity, d.p_c[i]);
  d.P = d.reduce(P);
  for (size_t k = 0; k < N; ++k) d.tau_f.push_back(friction(d, k));
  lagrange_equations(d, options);
  return d;
}

namespace {

// A model with mimic joints: derived on its full model (every joint a coordinate: the bodies'
// joint positions theta), then theta = G q + b substituted (for a revolute joint of integer
// gain G, sin(G q_k + b) and cos(G q_k + b) as polynomials in s_k, c_k), M = G^T M_theta G, J_i =
// J_theta,i G, tau_f = G^T tau_f,theta(G qd) and P; the Lagrange equations from the reduced M and
// P.
Derivation derive_mimic(const Model& model, const DerivationOptions& options) {
  constexpr double kMaxMimicGain = 8;
  const Coupling& cp = *model.coupling();
  const Model& full = model.full_model();
  for (const Mimic& m : cp.mimics)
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
  DerivationOptions body_options = options;
  body_options.closed_form_dynamics = false;
  const Derivation f = derive(full, body_options);  // theta: the bodies' joint positions
  const int n = model.n(), nb = full.n();
  const size_t N = static_cast<size_t>(n), NB = static_cast<size_t>(nb);
  Derivation d;
  d.n = n;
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
  // the coordinates
  for (int k = 0; k < n; ++k) {
    const size_t j = static_cast<size_t>(cp.coordinate_body[static_cast<size_t>(k)]);
    d.types.push_back(f.types[j]);
    d.s.push_back(indexed("s", "s", k));
    d.c.push_back(indexed("c", "c", k));
    d.q.push_back(indexed("q", "q", k));
    d.qd.push_back(indexed("qd", "\\dot{q}", k));
    d.qdd.push_back(indexed("qdd", "\\ddot{q}", k));
    const std::string i = num(k);
    CoulombSymbols cs = f.coulomb[j];
    cs.sign = symbol("sgn_qd" + i, "\\operatorname{sgn}(\\dot{q}_{" + i + "})");
    cs.positive = symbol("pos_qd" + i, "[\\dot{q}_{" + i + "}>0]");
    cs.negative = symbol("neg_qd" + i, "[\\dot{q}_{" + i + "}<0]");
    d.coulomb.push_back(cs);
  }
  // theta_j = G_j q_k + b_j, k the coordinate body j follows
  GiNaC::exmap theta;
  for (size_t j = 0; j < NB; ++j) {
    const size_t k = static_cast<size_t>(cp.coordinate[j]);
    const double G = cp.gain[j], b = cp.offset[j];
    const numeric Gx = exact(G);
    theta[f.qd[j]] = Gx * d.qd[k];
    theta[f.qdd[j]] = Gx * d.qdd[k];
    const CoulombSymbols& cf = f.coulomb[j];
    const CoulombSymbols& cq = d.coulomb[k];
    theta[cf.sign] = (G > 0 ? 1 : -1) * cq.sign;
    theta[cf.positive] = G > 0 ? cq.positive : cq.negative;
    theta[cf.negative] = G > 0 ? cq.negative : cq.positive;
    if (f.types[j] == JointType::revolute) {
      // cos(G q) + i sin(G q) = (c + i s)^G, G an integer; then the offset b
      ex Cg = 1, Sg = 0;
      for (int e = 0; e < std::abs(static_cast<int>(G)); ++e) {
        const ex C2 = Cg * d.c[k] - Sg * d.s[k];
        Sg = (Sg * d.c[k] + Cg * d.s[k]).expand();
        Cg = C2.expand();
      }
      if (G < 0) Sg = -Sg;
      const numeric cb = geometric(std::cos(b)), sb = geometric(std::sin(b));
      theta[f.s[j]] = Sg * cb + Cg * sb;  // sin(G q + b)
      theta[f.c[j]] = Cg * cb - Sg * sb;  // cos(G q + b)
    } else {
      theta[f.q[j]] = Gx * d.q[k] + geometric(b);
    }
  }
  const auto at = [&](const ex& e) { return d.reduce(e.subs(theta)); };
  // the bodies' kinematics at theta(q)
  const auto vec = [&](const Vec3& v) { return Vec3{at(v[0]), at(v[1]), at(v[2])}; };
  const auto mat = [&](const Mat3& m) { return Mat3{vec(m[0]), vec(m[1]), vec(m[2])}; };
  for (size_t j = 0; j < NB; ++j) {
    d.R_local.push_back(mat(f.R_local[j]));
    d.p_local.push_back(vec(f.p_local[j]));
    d.R.push_back(mat(f.R[j]));
    d.o.push_back(vec(f.o[j]));
    d.z.push_back(vec(f.z[j]));
    d.p_c.push_back(vec(f.p_c[j]));
  }
  // J_i = J_theta,i G; M = G^T M_theta G; tau_f = G^T tau_f,theta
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
  d.P = at(f.P);
  // the joint sums of independent joints, renumbered by coordinate
  const bool wide = n >= 10;
  for (const AngleSum& a : f.sums) {
    bool independent = true;
    for (int j = a.first; j <= a.last; ++j) {
      const size_t u = static_cast<size_t>(j);
      independent = independent && cp.gain[u] == 1 && cp.offset[u] == 0 &&
                    cp.coordinate_body[static_cast<size_t>(cp.coordinate[u])] == j &&
                    cp.coordinate[u] - cp.coordinate[static_cast<size_t>(a.first)] == j - a.first;
    }
    if (!independent) continue;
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
  lagrange_equations(d, options);
  return d;
}

}  // namespace

// --- evaluation ---

Evaluator::Evaluator(const Derivation& d, const std::vector<double>& q,
                     const std::vector<double>& qd, const std::vector<double>& qdd,
                     const std::vector<double>& parameters) {
  const size_t n = static_cast<size_t>(d.n);
  if (q.size() != n || (!qd.empty() && qd.size() != n) || (!qdd.empty() && qdd.size() != n))
    throw ArgumentError("symbolic::Evaluator: expected " + std::to_string(n) + " values");
  if (!parameters.empty() && parameters.size() != d.parameters.size())
    throw ArgumentError("symbolic::Evaluator: expected " + std::to_string(d.parameters.size()) +
                        " parameter values, got " + std::to_string(parameters.size()));
  for (size_t i = 0; i < n; ++i) {
    values_[d.s[i]] = std::sin(q[i]);
    values_[d.c[i]] = std::cos(q[i]);
    values_[d.q[i]] = q[i];
    const double v = qd.empty() ? 0.0 : qd[i];
    values_[d.qd[i]] = v;
    values_[d.qdd[i]] = qdd.empty() ? 0.0 : qdd[i];
    values_[d.coulomb[i].sign] = v > 0 ? 1.0 : (v < 0 ? -1.0 : 0.0);
    values_[d.coulomb[i].positive] = v > 0 ? 1.0 : 0.0;
    values_[d.coulomb[i].negative] = v < 0 ? 1.0 : 0.0;
  }
  for (const AngleSum& a : d.sums) {
    double x = 0;
    for (int j = a.first; j <= a.last; ++j) x += q[static_cast<size_t>(j)];
    values_[a.s] = std::sin(x);
    values_[a.c] = std::cos(x);
  }
  for (size_t k = 0; k < d.parameters.size(); ++k)
    values_[d.parameters[k].symbol] = parameters.empty() ? d.parameters[k].value : parameters[k];
}

double Evaluator::operator()(const ex& e) const {
  if (GiNaC::is_a<numeric>(e)) return GiNaC::ex_to<numeric>(e).to_double();
  if (GiNaC::is_a<symbol>(e)) {
    const auto it = values_.find(e);
    if (it == values_.end())
      throw ArgumentError("symbolic::Evaluator: no value for " +
                          GiNaC::ex_to<symbol>(e).get_name());
    return it->second;
  }
  if (GiNaC::is_a<GiNaC::add>(e)) {
    double x = 0;
    for (size_t i = 0; i < e.nops(); ++i) x += (*this)(e.op(i));
    return x;
  }
  if (GiNaC::is_a<GiNaC::mul>(e)) {
    double x = 1;
    for (size_t i = 0; i < e.nops(); ++i) x *= (*this)(e.op(i));
    return x;
  }
  if (GiNaC::is_a<GiNaC::power>(e)) {
    const ex ex_ = e.op(1);
    const double b = (*this)(e.op(0));
    if (GiNaC::is_a<numeric>(ex_) && GiNaC::ex_to<numeric>(ex_).is_integer()) {
      long k = GiNaC::ex_to<numeric>(ex_).to_long();
      double r = 1;
      const bool inv = k < 0;
      for (k = inv ? -k : k; k > 0; --k) r *= b;
      return inv ? 1 / r : r;
    }
    return std::pow(b, (*this)(ex_));
  }
  throw ArgumentError("symbolic::Evaluator: cannot evaluate this expression");
}

}  // namespace eldyn::symbolic
