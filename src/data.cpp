#include <eldyn/data.hpp>

#include "recursive/workspace.hpp"

namespace eldyn {
namespace {

std::vector<Eigen::MatrixXd> zero_tensor(int n) {
  return std::vector<Eigen::MatrixXd>(static_cast<size_t>(n), Eigen::MatrixXd::Zero(n, n));
}

}  // namespace

Data::Data(const Model& model)
    : n(model.n()),
      M(Eigen::MatrixXd::Zero(n, n)),
      C(Eigen::MatrixXd::Zero(n, n)),
      Mdot(Eigen::MatrixXd::Zero(n, n)),
      christoffel(zero_tensor(n)),
      g(Eigen::VectorXd::Zero(n)),
      tau_f(Eigen::VectorXd::Zero(n)),
      tau(Eigen::VectorXd::Zero(n)),
      qdd(Eigen::VectorXd::Zero(n)),
      Cqd(Eigen::VectorXd::Zero(n)),
      b(Eigen::VectorXd::Zero(n)),
      CTqd(Eigen::VectorXd::Zero(n)),
      Minv(Eigen::MatrixXd::Zero(n, n)),
      J(Matrix6X::Zero(6, n)),
      X_world(static_cast<size_t>(n), Pose::Identity()),
      axis_world(static_cast<size_t>(n), Eigen::Vector3d::Zero()),
      com_world(static_cast<size_t>(n), Eigen::Vector3d::Zero()),
      I_world(static_cast<size_t>(n), Eigen::Matrix3d::Zero()),
      Jv(static_cast<size_t>(n), Matrix3X::Zero(3, n)),
      Jw(static_cast<size_t>(n), Matrix3X::Zero(3, n)),
      dM(zero_tensor(n)),
      llt(n),
      J6(Matrix6X::Zero(6, n)),
      tmp_n(Eigen::VectorXd::Zero(n)),
      structure_(model.tree_),
      work_(std::make_unique<detail::Workspace>(n)) {}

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
      Cqd(o.Cqd),
      b(o.b),
      CTqd(o.CTqd),
      Minv(o.Minv),
      J(o.J),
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
      structure_(o.structure_),
      work_(std::make_unique<detail::Workspace>(*o.work_)) {}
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

}  // namespace detail
}  // namespace eldyn
