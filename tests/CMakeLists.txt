find_package(GTest REQUIRED)
find_package(nlohmann_json REQUIRED)
include(GoogleTest)

# The built programs the tests run as processes (std::system, whose /bin/sh is the host's): the
# tool and the iLQR example, or in a cross build a host script that starts each under the
# emulator (CMAKE_CROSSCOMPILING_EMULATOR, cmake/toolchains/).
set(ELDYN_TEST_CLI "$<$<TARGET_EXISTS:eldyn_cli>:$<TARGET_FILE:eldyn_cli>>")
set(ELDYN_TEST_ILQR "$<$<TARGET_EXISTS:eldyn_ilqr>:$<TARGET_FILE:eldyn_ilqr>>")
if(CMAKE_CROSSCOMPILING AND CMAKE_CROSSCOMPILING_EMULATOR)
  list(JOIN CMAKE_CROSSCOMPILING_EMULATOR " " ELDYN_TEST_EMULATOR)
  foreach(program IN ITEMS cli ilqr)
    if(TARGET eldyn_${program})
      set(script ${CMAKE_CURRENT_BINARY_DIR}/emulated/eldyn_${program})
      file(GENERATE OUTPUT ${script}
           CONTENT "#!/bin/sh\nexec ${ELDYN_TEST_EMULATOR} \"$<TARGET_FILE:eldyn_${program}>\" \"$@\"\n"
           FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE
                            WORLD_READ WORLD_EXECUTE)
      string(TOUPPER ${program} upper)
      set(ELDYN_TEST_${upper} ${script})
    endif()
  endforeach()
endif()

