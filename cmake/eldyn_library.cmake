# eldyn_add_library(NAME VARIANTS): the eldyn shared library with its recursive kernels
# compiled once per kernel variant in VARIANTS (plainest first; at run time the last one the
# CPU runs is chosen, src/recursive/dispatch.cpp). A variant is one of
#   x86-64      -march=x86-64      every x86-64 CPU
#   x86-64-v3   -march=x86-64-v3   AVX2, FMA, BMI2 (Haswell, Zen and later)
#   x86-64-v4   -march=x86-64-v4   AVX-512 F/BW/CD/DQ/VL (Skylake-X, Zen 4 and later)
#   armv8-a     -march=armv8-a     every 64-bit ARM CPU (aarch64; Advanced SIMD, i.e. NEON)
#   native      -march=native      this machine only
#   generic     no -march flag     any other processor
# The kernel objects of each variant are target NAME_kernels_<tag>.

set(ELDYN_KERNEL_SOURCES
  src/recursive/aba.cpp src/recursive/christoffel.cpp src/recursive/coriolis.cpp
  src/recursive/derivatives.cpp
  src/recursive/crba.cpp src/recursive/dense.cpp src/recursive/jacobians.cpp src/recursive/minv.cpp
  src/recursive/momentum.cpp src/recursive/observer.cpp
  src/recursive/regressor.cpp src/recursive/rnea.cpp src/recursive/table.cpp
  src/recursive/task_space.cpp
  src/recursive/transforms.cpp
  src/math/sincos.cpp)

# The variants this processor can have: x86-64 gets the three levels, aarch64 one armv8-a build
# (the portable kernels, whose GCC vector extensions lower to NEON), others one generic build.
function(eldyn_default_variants out)
  if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
    set(${out} x86-64 x86-64-v3 x86-64-v4 PARENT_SCOPE)
  elseif(CMAKE_SYSTEM_PROCESSOR MATCHES "^(aarch64|arm64|ARM64)$")
    set(${out} armv8-a PARENT_SCOPE)
  else()
    set(${out} generic PARENT_SCOPE)
  endif()
endfunction()

# tag (a C++ identifier), compiler flags and the run-time test of one variant
function(eldyn_variant_traits variant tag flags runs)
  string(REPLACE "-" "_" t "${variant}")
  set(${tag} ${t} PARENT_SCOPE)
  if(variant MATCHES "^(x86-64|armv8)")
    set(${flags} -march=${variant} PARENT_SCOPE)
  elseif(variant STREQUAL "native")
    set(${flags} -march=native PARENT_SCOPE)
  else()
    set(${flags} "" PARENT_SCOPE)
  endif()
  if(variant MATCHES "^x86-64-v[234]$" AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    set(${runs} "__builtin_cpu_supports(\"${variant}\")" PARENT_SCOPE)
  elseif(variant STREQUAL "x86-64-v3")
    # clang (14) knows no level names: the features the kernels use
    set(${runs} "__builtin_cpu_supports(\"avx2\") && __builtin_cpu_supports(\"fma\") && __builtin_cpu_supports(\"bmi2\")" PARENT_SCOPE)
  elseif(variant STREQUAL "x86-64-v4")
    set(${runs} "__builtin_cpu_supports(\"avx512f\") && __builtin_cpu_supports(\"avx512bw\") && __builtin_cpu_supports(\"avx512cd\") && __builtin_cpu_supports(\"avx512dq\") && __builtin_cpu_supports(\"avx512vl\")" PARENT_SCOPE)
  elseif(variant STREQUAL "x86-64-v2")
    set(${runs} "__builtin_cpu_supports(\"sse4.2\") && __builtin_cpu_supports(\"popcnt\")" PARENT_SCOPE)
  else()
    # x86-64, armv8-a (every aarch64 CPU), native (the build machine), generic: always runs
    set(${runs} 1 PARENT_SCOPE)
  endif()
endfunction()

# what every translation unit of the library is compiled with
function(eldyn_library_flags target)
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${target} PUBLIC Eigen3::Eigen)
  # -Wno-psabi: the packed algebra's vectors are passed only to always-inlined functions, so no
  # call ever uses the AVX calling convention that g++ and clang warn about without AVX
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wno-psabi)
  # One Eigen alignment inside the library, whatever each translation unit's instruction set:
  # heap buffers (Data's members) aligned to 64 bytes, so that a program compiled with AVX or
  # AVX-512, whose Eigen assumes 32 or 64, may read them with aligned loads; fixed-size members
  # aligned to 16 bytes at most (none of them is in the interface, types.hpp).
  target_compile_definitions(${target} PRIVATE EIGEN_MAX_ALIGN_BYTES=64
                                               EIGEN_MAX_STATIC_ALIGN_BYTES=16)
  set_target_properties(${target} PROPERTIES CXX_VISIBILITY_PRESET hidden
                                             VISIBILITY_INLINES_HIDDEN ON)
