// Dormand-Prince RK5(4)7FM with error control and dense output (closed_loop.hpp). The
// coefficients: Dormand & Prince, J. Comput. Appl. Math. 6 (1980); the dense output and the
// step-size control: Hairer, Norsett & Wanner, Solving ODE I (1993), Secs. II.4-II.6.
#include <algorithm>
#include <cmath>

#include "closed_loop.hpp"

namespace eldyn::simulation::detail {
namespace {

// the Butcher tableau: c, a (rows 2..7); row 7 is the 5th-order solution b (FSAL)
constexpr double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
constexpr double a21 = 1.0 / 5;
constexpr double a31 = 3.0 / 40, a32 = 9.0 / 40;
constexpr double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
constexpr double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561,
                 a54 = -212.0 / 729;
constexpr double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247, a64 = 49.0 / 176,
                 a65 = -5103.0 / 18656;
constexpr double a71 = 35.0 / 384, a73 = 500.0 / 1113, a74 = 125.0 / 192, a75 = -2187.0 / 6784,
                 a76 = 11.0 / 84;
// the error estimate: b - b^ (5th minus 4th order weights)
constexpr double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920, e5 = -17253.0 / 339200,
                 e6 = 22.0 / 525, e7 = -1.0 / 40;
// the dense output's 4th-order correction
constexpr double d1 = -12715105075.0 / 11282082432, d3 = 87487479700.0 / 32700410799,
                 d4 = -10690763975.0 / 1880347072, d5 = 701980252875.0 / 199316789632,
                 d6 = -1453857185.0 / 822651844, d7 = 69997945.0 / 29380423;
// step-size control: h_new = h min(fac_max, max(fac_min, safety err^(-1/5)))
constexpr double safety = 0.9, fac_min = 0.2, fac_max = 10;

}  // namespace

DormandPrince::DormandPrince(int size, double rtol, double atol) : rtol_(rtol), atol_(atol) {
  for (Eigen::VectorXd* v : {&k1_, &k2_, &k3_, &k4_, &k5_, &k6_, &k7_, &x_stage_, &x_new_, &err_,
                             &r1_, &r2_, &r3_, &r4_, &r5_})
    v->setZero(size);
}

void DormandPrince::restart(ClosedLoop& f, double t, const Eigen::VectorXd& x) {
  f.derivative(t, x, k1_);
}

// || v ||, the RMS of v_i / (atol + rtol max(|x_i|, |x_new_i|))
double DormandPrince::error_norm(const Eigen::VectorXd& v) const {
  double sum = 0;
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    const double scale = atol_ + rtol_ * std::max(std::abs(x_stage_[i]), std::abs(x_new_[i]));
    sum += (v[i] / scale) * (v[i] / scale);
  }
  return std::sqrt(sum / static_cast<double>(v.size()));
}

double DormandPrince::initial_step(ClosedLoop& f, double t, const Eigen::VectorXd& x,
                                   double h_max) {
  // d0 = ||x||, d1 = ||f(x)||; h0 = 0.01 d0 / d1; d2 = ||f(x + h0 f) - f|| / h0;
  // h1 = (0.01 / max(d1, d2))^(1/5); h = min(100 h0, h1, h_max)
  x_stage_ = x;
  x_new_ = x;
  const double d0 = error_norm(x), d1 = error_norm(k1_);
  double h0 = (d0 < 1e-5 || d1 < 1e-5) ? 1e-6 : 0.01 * d0 / d1;
  h0 = std::min(h0, h_max);
  x_new_ = x + h0 * k1_;
  f.derivative(t + h0, x_new_, k2_);
  x_new_ = x;
  err_ = k2_ - k1_;
  const double d2 = error_norm(err_) / h0;
  const double dmax = std::max(d1, d2);
  const double h1 = dmax <= 1e-15 ? std::max(1e-6, h0 * 1e-3) : std::pow(0.01 / dmax, 0.2);
  return std::min({100 * h0, h1, h_max});
}

bool DormandPrince::try_step(ClosedLoop& f, double t, double h, const Eigen::VectorXd& x,
                             double& h_next) {
  // the stages k2..k7 (k1 = f(t, x) from the last step: first same as last)
  x_stage_ = x + h * (a21 * k1_);
  f.derivative(t + c2 * h, x_stage_, k2_);
  x_stage_ = x + h * (a31 * k1_ + a32 * k2_);
  f.derivative(t + c3 * h, x_stage_, k3_);
  x_stage_ = x + h * (a41 * k1_ + a42 * k2_ + a43 * k3_);
  f.derivative(t + c4 * h, x_stage_, k4_);
  x_stage_ = x + h * (a51 * k1_ + a52 * k2_ + a53 * k3_ + a54 * k4_);
  f.derivative(t + c5 * h, x_stage_, k5_);
  x_stage_ = x + h * (a61 * k1_ + a62 * k2_ + a63 * k3_ + a64 * k4_ + a65 * k5_);
  f.derivative(t + h, x_stage_, k6_);
  // x_new = x + h sum b_i k_i (5th order), k7 = f(t + h, x_new)
  x_new_ = x + h * (a71 * k1_ + a73 * k3_ + a74 * k4_ + a75 * k5_ + a76 * k6_);
  f.derivative(t + h, x_new_, k7_);
  // err = h sum e_i k_i, measured against atol + rtol max(|x|, |x_new|)
  err_ = h * (e1 * k1_ + e3 * k3_ + e4 * k4_ + e5 * k5_ + e6 * k6_ + e7 * k7_);
  x_stage_ = x;
  const double err = error_norm(err_);
  if (!std::isfinite(err)) {
    h_next = fac_min * h;
    last_rejected_ = true;
    return false;
  }
  const double fac = err == 0 ? fac_max : safety * std::pow(err, -0.2);
  if (err > 1) {
    h_next = h * std::max(fac_min, std::min(1.0, fac));
    last_rejected_ = true;
    return false;
  }
  // accepted: no growth right after a rejection
  h_next = h * std::clamp(fac, fac_min, last_rejected_ ? 1.0 : fac_max);
  last_rejected_ = false;
  // the interpolant x(t + theta h) = r1 + theta (r2 + (1 - theta) (r3 + theta (r4 + (1 - theta)
  // r5)))
  r1_ = x;
  r2_ = x_new_ - x;
  r3_ = h * k1_ - r2_;
  r4_ = r2_ - h * k7_ - r3_;
  r5_ = h * (d1 * k1_ + d3 * k3_ + d4 * k4_ + d5 * k5_ + d6 * k6_ + d7 * k7_);
  return true;
}

void DormandPrince::advance(Eigen::VectorXd& x) {
  x = x_new_;
  k1_ = k7_;
}

void DormandPrince::interpolate(double theta, Eigen::VectorXd& out) const {
  const double u = 1 - theta;
  out = r1_ + theta * (r2_ + u * (r3_ + theta * (r4_ + u * r5_)));
}

}  // namespace eldyn::simulation::detail
