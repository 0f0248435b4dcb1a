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
file(GLOB_RECURSE ELDYN_SOURCES CONFIGURE_DEPENDS src/*.cpp)
add_library(eldyn ${ELDYN_SOURCES})
add_library(eldyn::eldyn ALIAS eldyn)
target_include_directories(eldyn PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(eldyn PUBLIC Eigen3::Eigen PRIVATE urdfdom::urdfdom_model yaml-cpp)
target_compile_options(eldyn PRIVATE -Wall -Wextra)
# packed.hpp's always-inlined 32-byte vector functions: GCC's note that their ABI differs
# with and without AVX concerns out-of-line copies, of which there are none
target_compile_options(eldyn PUBLIC $<$<CXX_COMPILER_ID:GNU>:-Wno-psabi>)
# Eigen aligns member data to 16 bytes on plain x86-64 and to 32 with AVX: code built with
# -mavx against this library would lay out its structs differently. Capping the alignment for
# every user of the target keeps the layouts equal (EIGEN_MAX_ALIGN_BYTES); Eigen's heap
# buffers are made and freed only inside the library (Data's special members are out of line,
# data.cpp), since Eigen 3.4 frees 32-byte-aligned buffers differently whatever the cap.
target_compile_definitions(eldyn PUBLIC EIGEN_MAX_ALIGN_BYTES=16)

# --- the command-line tool ---
if(ELDYN_BUILD_APPS)
  find_package(CLI11 REQUIRED)
  find_package(nlohmann_json REQUIRED)
  file(GLOB ELDYN_APP_SOURCES CONFIGURE_DEPENDS apps/eldyn/*.cpp)
  add_executable(eldyn_cli ${ELDYN_APP_SOURCES})
  set_target_properties(eldyn_cli PROPERTIES OUTPUT_NAME eldyn)
  target_link_libraries(eldyn_cli PRIVATE eldyn CLI11::CLI11 nlohmann_json::nlohmann_json)
  target_compile_options(eldyn_cli PRIVATE -Wall -Wextra)
  install(TARGETS eldyn_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

# --- install: library, headers, CMake package, bundled models ---
install(TARGETS eldyn EXPORT eldynTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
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
