// The regressors of the recursive path (recursive/regressor.hpp): the body forces are linear in
// each body's 10 parameters, f_i = A_i pi_i, and row j of column block i is the joint axis S_j
// seen in body frame i against A_i (Atkeson, An & Hollerbach 1986), O(n^2); a kernel
// (kernels.hpp). Y is n x 15 n, column-major, laid out like pi (parameters.hpp).
#include <algorithm>
#include <cstring>

#include "../algebra/joint.hpp"
#include "transforms.hpp"

namespace eldyn::kernels {
inline namespace ELDYN_ISA {
namespace {

using namespace packed;
using detail::RegressorBlock;

// The body's motion in body frame i: velocity v, reference velocity v_r, reference
// acceleration a_r (gravity included).
struct BodyMotion {
  Motion a_r, v, v_r;
};

// A_i, f_i = A_i pi_i, by rows into out, for the Christoffel-consistent force
//   f = I a_r + 1/2 [v x* I v_r + I (v x v_r) + v_r x* I v]  (regressor.hpp).
// With u = a_r,v + w x v_r,v, alpha = a_r,w + 1/2 w x w_r (w, w_r the angular parts of v, v_r)
// and s_ab = 1/2 (w_a w_r,b + w_b w_r,a), its columns are
//   m:        n = 0,                     f = u
//   h:        n = -[u]x,                 f = [alpha]x + s - tr(s) 1
//   Ibar_ab:  n = E_ab alpha + 1/2 (w x E_ab w_r + w_r x E_ab w),  f = 0
// (for inverse dynamics v_r = v: u = a + w x v, alpha = wdot; f = I a + v x* I v).
void body_block(const BodyMotion& b, RegressorBlock& out) {
  const Vec uv = b.a_r.v + cross(b.v.w, b.v_r.v);
  const Vec av = b.a_r.w + 0.5 * cross(b.v.w, b.v_r.w);
  const Vec wv = b.v.w, rv = b.v_r.w;
  const double u[3] = {uv[0], uv[1], uv[2]}, a[3] = {av[0], av[1], av[2]};
  double s[3][3];
  for (int k = 0; k < 3; ++k)
    for (int l = 0; l < 3; ++l) s[k][l] = 0.5 * (wv[k] * rv[l] + wv[l] * rv[k]);
  const double tr = s[0][0] + s[1][1] + s[2][2];
  auto& A = out.row;
  // m and h: rows 0-2 (n) are [0, -[u]x], rows 3-5 (f) are [u, [alpha]x + s - tr 1]
  const double nu[3][3] = {{0, u[2], -u[1]}, {-u[2], 0, u[0]}, {u[1], -u[0], 0}};
  const double ax[3][3] = {{0, -a[2], a[1]}, {a[2], 0, -a[0]}, {-a[1], a[0], 0}};
  for (int k = 0; k < 3; ++k) {
    A[k][0] = 0;
    A[k + 3][0] = u[k];
    for (int l = 0; l < 3; ++l) {
      A[k][1 + l] = nu[k][l];
      A[k + 3][1 + l] = ax[k][l] + s[k][l] - (k == l ? tr : 0.0);
      A[k + 3][4 + 2 * l] = A[k + 3][5 + 2 * l] = 0;  // Ibar: no force
    }
  }
  // Ibar, [xx, xy, xz, yy, yz, zz]: rows 0-2 (n)
  const double cols[6][3] = {{a[0], s[0][2], -s[0][1]},
                             {a[1] - s[0][2], a[0] + s[1][2], s[0][0] - s[1][1]},
                             {a[2] + s[0][1], s[2][2] - s[0][0], a[0] - s[1][2]},
                             {-s[1][2], a[1], s[0][1]},
                             {s[1][1] - s[2][2], a[2] - s[0][1], a[1] + s[0][2]},
                             {s[1][2], -s[0][2], a[2]}};
  for (int p = 0; p < 6; ++p)
    for (int k = 0; k < 3; ++k) A[k][4 + p] = cols[p][k];
}

// w.XB0[i]: root -> body frame i, the aligned frame's iX_0 turned back by R_align
void body_transforms(const detail::Tree& t, detail::Workspace& w) {
  root_transforms(t, w);
  for (int i = 0; i < t.n; ++i) {
    const Transform X = full(w.X0[i]);
    Transform& B = w.XB0[i];
    for (int k = 0; k < 3; ++k) B.col[k] = rotate_back(t.X_align[i], X.col[k]);
    B.r = X.r;
  }
}

// the motion m of aligned frame i in body frame i (same origin)
ELDYN_PACKED Motion to_body(const detail::Tree& t, int i, const Motion& m) {
  return {rotate_back(t.X_align[i], m.w), rotate_back(t.X_align[i], m.v)};
}

// lanes 4c..4c+3 of row k of A_i
ELDYN_PACKED Vec lanes(const RegressorBlock& A, int k, int c) {
  Vec x;
  __builtin_memcpy(&x, &A.row[k][4 * c], sizeof x);
  return x;
}

// out(j, 10 i + p) = (S_j in body frame i) . A_i(:, p) for every joint j supporting body i (out
// zero elsewhere)
void project_on_axes(const detail::Tree& t, detail::Workspace& w, double* __restrict out) {
  const std::size_t n = static_cast<std::size_t>(t.n);
  for (int j = 0; j < t.n; ++j) w.S0[j] = joint::S_transformed_back(t.type[j], w.X0[j]);
  for (int i = 0; i < t.n; ++i) {
    double* col = out + 10 * n * static_cast<std::size_t>(i);
    // A_i's rows held for the ancestors' loop
    Vec A[6][3];
    for (int k = 0; k < 6; ++k)
      for (int c = 0; c < 3; ++c) A[k][c] = lanes(w.A[i], k, c);
    const Transform X = w.XB0[i];
    for (int j = i; j >= 0; j = t.parent[j]) {
      // s = BX0_i S0_j, row = s^T A_i
      const Motion s = apply(X, w.S0[j]);
      Vec r[3];
      for (int c = 0; c < 3; ++c)
        r[c] = broadcast<0>(s.w) * A[0][c] + broadcast<1>(s.w) * A[1][c] +
               broadcast<2>(s.w) * A[2][c] + broadcast<0>(s.v) * A[3][c] +
               broadcast<1>(s.v) * A[4][c] + broadcast<2>(s.v) * A[5][c];
      for (int p = 0; p < 10; ++p) col[static_cast<std::size_t>(p) * n + j] = r[p / 4][p % 4];
    }
  }
}

// v_i, v_r,i and a_r,i (gravity as the base's upward acceleration), then every A_i
template <bool kReference>
void forward_pass(const detail::Tree& t, detail::Workspace& w, const double* g0, const double* q,
                  const double* qd, const double* qd_r, const double* qdd_r) {
  joint_transforms(t, w, q);
  const Motion a0{Vec{}, g0 ? -load(g0) : Vec{}};
  for (int i = 0; i < t.n; ++i) {
    const int p = t.parent[i];
    const JointType type = t.type[i];
    // v_i = X v_p + S qd_i,  v_r,i = X v_r,p + S qd_r,i
    Motion v = p < 0 ? Motion{} : apply(w.Xup[i], w.v[p]);
    joint::add_S_times(type, qd[i], v);
    Motion vr = v;
    if constexpr (kReference) {
      vr = p < 0 ? Motion{} : apply(w.Xup[i], w.v_r[p]);
      joint::add_S_times(type, qd_r[i], vr);
    }
    // a_r,i = X a_r,p + S qdd_r,i + v_r,i x S qd_i
    Motion a = apply(w.Xup[i], p < 0 ? a0 : w.a[p]);
    if (qdd_r) joint::add_S_times(type, qdd_r[i], a);
    a += joint::cross_S(type, vr, qd[i]);
    w.v[i] = v;
    w.v_r[i] = vr;
    w.a[i] = a;
    // A_i in body frame i
    body_block(BodyMotion{to_body(t, i, a), to_body(t, i, v), to_body(t, i, vr)}, w.A[i]);
  }
}

// the rotor and friction columns: rotor x qdd_r (or qd), b x qd_r, Coulomb by sign qd, offset
void joint_columns(int n, const double* qd, const double* rate, const double* accel, bool offset,
                   double* Y) {
  const std::size_t N = static_cast<std::size_t>(n);
  for (std::size_t j = 0; j < N; ++j) {
    Y[(10 * N + j) * N + j] = accel[j];
    if (!rate) continue;
    double* f = Y + (11 * N + 4 * j) * N + j;
    f[0] = rate[j];
    f[N] = qd[j] > 0 ? 1.0 : 0.0;
    f[2 * N] = qd[j] < 0 ? 1.0 : 0.0;
    f[3 * N] = offset ? 1.0 : 0.0;
  }
}

}  // namespace

void inverse_dynamics_regressor(const detail::Tree& t, detail::Workspace& w, const double* g0,
                                const double* q, const double* qd, const double* qdd, double* Y) {
  std::memset(Y, 0,
              sizeof(double) * 15 * static_cast<std::size_t>(t.n) * static_cast<std::size_t>(t.n));
  forward_pass<false>(t, w, g0, q, qd, qd, qdd);
  body_transforms(t, w);
  project_on_axes(t, w, Y);
  joint_columns(t.n, qd, qd, qdd, true, Y);
}

void slotine_li_regressor(const detail::Tree& t, detail::Workspace& w, const double* g0,
                          const double* q, const double* qd, const double* qd_r,
                          const double* qdd_r, double* Y) {
  std::memset(Y, 0,
              sizeof(double) * 15 * static_cast<std::size_t>(t.n) * static_cast<std::size_t>(t.n));
  forward_pass<true>(t, w, g0, q, qd, qd_r, qdd_r);
  body_transforms(t, w);
  project_on_axes(t, w, Y);
  joint_columns(t.n, qd, qd_r, qdd_r, true, Y);
}

void momentum_regressor(const detail::Tree& t, detail::Workspace& w, const double* q,
                        const double* qd, double* Y) {
  std::memset(Y, 0,
              sizeof(double) * 15 * static_cast<std::size_t>(t.n) * static_cast<std::size_t>(t.n));
  // the momentum is the "force" I_i v_i: A_i with a_r = v_i and no velocity product
  joint_transforms(t, w, q);
  for (int i = 0; i < t.n; ++i) {
    Motion v = t.parent[i] < 0 ? Motion{} : apply(w.Xup[i], w.v[t.parent[i]]);
    joint::add_S_times(t.type[i], qd[i], v);
    w.v[i] = v;
    body_block(BodyMotion{to_body(t, i, v), Motion{}, Motion{}}, w.A[i]);
  }
  body_transforms(t, w);
  project_on_axes(t, w, Y);
  joint_columns(t.n, qd, nullptr, qd, false, Y);
}

void energy_regressor(const detail::Tree& t, detail::Workspace& w, const double* g0,
                      const double* q, const double* qd, double* y) {
  const std::size_t n = static_cast<std::size_t>(t.n);
  std::memset(y, 0, sizeof(double) * 15 * n);
  joint_transforms(t, w, q);
  body_transforms(t, w);
  const Vec g = load(g0);
  for (int i = 0; i < t.n; ++i) {
    Motion v = t.parent[i] < 0 ? Motion{} : apply(w.Xup[i], w.v[t.parent[i]]);
    joint::add_S_times(t.type[i], qd[i], v);
    w.v[i] = v;
    const Motion vb = to_body(t, i, v);
    // K_i = 1/2 m v.v + h . (v x w) + 1/2 w^T Ibar w;  P_i = -m g0 . o_i - h . (R_i^T g0)
    const Vec h = cross(vb.v, vb.w) - rotate(w.XB0[i], g);
    const Vec& o = vb.w;
    double* yi = y + 10 * i;
    yi[0] = 0.5 * dot(vb.v, vb.v) - dot(g, w.X0[i].r);
    for (int a = 0; a < 3; ++a) yi[1 + a] = h[a];
    const double I6[6] = {0.5 * o[0] * o[0], o[0] * o[1], o[0] * o[2],
                          0.5 * o[1] * o[1], o[1] * o[2], 0.5 * o[2] * o[2]};
    for (int p = 0; p < 6; ++p) yi[4 + p] = I6[p];
    y[10 * n + static_cast<std::size_t>(i)] = 0.5 * qd[i] * qd[i];
  }
}

}  // namespace ELDYN_ISA
}  // namespace eldyn::kernels