endfunction()

function(eldyn_add_library name variants)
  file(GLOB_RECURSE all CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*.cpp)
  # src/symbolic/ is its own library (eldyn_symbolic, on GiNaC): libeldyn does not depend on it
  list(FILTER all EXCLUDE REGEX "^${PROJECT_SOURCE_DIR}/src/symbolic/")
  set(kernels "")
  foreach(k IN LISTS ELDYN_KERNEL_SOURCES)
    list(APPEND kernels ${PROJECT_SOURCE_DIR}/${k})
  endforeach()
  list(REMOVE_ITEM all ${kernels})
  add_library(${name} SHARED ${all})
  eldyn_library_flags(${name})
  # Outside the kernels no a*b+c is fused into one multiply-add: g++ fuses them in C++ wherever
  # the target has FMA (aarch64 always), which on x86-64 only the kernels of x86-64-v3/v4 have.
  # So the model building, the loaders' checks and the Lagrange path round alike on every
  # processor (an exact cancellation, like a point mass on its joint's axis, stays exact).
  target_compile_options(${name} PRIVATE -ffp-contract=off)
  target_link_libraries(${name} PRIVATE urdfdom::urdfdom_model yaml-cpp Ceres::ceres NLopt::nlopt
                                         tinyxml2::tinyxml2)
  # MJCF through MuJoCo (src/io/mjcf.cpp), when the top CMakeLists found it
  if(ELDYN_HAVE_MUJOCO)
    target_include_directories(${name} SYSTEM PRIVATE ${ELDYN_MUJOCO_INCLUDE_DIR})
    target_link_libraries(${name} PRIVATE ${ELDYN_MUJOCO_LIBRARY})
    target_compile_definitions(${name} PRIVATE ELDYN_HAVE_MUJOCO=1)
  endif()
  set(gen ${CMAKE_CURRENT_BINARY_DIR}/${name}_generated)
  set(list_text "")
  foreach(v IN LISTS variants)
    eldyn_variant_traits(${v} tag flags runs)
    add_library(${name}_kernels_${tag} OBJECT ${kernels})
    eldyn_library_flags(${name}_kernels_${tag})
    # -O3 whatever the build type: a kernel compiled without inlining would emit its inline
    # helpers out of line (tests/check_kernel_symbols.sh)
    target_compile_options(${name}_kernels_${tag} PRIVATE ${flags} -O3)
    target_compile_definitions(${name}_kernels_${tag} PRIVATE ELDYN_ISA=${tag}
                               ELDYN_ISA_NAME="${v}")
    target_sources(${name} PRIVATE $<TARGET_OBJECTS:${name}_kernels_${tag}>)
    string(APPEND list_text " X(${tag}, \"${v}\", ${runs})")
  endforeach()
  file(WRITE ${gen}/eldyn_kernel_variants.hpp.tmp
    "// Generated by cmake/eldyn_library.cmake: X(tag, name, runs on this CPU), plainest first.\n"
    "#pragma once\n#define ELDYN_KERNEL_VARIANTS(X)${list_text}\n")
  file(COPY_FILE ${gen}/eldyn_kernel_variants.hpp.tmp ${gen}/eldyn_kernel_variants.hpp
       ONLY_IF_DIFFERENT)
  target_include_directories(${name} PRIVATE ${gen})
  set_target_properties(${name} PROPERTIES VERSION ${PROJECT_VERSION}
                                           SOVERSION ${PROJECT_VERSION_MAJOR})
endfunction()
