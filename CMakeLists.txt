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

# --- the command-line tool ---
if(ELDYN_BUILD_APPS)
  find_package(CLI11 REQUIRED)
  find_package(nlohmann_json REQUIRED)
  file(GLOB ELDYN_APP_SOURCES CONFIGURE_DEPENDS apps/eldyn/*.cpp)
  add_executable(eldyn_cli ${ELDYN_APP_SOURCES})
  set_target_properties(eldyn_cli PROPERTIES OUTPUT_NAME eldyn)
  target_link_libraries(eldyn_cli PRIVATE eldyn CLI11::CLI11 nlohmann_json::nlohmann_json)
  target_compile_options(eldyn_cli PRIVATE -Wall -Wextra)
  set_target_properties(eldyn_cli PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
  install(TARGETS eldyn_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

# --- install: library, headers, CMake package, bundled models ---
install(TARGETS eldyn EXPORT eldynTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/eldyn DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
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

option(ELDYN_BUILD_BENCH "Build the benchmark in bench/ (Google Benchmark; KDL, MuJoCo, DART peers)" OFF)
if(ELDYN_BUILD_BENCH)
  add_subdirectory(bench)
endif()
