// Which kernel variant runs. The recursive algorithms are compiled once per instruction set
// (by default x86-64, x86-64-v3 with AVX2 and FMA, x86-64-v4 with AVX-512; armv8-a on 64-bit
// ARM) and the best one this CPU runs is chosen when first used; the environment variable
// ELDYN_ISA names another (for example ELDYN_ISA=x86-64 for the plain variant on AVX-512).
#pragma once

#include <eldyn/export.hpp>
#include <string>
#include <vector>

namespace eldyn {

/// The kernel variant this process runs: "x86-64", "x86-64-v3", "x86-64-v4", "armv8-a" (64-bit
/// ARM), "native" or "generic".
ELDYN_API const char* kernel_variant();

/// Every kernel variant compiled into the library, plainest first.
ELDYN_API std::vector<std::string> kernel_variants();

}  // namespace eldyn
