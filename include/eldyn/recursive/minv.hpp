// M(q)^-1, by its short name: recursive::mass_matrix_inverse (mass_matrix_inverse.hpp).
#pragma once

#include <eldyn/recursive/mass_matrix_inverse.hpp>
