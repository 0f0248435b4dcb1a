#include <eldyn/data.hpp>

namespace eldyn {

Data::Data(const Model& model)
    : n(model.n()),
      X_world(static_cast<size_t>(n), Eigen::Isometry3d::Identity()),
      axis_world(static_cast<size_t>(n), Eigen::Vector3d::Zero()),
      com_world(static_cast<size_t>(n), Eigen::Vector3d::Zero()),
      I_world(static_cast<size_t>(n), Eigen::Matrix3d::Zero()),
      Jv(static_cast<size_t>(n), Matrix3X::Zero(3, n)),
      Jw(static_cast<size_t>(n), Matrix3X::Zero(3, n)),
      M(Eigen::MatrixXd::Zero(n, n)),
      dM(static_cast<size_t>(n), Eigen::MatrixXd::Zero(n, n)),
      christoffel(static_cast<size_t>(n), Eigen::MatrixXd::Zero(n, n)),
      C(Eigen::MatrixXd::Zero(n, n)),
      Mdot(Eigen::MatrixXd::Zero(n, n)),
      g(Eigen::VectorXd::Zero(n)),
      tau_f(Eigen::VectorXd::Zero(n)),
      tau(Eigen::VectorXd::Zero(n)),
      qdd(Eigen::VectorXd::Zero(n)),
      llt(n),
      sin_q(Eigen::VectorXd::Zero(n)),
      cos_q(Eigen::VectorXd::Ones(n)),
      Xup(static_cast<size_t>(n)),
      X0(static_cast<size_t>(n)),
      f_ext(static_cast<size_t>(n)),
      v(static_cast<size_t>(n)),
      d(Eigen::VectorXd::Zero(n)),
      d_inv(Eigen::VectorXd::Zero(n)),
      u(Eigen::VectorXd::Zero(n)),
      Cqd(Eigen::VectorXd::Zero(n)),
      b(Eigen::VectorXd::Zero(n)),
      hot{std::vector<packed::Transform>(static_cast<size_t>(n)),
          std::vector<packed::Motion>(static_cast<size_t>(n)),
          std::vector<packed::Motion>(static_cast<size_t>(n)),
          std::vector<packed::Force>(static_cast<size_t>(n)),
          std::vector<packed::BackTransform>(static_cast<size_t>(n)),
          std::vector<packed::Motion>(static_cast<size_t>(n)),
          std::vector<packed::Inertia>(static_cast<size_t>(n)),
          std::vector<packed::Motion>(static_cast<size_t>(n)),
          std::vector<packed::ArticulatedInertia>(static_cast<size_t>(n)),
          std::vector<packed::Force>(static_cast<size_t>(n)),
          std::vector<packed::Force>(static_cast<size_t>(n * n)),
          std::vector<packed::Motion>(static_cast<size_t>(n * n))},
      Minv(Eigen::MatrixXd::Zero(n, n)),
      J(Matrix6X::Zero(6, n)),
      S_world(static_cast<size_t>(n)),
      Sdot_world(static_cast<size_t>(n)),
      v_world(static_cast<size_t>(n)),
      IC_world(static_cast<size_t>(n)),
      ICdot_world(static_cast<size_t>(n)),
      hC_world(static_cast<size_t>(n)),
      hC(static_cast<size_t>(n)),
      CTqd(Eigen::VectorXd::Zero(n)),
      chr_U(Eigen::Matrix<double, 18, Eigen::Dynamic>::Zero(18, n)),
      chr_V(Eigen::Matrix<double, 18, Eigen::Dynamic>::Zero(18, n)),
      chr_chain(static_cast<size_t>(n), 0),
      J6(Matrix6X::Zero(6, n)),
      tmp_n(Eigen::VectorXd::Zero(n)) {}

Data::~Data() = default;
Data::Data(const Data&) = default;
Data::Data(Data&&) noexcept = default;
Data& Data::operator=(const Data&) = default;
Data& Data::operator=(Data&&) noexcept = default;

}  // namespace eldyn
