// The recursive Newton-Euler algorithm and the bias terms it gives (Featherstone, "Rigid Body
// Dynamics Algorithms", 2008, Table 5.1), by the algorithm's name: tau (inverse_dynamics.hpp),
// g (gravity.hpp), C qd and C qd + g (coriolis.hpp).
#pragma once

#include <eldyn/recursive/coriolis.hpp>
#include <eldyn/recursive/gravity.hpp>
#include <eldyn/recursive/inverse_dynamics.hpp>
