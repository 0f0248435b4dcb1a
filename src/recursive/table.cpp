// This variant's table of kernels (kernels.hpp), one per instruction set.
#include "kernels.hpp"

namespace eldyn::kernels {
inline namespace ELDYN_ISA {

// ELDYN_ISA_NAME: the variant's name, given by the build ("x86-64-v3")
const Table table = {ELDYN_ISA_NAME,    &inverse_dynamics,
                     &gravity,          &coriolis_forces,
                     &bias_forces,      &mass_matrix,
                     &forward_dynamics, &mass_matrix_inverse,
                     &coriolis_matrix,  &coriolis_transpose_forces,
                     &christoffel,      &jacobians};

}  // namespace ELDYN_ISA
}  // namespace eldyn::kernels
