// eldyn: the Euler-Lagrange dynamics of robot manipulators. The one include for users.
//
//   const eldyn::Model model = eldyn::load_model("panda.urdf");  // immutable, shareable
//   eldyn::Data data(model);                                     // one workspace per thread
//   eldyn::rnea(model, data, q, qd, qdd);                        // data.tau, O(n)
//   eldyn::lagrange::compute_all(model, data, q, qd);            // M, dM, c_ijk, C, Mdot, g
//
// The two paths to the same quantities, named alike (docs/architecture.md):
// each quantity in a header of the same name on both paths (recursive/gravity.hpp and
// lagrange/gravity.hpp, ...):
//   recursive::  inverse_dynamics (rnea), mass_matrix (crba), forward_dynamics (aba), gravity,
//                coriolis_matrix, mass_matrix_dot, christoffel, generalized_momentum,
//                compute_all, and the recursive-only coriolis_forces, bias_forces,
//                coriolis_transpose_forces, mass_matrix_inverse, jacobians, point_jacobian;
//   lagrange::   inverse_dynamics, mass_matrix, forward_dynamics, gravity, coriolis_matrix,
//                mass_matrix_dot, christoffel, generalized_momentum, compute_all,
//                inverse_dynamics_derivatives, forward_dynamics_derivatives, and the
//                textbook-only mass_matrix_derivatives, kinetic_energy, potential_energy,
//                generalized_forces, and the other factorization of C,
//                alternative_coriolis_matrix (factorization.hpp);
//   identities:: the physical identities as error measures (what `eldyn check` reports).
// Built on them:
//   simulation:: Simulator (RK4, symplectic Euler, RK45 on ABA), limits, saturation, friction;
//   control::    PdGravity, ComputedTorque, SlotineLi (one Controller interface), Setpoint,
//                Quintic, Sinusoid trajectories, with_parameter_error.
#pragma once

#include <eldyn/build_info.hpp>
#include <eldyn/control/adaptive_slotine_li.hpp>
#include <eldyn/control/computed_torque.hpp>
#include <eldyn/control/controller.hpp>
#include <eldyn/control/factory.hpp>
#include <eldyn/control/model_error.hpp>
#include <eldyn/control/momentum_observer.hpp>
#include <eldyn/control/pd_gravity.hpp>
#include <eldyn/control/slotine_li.hpp>
#include <eldyn/control/task_controllers.hpp>
#include <eldyn/control/task_trajectory.hpp>
#include <eldyn/control/trajectory.hpp>
#include <eldyn/data.hpp>
#include <eldyn/error.hpp>
#include <eldyn/friction.hpp>
#include <eldyn/identification/excitation.hpp>
#include <eldyn/identities.hpp>
#include <eldyn/io/dh.hpp>
#include <eldyn/io/load.hpp>
#include <eldyn/io/mjcf.hpp>
#include <eldyn/io/urdf.hpp>
#include <eldyn/kinematics.hpp>
#include <eldyn/lagrange/christoffel.hpp>
#include <eldyn/lagrange/compute_all.hpp>
#include <eldyn/lagrange/coriolis.hpp>
#include <eldyn/lagrange/derivatives.hpp>
#include <eldyn/lagrange/dynamics.hpp>
#include <eldyn/lagrange/energy.hpp>
#include <eldyn/lagrange/factorization.hpp>
#include <eldyn/lagrange/forward_dynamics.hpp>
#include <eldyn/lagrange/gravity.hpp>
#include <eldyn/lagrange/inverse_dynamics.hpp>
#include <eldyn/lagrange/mass_matrix.hpp>
#include <eldyn/lagrange/momentum.hpp>
#include <eldyn/lagrange/regressor.hpp>
#include <eldyn/model.hpp>
#include <eldyn/model_builder.hpp>
#include <eldyn/parameters.hpp>
#include <eldyn/recursive/christoffel.hpp>
#include <eldyn/recursive/compute_all.hpp>
#include <eldyn/recursive/coriolis.hpp>
#include <eldyn/recursive/derivatives.hpp>
#include <eldyn/recursive/forward_dynamics.hpp>
#include <eldyn/recursive/gravity.hpp>
#include <eldyn/recursive/inverse_dynamics.hpp>
#include <eldyn/recursive/jacobians.hpp>
#include <eldyn/recursive/mass_matrix.hpp>
#include <eldyn/recursive/mass_matrix_inverse.hpp>
#include <eldyn/recursive/momentum.hpp>
#include <eldyn/recursive/regressor.hpp>
#include <eldyn/simulation/simulator.hpp>
#include <eldyn/task_space.hpp>
#include <eldyn/types.hpp>
#include <eldyn/wrench.hpp>
