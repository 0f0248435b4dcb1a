// The public functions of the recursive path (include/eldyn/recursive/): each describes its
// operation once for the front door (front_door.hpp: the inputs it checks, the Data members it
// writes) and calls the kernel of the instruction set this CPU runs (kernels.hpp, dispatch.cpp).
#include <eldyn/friction.hpp>
#include <eldyn/recursive/aba.hpp>
#include <eldyn/recursive/christoffel.hpp>
#include <eldyn/recursive/compute_all.hpp>
#include <eldyn/recursive/coriolis.hpp>
#include <eldyn/recursive/crba.hpp>
#include <eldyn/recursive/jacobians.hpp>
#include <eldyn/recursive/minv.hpp>
#include <eldyn/recursive/momentum.hpp>
#include <eldyn/recursive/rnea.hpp>

#include "../front_door.hpp"
#include "../pivots.hpp"
#include "kernels.hpp"
#include "observer_step_api.hpp"

namespace eldyn::recursive {
namespace {

using detail::BodyIndex, detail::Checked, detail::JacobianOut, detail::Q, detail::Qd, detail::Qdd,
    detail::Wrenches;
using detail::Columns, detail::Matrix, detail::Tensor, detail::Vector;

// the kernel table of this CPU and the workspace of data
const kernels::Table& K() {
  return kernels::active();
}
detail::Workspace& W(Data& data) {
  return detail::workspace(data);
}

}  // namespace

void inverse_dynamics(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd,
                      const VectorRef& qdd, std::span<const ExternalWrench> wrenches) {
  // tau = RNEA(q, qd, qdd) - sum J^T F
  detail::run<Vector<&Data::tau>>(
      model, data,
      [](const Model& m, Data& d, const auto& q, const auto& qd, const auto& qdd, auto f) {
        K().inverse_dynamics(m.tree(), W(d), m.gravity().data(), q.data(), qd.data(), qdd.data(), f,
                             d.tau.data());
      },
      Q{q}, Qd{qd}, Qdd{qdd}, Wrenches{wrenches});
}

void gravity(const Model& model, Data& data, const VectorRef& q) {
  // g = RNEA(q, 0, 0)
  detail::run<Vector<&Data::g>>(
      model, data,
      [](const Model& m, Data& d, const auto& q) {
        K().gravity(m.tree(), W(d), m.gravity().data(), q.data(), d.g.data());
      },
      Q{q});
}

void coriolis_forces(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd) {
  // C qd = RNEA(q, qd, 0) without gravity
  detail::run<Vector<&Data::Cqd>>(
      model, data,
      [](const Model& m, Data& d, const auto& q, const auto& qd) {
        K().coriolis_forces(m.tree(), W(d), q.data(), qd.data(), d.Cqd.data());
      },
      Q{q}, Qd{qd});
}

void bias_forces(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd) {
  // C qd + g = RNEA(q, qd, 0)
  detail::run<Vector<&Data::b>>(
      model, data,
      [](const Model& m, Data& d, const auto& q, const auto& qd) {
        K().bias_forces(m.tree(), W(d), m.gravity().data(), q.data(), qd.data(), d.b.data());
      },
      Q{q}, Qd{qd});
}

void mass_matrix(const Model& model, Data& data, const VectorRef& q) {
  // M = CRBA(q)
  detail::run<Matrix<&Data::M>>(
      model, data,
      [](const Model& m, Data& d, const auto& q) {
        K().mass_matrix(m.tree(), W(d), q.data(), d.M.data());
      },
      Q{q});
}

void generalized_momentum(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd) {
  // p = M(q) qd in O(n)
  detail::run<Vector<&Data::p>>(
      model, data,
      [](const Model& m, Data& d, const auto& q, const auto& qd) {
        K().generalized_momentum(m.tree(), W(d), q.data(), qd.data(), d.p.data());
      },
      Q{q}, Qd{qd});
}

void observer_terms(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd) {
  // p = M(q) qd and beta = g(q) - C(q, qd)^T qd in one pass
  detail::run<Vector<&Data::p>, Vector<&Data::beta>>(
      model, data,
      [](const Model& m, Data& d, const auto& q, const auto& qd) {
        K().observer_terms(m.tree(), W(d), m.gravity().data(), q.data(), qd.data(), d.p.data(),
                           d.beta.data(), nullptr);
      },
      Q{q}, Qd{qd});
}

void observer_step(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd,
                   const VectorRef& tau, const kernels::ObserverStep& step) {
  // p, beta and the observer's period in one pass; coupled joints: the terms in the model's
  // coordinates (observer_terms), then the period
  eldyn::detail::run_or(
      model, data,
      [&step](const Model& m, Data& d, const auto& q, const auto& qd, const auto&) {
        K().observer_terms(m.tree(), W(d), m.gravity().data(), q.data(), qd.data(), d.p.data(),
                           d.beta.data(), &step);
      },
      [&step](const Model& m, Data& d, const auto& q, const auto& qd, const auto&) {
        observer_terms(m, d, q, qd);
        K().observer_advance(step, m.n(), d.p.data(), d.beta.data());
      },
      Q{q}, Qd{qd}, Checked{"tau", tau});
}

void observer_advance(const kernels::ObserverStep& step, int n, const double* p, const double* b) {
  // the period alone (b already holds tau_f when step.tau_f is null)
  K().observer_advance(step, n, p, b);
}

void forward_dynamics(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd,
                      const VectorRef& tau, std::span<const ExternalWrench> wrenches) {
  // qdd = ABA(q, qd, tau + sum J^T F); coupled joints: mimic.hpp
  detail::run_or(
      model, data,
      [](const Model& m, Data& d, const auto& q, const auto& qd, const auto& tau, auto f) {
        K().forward_dynamics(m.tree(), W(d), m.gravity().data(), q.data(), qd.data(), tau.data(), f,
                             d.qdd.data());
        detail::check_pivots("forward dynamics", m, W(d).d.data());
      },
      mimic::recursive::forward_dynamics, Q{q}, Qd{qd}, Checked{"tau", tau}, Wrenches{wrenches});
}

namespace {

// the error path of M^-1: M again, and the joint of its first pivot that is not > 0
[[noreturn]] void not_positive_definite(const char* what, const Model& m, Data& d,
                                        const double* q) {
  Eigen::MatrixXd M(m.n(), m.n());
  K().mass_matrix(m.tree(), W(d), q, M.data());
  detail::throw_first_bad_pivot(what, m, M);
}

}  // namespace

void mass_matrix_inverse(const Model& model, Data& data, const VectorRef& q) {
  // M^-1 by CRBA and Cholesky; coupled joints: mimic.hpp
  detail::run_or(
      model, data,
      [](const Model& m, Data& d, const auto& q) {
        d.reserve_mass_matrix_inverse();
        if (!K().mass_matrix_inverse(m.tree(), W(d), q.data(), d.Minv.data())) [[unlikely]]
          not_positive_definite("mass matrix inverse", m, d, q.data());
      },
      mimic::recursive::mass_matrix_inverse, Q{q});
}

void coriolis_matrix(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd) {
  // C(q, qd), Christoffel-consistent
  detail::run<Matrix<&Data::C>>(
      model, data,
      [](const Model& m, Data& d, const auto& q, const auto& qd) {
        K().coriolis_matrix(m.tree(), W(d), q.data(), qd.data(), d.C.data());
      },
      Q{q}, Qd{qd});
}

void mass_matrix_dot(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd) {
  coriolis_matrix(model, data, q, qd);
  // Mdot = C + C^T
  data.Mdot.noalias() = data.C + data.C.transpose();
}

void coriolis_transpose_forces(const Model& model, Data& data, const VectorRef& q,
                               const VectorRef& qd) {
  // C(q, qd)^T qd
  detail::run<Vector<&Data::CTqd>>(
      model, data,
      [](const Model& m, Data& d, const auto& q, const auto& qd) {
        K().coriolis_transpose_forces(m.tree(), W(d), q.data(), qd.data(), d.CTqd.data());
      },
      Q{q}, Qd{qd});
}

void christoffel(const Model& model, Data& data, const VectorRef& q) {
  // c_ijk into christoffel[k](i, j)
  detail::run<Tensor<&Data::christoffel, &Data::reserve_christoffel>>(
      model, data,
      [](const Model& m, Data& d, const auto& q) {
        d.reserve_christoffel();
        detail::Workspace& w = W(d);
        for (int k = 0; k < m.n(); ++k) w.christoffel_k[k] = d.christoffel[k].data();
        K().christoffel(m.tree(), w, q.data());
      },
      Q{q});
}

void jacobians(const Model& model, Data& data, const VectorRef& q) {
  // J: the joints' motion axes in the root frame
  detail::run_kinematic<Columns<&Data::J>>(
      model, data,
      [](const Model& m, Data& d, const auto& q) {
        K().jacobians(m.tree(), W(d), q.data(), d.J.data());
      },
      Q{q});
}

void point_jacobian(const Model& model, Data& data, const VectorRef& q, int body,
                    const Eigen::Vector3d& p_world, Eigen::Ref<Matrix6X> J) {
  // column j of each supporting joint: [v_j + w_j x p; w_j], the velocity of the point p
  detail::run_kinematic(
      model, data,
      [](const Model& m, Data& d, const auto& q, int body, const Eigen::Vector3d& p,
         Eigen::Ref<Matrix6X> J) {
        K().jacobians(m.tree(), W(d), q.data(), d.J.data());
        J.setZero();
        for (int j = body; j >= 0; j = m.parent(j)) {
          const Eigen::Vector3d w = d.J.col(j).tail<3>();
          J.col(j).head<3>() = d.J.col(j).head<3>() + w.cross(p);
          J.col(j).tail<3>() = w;
        }
      },
      Q{q}, BodyIndex{body}, p_world, JacobianOut{"J", J});
}

void compute_all(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd) {
  mass_matrix(model, data, q);
  gravity(model, data, q);
  mass_matrix_dot(model, data, q, qd);
  christoffel(model, data, q);
  friction_torque(model, qd, data.tau_f);
}

}  // namespace eldyn::recursive
