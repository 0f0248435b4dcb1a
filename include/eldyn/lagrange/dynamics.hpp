// The Euler-Lagrange equations of motion, derived the textbook way (Spong, Hutchinson &
// Vidyasagar, "Robot Modeling and Control", 2006, Ch. 7; docs/theory.md maps each step to a
// function):
//
//   M(q) qdd + C(q, qd) qd + g(q) + tau_f(qd) = tau + sum_i J_i^T F_i
//
// The reference path, O(n^3)-O(n^4): the recursive algorithms are checked against it.
// Every function takes the state, recomputes what it needs and writes into Data; none
// allocates. Arguments are checked (ArgumentError). This header includes every step.
#pragma once

#include <eldyn/lagrange/christoffel.hpp>
#include <eldyn/lagrange/compute_all.hpp>
#include <eldyn/lagrange/coriolis.hpp>
#include <eldyn/lagrange/derivatives.hpp>
#include <eldyn/lagrange/energy.hpp>
#include <eldyn/lagrange/factorization.hpp>
#include <eldyn/lagrange/forward_dynamics.hpp>
#include <eldyn/lagrange/gravity.hpp>
#include <eldyn/lagrange/inverse_dynamics.hpp>
#include <eldyn/lagrange/mass_matrix.hpp>
#include <eldyn/lagrange/momentum.hpp>
