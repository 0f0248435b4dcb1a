#include <cstdio>
#include <eldyn/data.hpp>
#include <fstream>
#include <string>

#include "mimic.hpp"
#include "recursive/dense.hpp"
#include "recursive/workspace.hpp"

namespace eldyn {
namespace {

// The memory the machine has available, in bytes (Linux: MemAvailable of /proc/meminfo), or -1
// when it cannot be told.
double available_bytes() {
  std::ifstream meminfo("/proc/meminfo");
  for (std::string key; meminfo >> key;) {
    double kib = 0;
    if (key == "MemAvailable:" && meminfo >> kib) return kib * 1024;
    meminfo.ignore(1 << 10, '\n');
  }
  return -1;
}

// "8.0 GB", "512 MB"
std::string size_text(double bytes) {
  char buf[32];
  if (bytes >= 1e9)
    std::snprintf(buf, sizeof buf, "%.1f GB", bytes / 1e9);
  else
    std::snprintf(buf, sizeof buf, "%.0f MB", bytes / 1e6);
  return buf;
}

// Throws ResourceError unless `bytes` more fit in the available memory.
void check_fits(const std::string& what, int n, double bytes) {
  const double available = available_bytes();
  if (available >= 0 && bytes > available)
    throw ResourceError(what + ": needs " + size_text(bytes) + " for this " + std::to_string(n) +
                        "-joint model, more than the " + size_text(available) +
                        " of memory available");
}

// n zero n x n matrices, unless they exist already (no string is made on that path: a call
// after the first allocates nothing)
void reserve_tensor(std::vector<Eigen::MatrixXd>& t, int n, const char* what) {
  if (static_cast<int>(t.size()) == n) return;
  check_fits(std::string(what) + " (n x n x n doubles)", n, 8.0 * n * n * n);
  t.assign(static_cast<size_t>(n), Eigen::MatrixXd::Zero(n, n));
}

}  // namespace

Data::Data(const Model& model)
    : n(model.n()),
      M(Eigen::MatrixXd::Zero(n, n)),
      C(Eigen::MatrixXd::Zero(n, n)),
      Mdot(Eigen::MatrixXd::Zero(n, n)),
      g(Eigen::VectorXd::Zero(n)),
      tau_f(Eigen::VectorXd::Zero(n)),
      tau(Eigen::VectorXd::Zero(n)),
      qdd(Eigen::VectorXd::Zero(n)),
      p(Eigen::VectorXd::Zero(n)),
      Cqd(Eigen::VectorXd::Zero(n)),
      b(Eigen::VectorXd::Zero(n)),
      CTqd(Eigen::VectorXd::Zero(n)),
      beta(Eigen::VectorXd::Zero(n)),
      Minv(Eigen::MatrixXd::Zero(n, n)),
      J(Matrix6X::Zero(6, n)),
      dtau_dq(Eigen::MatrixXd::Zero(n, n)),
      dtau_dqd(Eigen::MatrixXd::Zero(n, n)),
      dqdd_dq(Eigen::MatrixXd::Zero(n, n)),
      dqdd_dqd(Eigen::MatrixXd::Zero(n, n)),
      X_world(static_cast<size_t>(model.num_bodies()), Pose::Identity()),
      axis_world(static_cast<size_t>(model.num_bodies()), Eigen::Vector3d::Zero()),
      com_world(static_cast<size_t>(model.num_bodies()), Eigen::Vector3d::Zero()),
      I_world(static_cast<size_t>(model.num_bodies()), Eigen::Matrix3d::Zero()),
      Jv(static_cast<size_t>(model.num_bodies()), Matrix3X::Zero(3, n)),
      Jw(static_cast<size_t>(model.num_bodies()), Matrix3X::Zero(3, n)),
      llt(n),
      J6(Matrix6X::Zero(6, n)),
      tmp_n(Eigen::VectorXd::Zero(n)),
      J6_derivatives(4, Matrix6X::Zero(6, n)),
      // the structure kept alive: the coupling with mimic joints, the tree without
      structure_(model.coupling_ ? std::shared_ptr<const void>(model.coupling_)
                                 : std::shared_ptr<const void>(model.tree_)),
      num_bodies_(model.num_bodies()),
      work_(std::make_unique<detail::Workspace>(n)),
      mimic_(model.coupling_ ? std::make_unique<detail::MimicWork>(model) : nullptr) {}

void Data::reserve_christoffel() {
  reserve_tensor(christoffel, n, "the Christoffel symbols");
  if (mimic_) mimic_->full.reserve_christoffel();  // the full model's, reduced from
}

void Data::reserve_mass_matrix_derivatives() {
  reserve_tensor(dM, n, "dM/dq");
  if (mimic_) mimic_->full.reserve_mass_matrix_derivatives();
}

void Data::reserve_mass_matrix_inverse() {
  // the dense inverse's factors (forward_dynamics_derivatives inverts densely at any n); beyond
  // kDenseJoints, M^-1's articulated-body recursions' forces and accelerations per unit torque
  const size_t s = kernels::spd_inverse_scratch(static_cast<size_t>(n));
  const size_t pairs = static_cast<size_t>(n) * static_cast<size_t>(n);
  const bool recursions = static_cast<size_t>(n) > kernels::kDenseJoints;
  if (work_->dense.size() == s && (!recursions || work_->F.size() == pairs)) return;
  check_fits("M^-1 (its factors, or the articulated-body recursions on n unit torques)", n,
             8.0 * s + (recursions ? 128.0 * n * n : 0.0));
  work_->dense.resize(s);
  if (!recursions) return;
  work_->F.resize(pairs);
  work_->P.resize(pairs);
}

void Data::reserve_regressors() {
  const long P = 15L * num_bodies_;
  if (Y.cols() == P && Y.rows() == n) return;
  check_fits("the regressors (2 n x 15 nb doubles)", n, 16.0 * n * static_cast<double>(P));
  Y = Eigen::MatrixXd::Zero(n, P);
  Y_p = Eigen::MatrixXd::Zero(n, P);
  y_E = Eigen::VectorXd::Zero(P);
  J6_regressor.assign(7, Matrix6X::Zero(6, n));
  if (mimic_) mimic_->full.reserve_regressors();
}

void Data::reserve_all() {
  reserve_regressors();
  reserve_christoffel();
  reserve_mass_matrix_derivatives();
  reserve_mass_matrix_inverse();
}

Data::~Data() = default;
Data::Data(const Data& o)
    : n(o.n),
      M(o.M),
      C(o.C),
      Mdot(o.Mdot),
      christoffel(o.christoffel),
      g(o.g),
      tau_f(o.tau_f),
      tau(o.tau),
      qdd(o.qdd),
      p(o.p),
      Cqd(o.Cqd),
      b(o.b),
      CTqd(o.CTqd),
      beta(o.beta),
      Minv(o.Minv),
      J(o.J),
      dtau_dq(o.dtau_dq),
      dtau_dqd(o.dtau_dqd),
      dqdd_dq(o.dqdd_dq),
      dqdd_dqd(o.dqdd_dqd),
      Lambda(o.Lambda),
      Lambda_inv(o.Lambda_inv),
      mu(o.mu),
      mu_qd(o.mu_qd),
      task_gravity(o.task_gravity),
      Jbar(o.Jbar),
      N(o.N),
      task_J(o.task_J),
      task_Jdot(o.task_Jdot),
      smallest_singular_value(o.smallest_singular_value),
      task_nm(o.task_nm),
      task_mn(o.task_mn),
      X_world(o.X_world),
      axis_world(o.axis_world),
      com_world(o.com_world),
      I_world(o.I_world),
      Jv(o.Jv),
      Jw(o.Jw),
      dM(o.dM),
      llt(o.llt),
      J6(o.J6),
      tmp_n(o.tmp_n),
      J6_derivatives(o.J6_derivatives),
      Y(o.Y),
      Y_p(o.Y_p),
      y_E(o.y_E),
      J6_regressor(o.J6_regressor),
      structure_(o.structure_),
      num_bodies_(o.num_bodies_),
      work_(std::make_unique<detail::Workspace>(*o.work_)),
      mimic_(o.mimic_ ? std::make_unique<detail::MimicWork>(*o.mimic_) : nullptr) {}
Data::Data(Data&&) noexcept = default;
Data& Data::operator=(const Data& o) {
  if (this != &o) *this = Data(o);
  return *this;
}
Data& Data::operator=(Data&&) noexcept = default;

namespace detail {

Workspace& workspace(Data& data) {
  return *data.work_;
}

MimicWork& mimic_work(Data& data) {
  return *data.mimic_;
}

}  // namespace detail
}  // namespace eldyn