# every tests/test_*.cpp goes into one executable, linked against the library as a user links
# it (its public API only); tests that need an oracle library or the library's private headers
# live in their own executables (below)
file(GLOB ELDYN_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(eldyn_tests ${ELDYN_TEST_SOURCES})
find_package(Threads REQUIRED)
target_link_libraries(eldyn_tests PRIVATE eldyn GTest::gtest_main nlohmann_json::nlohmann_json
                      Threads::Threads)
# designated initializers of the builder API leave members defaulted on purpose
target_compile_options(eldyn_tests PRIVATE -Wall -Wextra -Wno-missing-field-initializers)
target_compile_definitions(eldyn_tests PRIVATE
  ELDYN_MODELS_DIR="${PROJECT_SOURCE_DIR}/models"
  ELDYN_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  ELDYN_CLI="${ELDYN_TEST_CLI}"
  ELDYN_ILQR="${ELDYN_TEST_ILQR}")
# the CLI tests run the built tool, test_example_ilqr.cpp the iLQR example; yaml-cpp reads check
# values in test_dh.cpp
if(TARGET eldyn_cli)
  add_dependencies(eldyn_tests eldyn_cli)
endif()
if(TARGET eldyn_ilqr)
  add_dependencies(eldyn_tests eldyn_ilqr)
endif()
target_link_libraries(eldyn_tests PRIVATE yaml-cpp)
gtest_discover_tests(eldyn_tests DISCOVERY_TIMEOUT 60)

# The whole suite once more on every kernel variant this machine runs (ELDYN_ISA forces the
# variant; the unprefixed run above uses the one the dispatch chooses), when there is a choice:
# a build with one variant (-DELDYN_NATIVE=ON) would run the same twice.
set(ELDYN_TEST_VARIANTS ${ELDYN_VARIANTS})
list(LENGTH ELDYN_VARIANTS ELDYN_VARIANT_COUNT)
if(ELDYN_VARIANT_COUNT LESS 2)
  set(ELDYN_TEST_VARIANTS "")
endif()
include(CheckCXXSourceRuns)
foreach(v IN LISTS ELDYN_TEST_VARIANTS)
  eldyn_variant_traits(${v} tag flags runs)
  check_cxx_source_runs("int main() {
    #if defined(__x86_64__) || defined(__i386__)
    __builtin_cpu_init();
    #endif
    return (${runs}) ? 0 : 1; }" ELDYN_CPU_RUNS_${tag})
  if(ELDYN_CPU_RUNS_${tag})
    gtest_discover_tests(eldyn_tests DISCOVERY_TIMEOUT 60 TEST_PREFIX "isa_${v}/"
                         PROPERTIES ENVIRONMENT ELDYN_ISA=${v})
  endif()
endforeach()

# The symbolic engine (libeldyn_symbolic, on GiNaC) and `eldyn derive`: their own executable,
# run once (they call no recursive kernel, so the per-variant runs would repeat the same work).
if(TARGET eldyn_symbolic)
  file(GLOB ELDYN_SYMBOLIC_TEST_SOURCES CONFIGURE_DEPENDS
       ${CMAKE_CURRENT_SOURCE_DIR}/symbolic/test_*.cpp)
  add_executable(eldyn_symbolic_tests ${ELDYN_SYMBOLIC_TEST_SOURCES})
  target_include_directories(eldyn_symbolic_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(eldyn_symbolic_tests PRIVATE eldyn_symbolic GTest::gtest_main)
  target_link_libraries(eldyn_symbolic_tests PRIVATE ${CMAKE_DL_LIBS})  # test_codegen: dlopen
  target_compile_options(eldyn_symbolic_tests PRIVATE -Wall -Wextra -Wno-missing-field-initializers)
  target_compile_definitions(eldyn_symbolic_tests PRIVATE
    ELDYN_MODELS_DIR="${PROJECT_SOURCE_DIR}/models"
    ELDYN_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    ELDYN_CLI="${ELDYN_TEST_CLI}")
  if(TARGET eldyn_cli)
    add_dependencies(eldyn_symbolic_tests eldyn_cli)
  endif()
  gtest_discover_tests(eldyn_symbolic_tests DISCOVERY_TIMEOUT 60)
endif()

# The hot path allocates nothing: its own executable, since it replaces the global operator new
# and delete; run, like eldyn_tests, once per kernel variant this machine runs.
add_executable(eldyn_alloc_tests allocations/test_allocations.cpp)
target_include_directories(eldyn_alloc_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(eldyn_alloc_tests PRIVATE eldyn GTest::gtest_main)
target_compile_options(eldyn_alloc_tests PRIVATE -Wall -Wextra)
target_compile_definitions(eldyn_alloc_tests PRIVATE
  ELDYN_MODELS_DIR="${PROJECT_SOURCE_DIR}/models"
  ELDYN_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(eldyn_alloc_tests DISCOVERY_TIMEOUT 60)
foreach(v IN LISTS ELDYN_TEST_VARIANTS)
  eldyn_variant_traits(${v} tag flags runs)
  if(ELDYN_CPU_RUNS_${tag})
    gtest_discover_tests(eldyn_alloc_tests DISCOVERY_TIMEOUT 60 TEST_PREFIX "isa_${v}/"
                         PROPERTIES ENVIRONMENT ELDYN_ISA=${v})
  endif()
endforeach()

# One shared Model, several threads with their own Data: its own executable, so that the
# ThreadSanitizer job (scripts/sanitize thread) builds only this and the library.
add_executable(eldyn_thread_tests threads/test_threads.cpp)
target_include_directories(eldyn_thread_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(eldyn_thread_tests PRIVATE eldyn GTest::gtest_main Threads::Threads)
target_compile_options(eldyn_thread_tests PRIVATE -Wall -Wextra)
target_compile_definitions(eldyn_thread_tests PRIVATE
  ELDYN_MODELS_DIR="${PROJECT_SOURCE_DIR}/models"
  ELDYN_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(eldyn_thread_tests DISCOVERY_TIMEOUT 60)

# The library's private pieces against their references: the packed algebra against
# spatial.hpp, the vectorized sin/cos against libm (compiled here, with the test's flags).
add_executable(eldyn_internal_tests internal/test_packed.cpp internal/test_sincos.cpp
               ${PROJECT_SOURCE_DIR}/src/math/sincos.cpp)
target_include_directories(eldyn_internal_tests PRIVATE ${PROJECT_SOURCE_DIR}/src
                           ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(eldyn_internal_tests PRIVATE eldyn GTest::gtest_main)
target_compile_options(eldyn_internal_tests PRIVATE -Wall -Wextra -Wno-psabi)
gtest_discover_tests(eldyn_internal_tests DISCOVERY_TIMEOUT 60)

# No kernel object defines a shared (weak) symbol outside its instruction set's namespace: an
# AVX-512 copy of an inline function could otherwise be linked into the plain x86-64 path.
foreach(v IN LISTS ELDYN_VARIANTS)
  eldyn_variant_traits(${v} tag flags runs)
  # the toolchain's nm (CMAKE_NM): a cross build's objects are not the host's
  add_test(NAME KernelSymbols.${tag}
           COMMAND ${CMAKE_COMMAND} -E env NM=${CMAKE_NM}
                   bash ${CMAKE_CURRENT_SOURCE_DIR}/check_kernel_symbols.sh ${tag}
                   "$<TARGET_OBJECTS:eldyn_kernels_${tag}>"
           COMMAND_EXPAND_LISTS)
endforeach()
add_subdirectory(kdl)  # eldyn_kdl_tests: cross-check against Orocos KDL, when it is found (ELDYN_TEST_KDL)
add_subdirectory(mujoco)  # eldyn_mjcf_tests: the MJCF loader against MuJoCo, when the library reads MJCF
add_subdirectory(oracle)  # eldyn_corpus_oracle: any file against KDL / MuJoCo (scripts/corpus-sweep)
add_subdirectory(docs)  # Docs.blocks: the code blocks of README.md and docs/*.md run as written

# a user's program against the installed library (find_package), built with plain flags, with
# AVX2 and with the sanitizers, where this machine runs AVX2: the same results, bit for bit
# (x86-64 only: the question means nothing on another processor, nor in a cross build)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$" AND NOT CMAKE_CROSSCOMPILING)
  set(CMAKE_REQUIRED_FLAGS "-mavx2 -mfma")
  check_cxx_source_runs("
    #include <immintrin.h>
    int main() { __m256d a = _mm256_set1_pd(1.0); a = _mm256_fmadd_pd(a, a, a);
                 return __builtin_cpu_supports(\"avx2\") && _mm256_cvtsd_f64(a) == 2.0 ? 0 : 1; }"
    ELDYN_CAN_RUN_AVX2)
  unset(CMAKE_REQUIRED_FLAGS)
else()
  set(ELDYN_CAN_RUN_AVX2 OFF)
endif()
if(ELDYN_CAN_RUN_AVX2)
  add_test(NAME Consumer.InstalledLibraryAnyFlags
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.sh ${PROJECT_BINARY_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/consumer)
endif()

# `eldyn view` (tests/view/): the page's data against the library and the tool's messages, in
# an executable of its own that runs the tool (the viewer is tested without relinking the suite)
if(TARGET eldyn_cli)
  add_executable(eldyn_view_tests view/test_cli_view.cpp)
  target_include_directories(eldyn_view_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(eldyn_view_tests PRIVATE eldyn GTest::gtest_main
                        nlohmann_json::nlohmann_json)
  target_compile_options(eldyn_view_tests PRIVATE -Wall -Wextra)
  target_compile_definitions(eldyn_view_tests PRIVATE
    ELDYN_MODELS_DIR="${PROJECT_SOURCE_DIR}/models"
    ELDYN_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    ELDYN_CLI="${ELDYN_TEST_CLI}")
  add_dependencies(eldyn_view_tests eldyn_cli)
  gtest_discover_tests(eldyn_view_tests DISCOVERY_TIMEOUT 60)
endif()

# the viewer's page in a real browser (viewer/test/browser.mjs: Debian's Chromium driven by
# Playwright): where the viewer is bundled; the script skips itself (exit code 77) without
# Chromium or playwright-core. Its pages and screenshots go into build/view/.
if(TARGET eldyn_cli AND ELDYN_NODE AND ELDYN_VIEWER_MISSING STREQUAL "")
  add_test(NAME View.Browser
           COMMAND ${ELDYN_NODE} ${PROJECT_SOURCE_DIR}/viewer/test/browser.mjs
                   $<TARGET_FILE:eldyn_cli> ${CMAKE_CURRENT_SOURCE_DIR}/data
                   ${PROJECT_SOURCE_DIR}/models ${PROJECT_BINARY_DIR}/view)
  set_tests_properties(View.Browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)
else()
  message(STATUS "eldyn: the viewer's browser test is left out (no viewer in this build)")
endif()
