// This variant's table of kernels (kernels.hpp), one per instruction set: each member
// designated by the name of the kernel it holds.
#include "kernels.hpp"

namespace eldyn::kernels {
inline namespace ELDYN_ISA {

// ELDYN_ISA_NAME: the variant's name, given by the build ("x86-64-v3")
#define ELDYN_TABLE_ENTRY(kernel) .kernel = &kernel,
const Table table = {.name = ELDYN_ISA_NAME, ELDYN_KERNEL_LIST(ELDYN_TABLE_ENTRY)};
#undef ELDYN_TABLE_ENTRY

}  // namespace ELDYN_ISA
}  // namespace eldyn::kernels
