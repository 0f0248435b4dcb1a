# The benchmark: one Google Benchmark executable per library, see bench/README.md. Enabled
# with -DELDYN_BUILD_BENCH=ON (off by default); scripts/bench configures, builds and runs it.
# Targets:
#   bench_eldyn         linked against libeldyn as the README builds it: every kernel variant,
#                       chosen at run time (ELDYN_ISA forces one: x86-64 for the plain build,
#                       x86-64-v3 under callgrind, which has no AVX-512)
#   bench_eldyn_native  linked against the same library with -march=native kernels only
#   bench_kdl, bench_mujoco, bench_dart   the Debian peers, generic -O3 (their headers' flags)
find_package(benchmark REQUIRED)
find_package(nlohmann_json REQUIRED)

set(ELDYN_BENCH_MODELS_DIR ${CMAKE_CURRENT_SOURCE_DIR}/models)

function(eldyn_bench_common target)
  target_compile_definitions(${target} PRIVATE ELDYN_BENCH_MODELS_DIR="${ELDYN_BENCH_MODELS_DIR}")
  target_link_libraries(${target} PRIVATE benchmark::benchmark nlohmann_json::nlohmann_json)
  target_compile_options(${target} PRIVATE -Wall -Wextra)
endfunction()

# --- eldyn: the library as the README builds it, and the same with native kernels ---
add_executable(bench_eldyn EXCLUDE_FROM_ALL bench_eldyn.cpp)
target_link_libraries(bench_eldyn PRIVATE eldyn)
eldyn_bench_common(bench_eldyn)
if(NOT ELDYN_NATIVE)
  eldyn_add_library(eldyn_native native)
  set_target_properties(eldyn_native PROPERTIES EXCLUDE_FROM_ALL ON)
  add_executable(bench_eldyn_native EXCLUDE_FROM_ALL bench_eldyn.cpp)
  target_link_libraries(bench_eldyn_native PRIVATE eldyn_native)
  eldyn_bench_common(bench_eldyn_native)
endif()

# --- Orocos KDL 1.5.1: its config exports variables only (see tests/kdl/CMakeLists.txt) ---
find_package(orocos_kdl QUIET)
if(orocos_kdl_FOUND)
  find_library(ELDYN_BENCH_KDL_LIBRARY NAMES ${orocos_kdl_LIBRARIES} orocos-kdl REQUIRED)
  find_path(ELDYN_BENCH_KDL_INCLUDE_DIR kdl/chain.hpp REQUIRED)
  add_executable(bench_kdl EXCLUDE_FROM_ALL bench_kdl.cpp)
  target_include_directories(bench_kdl SYSTEM PRIVATE ${ELDYN_BENCH_KDL_INCLUDE_DIR} ${orocos_kdl_INCLUDE_DIRS})
  target_link_libraries(bench_kdl PRIVATE ${ELDYN_BENCH_KDL_LIBRARY} urdfdom::urdfdom_model Eigen3::Eigen)
  eldyn_bench_common(bench_kdl)
else()
  message(STATUS "eldyn bench: Orocos KDL not found, bench_kdl not built")
endif()

# --- MuJoCo 2.2.2: Debian's mujoco::mujoco target lists a missing include directory
#     (/usr/include/libqhull_r/), so use the library and header directly ---
find_library(ELDYN_BENCH_MUJOCO_LIBRARY NAMES mujoco)
find_path(ELDYN_BENCH_MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
if(ELDYN_BENCH_MUJOCO_LIBRARY AND ELDYN_BENCH_MUJOCO_INCLUDE_DIR)
  add_executable(bench_mujoco EXCLUDE_FROM_ALL bench_mujoco.cpp)
  target_include_directories(bench_mujoco SYSTEM PRIVATE ${ELDYN_BENCH_MUJOCO_INCLUDE_DIR})
  target_link_libraries(bench_mujoco PRIVATE ${ELDYN_BENCH_MUJOCO_LIBRARY} Eigen3::Eigen)
  eldyn_bench_common(bench_mujoco)
else()
  message(STATUS "eldyn bench: MuJoCo not found, bench_mujoco not built")
endif()

# --- DART 6.12 ---
find_package(DART 6 QUIET COMPONENTS utils-urdf)
if(DART_FOUND)
  add_executable(bench_dart EXCLUDE_FROM_ALL bench_dart.cpp)
  target_link_libraries(bench_dart PRIVATE dart dart-utils-urdf Eigen3::Eigen)
  eldyn_bench_common(bench_dart)
else()
  message(STATUS "eldyn bench: DART not found, bench_dart not built")
endif()

# --- the generated code (`eldyn codegen`) beside eldyn's recursive algorithms ---
if(TARGET eldyn_symbolic)
  include(codegen/models.cmake)
else()
  message(STATUS "eldyn bench: no symbolic engine, bench_codegen not built")
endif()
