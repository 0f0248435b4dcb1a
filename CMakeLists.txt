cmake_minimum_required(VERSION 3.25)
project(eldyn VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(ELDYN_BUILD_TESTS "Build the test suite" ON)
option(ELDYN_BUILD_APPS "Build the eldyn command-line tool" ON)

include(GNUInstallDirs)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)
find_package(yaml-cpp REQUIRED)
# identification (src/identification/): Ceres for the physically consistent fit, NLopt for the
# excitation trajectories, tinyxml2 to write the identified URDF
find_package(Ceres REQUIRED)
find_package(NLopt REQUIRED)
find_package(tinyxml2 REQUIRED)

# --- MJCF: read through MuJoCo's own parser and compiler (optional) ---
# Debian's mujoco::mujoco target (libmujoco-dev 2.2.2) lists a missing include directory
# (/usr/include/libqhull_r/), so the library and the header are found directly. Without them the
# library builds without MJCF: eldyn::load_mjcf then throws, saying so.
option(ELDYN_WITH_MJCF "Read MJCF models through MuJoCo (libmujoco), when it is found" ON)
set(ELDYN_HAVE_MUJOCO OFF)
if(ELDYN_WITH_MJCF)
  find_library(ELDYN_MUJOCO_LIBRARY NAMES mujoco)
  find_path(ELDYN_MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
  if(ELDYN_MUJOCO_LIBRARY AND ELDYN_MUJOCO_INCLUDE_DIR)
    set(ELDYN_HAVE_MUJOCO ON)
    message(STATUS "eldyn: MJCF through MuJoCo (${ELDYN_MUJOCO_LIBRARY})")
  else()
    message(STATUS "eldyn: MuJoCo not found, building without MJCF support")
  endif()
else()
  message(STATUS "eldyn: building without MJCF support (ELDYN_WITH_MJCF=OFF)")
endif()

# --- the library ---
# A shared library that exports only its API (ELDYN_API, -fvisibility=hidden): its own Eigen
# code and kernels can never mix with a program's copies compiled with other flags, and nothing
# of its build flags reaches the program. The recursive kernels are compiled once per
# instruction set and chosen at run time (cmake/eldyn_library.cmake, docs/architecture.md).
option(ELDYN_NATIVE "Compile the kernels for this machine only (-march=native) instead of the portable x86-64 / x86-64-v3 / x86-64-v4 variants" OFF)
include(cmake/eldyn_library.cmake)
if(ELDYN_NATIVE)
  set(ELDYN_VARIANTS native)
else()
  eldyn_default_variants(ELDYN_VARIANTS)
endif()
eldyn_add_library(eldyn "${ELDYN_VARIANTS}")
add_library(eldyn::eldyn ALIAS eldyn)
message(STATUS "eldyn: kernel variants ${ELDYN_VARIANTS}")

# --- the symbolic engine: closed-form equations of motion on GiNaC (docs/derive.md) ---
# Its own shared library, so that libeldyn does not depend on GiNaC; exported as the optional
# component `symbolic` of the package (find_package(eldyn COMPONENTS symbolic)).
option(ELDYN_BUILD_SYMBOLIC "Build the symbolic engine (libeldyn_symbolic, eldyn derive; needs GiNaC)" ON)
if(ELDYN_BUILD_SYMBOLIC)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(ELDYN_GINAC REQUIRED IMPORTED_TARGET ginac)
  file(GLOB ELDYN_SYMBOLIC_SOURCES CONFIGURE_DEPENDS src/symbolic/*.cpp)
  add_library(eldyn_symbolic SHARED ${ELDYN_SYMBOLIC_SOURCES})
  add_library(eldyn::eldyn_symbolic ALIAS eldyn_symbolic)
  target_link_libraries(eldyn_symbolic PUBLIC eldyn PkgConfig::ELDYN_GINAC)
  target_compile_options(eldyn_symbolic PRIVATE -Wall -Wextra)
  set_target_properties(eldyn_symbolic PROPERTIES CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
  message(STATUS "eldyn: symbolic engine on GiNaC ${ELDYN_GINAC_VERSION}")
endif()

# --- the command-line tool ---
if(ELDYN_BUILD_APPS)
  find_package(CLI11 REQUIRED)
  find_package(nlohmann_json REQUIRED)
  file(GLOB ELDYN_APP_SOURCES CONFIGURE_DEPENDS apps/eldyn/*.cpp)
  if(NOT ELDYN_BUILD_SYMBOLIC)
    list(REMOVE_ITEM ELDYN_APP_SOURCES ${PROJECT_SOURCE_DIR}/apps/eldyn/derive.cpp)
    list(REMOVE_ITEM ELDYN_APP_SOURCES ${PROJECT_SOURCE_DIR}/apps/eldyn/codegen.cpp)
  endif()
  list(REMOVE_ITEM ELDYN_APP_SOURCES ${PROJECT_SOURCE_DIR}/apps/eldyn/main.cpp)
  # the browser viewer (viewer/, docs/view.md): its page's script bundled when Node.js is there
  add_subdirectory(viewer)
  # the subcommands and run(), shared by the tool and the command-line fuzz target (fuzz/)
  add_library(eldyn_cli_core OBJECT ${ELDYN_APP_SOURCES})
  target_link_libraries(eldyn_cli_core PUBLIC eldyn eldyn_view CLI11::CLI11
                                              nlohmann_json::nlohmann_json)
  if(ELDYN_BUILD_SYMBOLIC)
    target_link_libraries(eldyn_cli_core PUBLIC eldyn_symbolic)
    target_compile_definitions(eldyn_cli_core PRIVATE ELDYN_HAVE_SYMBOLIC=1)
  endif()
  target_compile_options(eldyn_cli_core PRIVATE -Wall -Wextra)
  add_executable(eldyn_cli apps/eldyn/main.cpp)
  set_target_properties(eldyn_cli PROPERTIES OUTPUT_NAME eldyn)
  target_link_libraries(eldyn_cli PRIVATE eldyn_cli_core)
  target_compile_options(eldyn_cli PRIVATE -Wall -Wextra)
  set_target_properties(eldyn_cli PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
  install(TARGETS eldyn_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

# --- the examples (examples/): programs built on the library as a user builds them ---
include(CMakeDependentOption)
cmake_dependent_option(ELDYN_BUILD_EXAMPLES "Build the C++ examples in examples/ (eldyn_ilqr)" ON
                       "ELDYN_BUILD_APPS" OFF)
if(ELDYN_BUILD_EXAMPLES)
  add_subdirectory(examples/ilqr)
endif()

# --- install: library, headers, CMake package, bundled models ---
install(TARGETS eldyn EXPORT eldynTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(ELDYN_BUILD_SYMBOLIC)
  install(TARGETS eldyn_symbolic EXPORT eldynSymbolicTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(EXPORT eldynSymbolicTargets NAMESPACE eldyn:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/eldyn)
  install(DIRECTORY include/eldyn DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
else()
  install(DIRECTORY include/eldyn DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} PATTERN symbolic EXCLUDE)
endif()
install(DIRECTORY models/ DESTINATION ${CMAKE_INSTALL_DATADIR}/eldyn/models)
install(EXPORT eldynTargets NAMESPACE eldyn:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/eldyn)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/eldynConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/eldynConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/eldyn)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/eldynConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/eldynConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/eldynConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/eldyn)

if(ELDYN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# --- the Python module eldyn (python/, docs/python.md): pybind11 and NumPy, when found ---
option(ELDYN_BUILD_PYTHON "Build the Python module eldyn (pybind11, NumPy; docs/python.md)" ON)
if(ELDYN_BUILD_PYTHON)
  add_subdirectory(python)
endif()

# --- fuzz targets (fuzz/): libFuzzer executables with clang and ELDYN_BUILD_FUZZ, corpus replays
# in the test suite with any compiler ---
option(ELDYN_BUILD_FUZZ "Build the libFuzzer targets in fuzz/ (clang only; see fuzz/README.md)" OFF)
if(ELDYN_BUILD_TESTS OR ELDYN_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()

option(ELDYN_BUILD_BENCH "Build the benchmark in bench/ (Google Benchmark; KDL, MuJoCo, DART peers)" OFF)
if(ELDYN_BUILD_BENCH)
  add_subdirectory(bench)
endif()
