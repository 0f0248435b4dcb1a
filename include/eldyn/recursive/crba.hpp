// The composite-rigid-body algorithm, by its name: recursive::mass_matrix and crba
// (mass_matrix.hpp).
#pragma once

#include <eldyn/recursive/mass_matrix.hpp>
