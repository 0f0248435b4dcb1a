// The kernel variants compiled into the library and the one the dispatch chooses
// (build_info.hpp, src/recursive/dispatch.cpp): the x86-64 levels on x86-64, one armv8-a
// variant on 64-bit ARM (or the one "native" variant of a -DELDYN_NATIVE=ON build).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <eldyn/build_info.hpp>
#include <string>
#include <vector>

namespace {

// the variant ELDYN_ISA forces ("" when unset): the isa_<variant>/ runs of the suite set it
std::string forced_variant() {
  const char* v = std::getenv("ELDYN_ISA");
  return v == nullptr ? std::string() : std::string(v);
}

bool native_build() {
  return eldyn::kernel_variants() == std::vector<std::string>{"native"};
}

}  // namespace

// the variants of this processor, plainest first
TEST(KernelVariant, ListsTheVariantsOfThisProcessor) {
  const std::vector<std::string> variants = eldyn::kernel_variants();
  if (native_build()) GTEST_SKIP() << "a -march=native build has the one variant \"native\"";
#if defined(__x86_64__)
  EXPECT_EQ(variants, (std::vector<std::string>{"x86-64", "x86-64-v3", "x86-64-v4"}));
#elif defined(__aarch64__)
  EXPECT_EQ(variants, std::vector<std::string>{"armv8-a"});
#else
  EXPECT_EQ(variants, std::vector<std::string>{"generic"});
#endif
}

// the active variant is one of them, the forced one where ELDYN_ISA names one
TEST(KernelVariant, ActiveIsACompiledVariant) {
  const std::string active = eldyn::kernel_variant();
  const std::vector<std::string> variants = eldyn::kernel_variants();
  EXPECT_NE(std::find(variants.begin(), variants.end(), active), variants.end()) << active;
  const std::string forced = forced_variant();
  if (!forced.empty() && std::find(variants.begin(), variants.end(), forced) != variants.end()) {
    EXPECT_EQ(active, forced);
  }
}

// unforced, the dispatch picks the best variant this CPU runs
TEST(KernelVariant, ActiveIsTheBestThisCpuRuns) {
  if (native_build()) GTEST_SKIP() << "a -march=native build has the one variant \"native\"";
  if (!forced_variant().empty()) GTEST_SKIP() << "ELDYN_ISA=" << forced_variant() << " is set";
  const std::string active = eldyn::kernel_variant();
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
  // g++ knows the level names (clang 14 does not)
  __builtin_cpu_init();
  const char* best = __builtin_cpu_supports("x86-64-v4")   ? "x86-64-v4"
                     : __builtin_cpu_supports("x86-64-v3") ? "x86-64-v3"
                                                           : "x86-64";
  EXPECT_EQ(active, best);
#elif defined(__x86_64__)
  EXPECT_EQ(active.rfind("x86-64", 0), 0u) << active;
#elif defined(__aarch64__)
  EXPECT_EQ(active, "armv8-a");
#else
  EXPECT_EQ(active, "generic");
#endif
}
