# The Python module `eldyn` (docs/python.md): the extension eldyn._eldyn (pybind11, NumPy) and
# the pure-Python package around it (python/eldyn/). Target eldyn_python builds both into
# ${CMAKE_CURRENT_BINARY_DIR}/eldyn, a package that imports from the build tree:
#   PYTHONPATH=build/python python3 -c "import eldyn"
# `cmake --install build --component python` copies it, with libeldyn (and libeldyn_symbolic)
# beside the extension, into ELDYN_PYTHON_INSTALL_DIR (default: Debian's /usr/local site
# directory, which Debian's python3 searches).
#
# Debian's python3 (/usr/bin/python3) is preferred over any other python3 on PATH (a pyenv shim):
# python3-numpy, python3-dask and the peers are installed for it. -DPython_EXECUTABLE=... chooses.
if(NOT Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
endif()
find_package(Python 3.8 COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
if(Python_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
if(NOT Python_FOUND OR NOT pybind11_FOUND)
  message(WARNING "eldyn: no Python module (needs python3-dev and pybind11-dev: scripts/install-deps)")
  return()
endif()

# one translation unit per part of the module (src/common.hpp lists them), module.cpp calls each
set(ELDYN_PY_SOURCES
    src/module.cpp src/common.cpp src/model.cpp src/io.cpp src/kinematics.cpp src/parameters.cpp
    src/identification.cpp src/task_space.cpp
    src/recursive.cpp src/lagrange.cpp src/batch.cpp src/control.cpp src/task_control.cpp
    src/simulation.cpp
    src/builder.cpp src/identities.cpp src/symbolic.cpp)
# NO_EXTRAS: no link-time optimization (a serial LTO link of the units took longer than
# compiling them and warned); the extension calls into libeldyn, where the time is spent
pybind11_add_module(_eldyn MODULE NO_EXTRAS ${ELDYN_PY_SOURCES})
target_link_libraries(_eldyn PRIVATE eldyn)
if(TARGET eldyn_symbolic)
  target_link_libraries(_eldyn PRIVATE eldyn_symbolic)
  target_compile_definitions(_eldyn PRIVATE ELDYN_HAVE_SYMBOLIC=1)
endif()
# eldyn.view: the viewer's page writer (viewer/), built with the command-line tool
if(TARGET eldyn_view)
  target_sources(_eldyn PRIVATE src/view.cpp)
  target_link_libraries(_eldyn PRIVATE eldyn_view)
  target_compile_definitions(_eldyn PRIVATE ELDYN_HAVE_VIEW=1)
endif()
target_compile_options(_eldyn PRIVATE -Wall -Wextra -Wno-psabi)
# the extension lands in the package directory; it finds libeldyn beside it once installed and
# in the build tree (build RPATH) before
set(ELDYN_PY_PACKAGE_DIR ${CMAKE_CURRENT_BINARY_DIR}/eldyn)
set_target_properties(_eldyn PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${ELDYN_PY_PACKAGE_DIR}
                                        INSTALL_RPATH "$ORIGIN")

# the pure-Python files, copied into the package directory at build time
file(GLOB ELDYN_PY_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/eldyn/*.py
     ${CMAKE_CURRENT_SOURCE_DIR}/eldyn/*.pyi ${CMAKE_CURRENT_SOURCE_DIR}/eldyn/py.typed)
set(ELDYN_PY_COPIES "")
foreach(f IN LISTS ELDYN_PY_FILES)
  get_filename_component(name ${f} NAME)
  add_custom_command(OUTPUT ${ELDYN_PY_PACKAGE_DIR}/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${f} ${ELDYN_PY_PACKAGE_DIR}/${name}
                     DEPENDS ${f} VERBATIM)
  list(APPEND ELDYN_PY_COPIES ${ELDYN_PY_PACKAGE_DIR}/${name})
endforeach()
add_custom_target(eldyn_python ALL DEPENDS _eldyn ${ELDYN_PY_COPIES})

# --- install (component python) ---
if(NOT ELDYN_PYTHON_INSTALL_DIR)
  execute_process(COMMAND ${Python_EXECUTABLE} -c
    "import sysconfig as s; n = 'posix_local' if 'posix_local' in s.get_scheme_names() else None; print(s.get_path('platlib', n) if n else s.get_path('platlib'))"
    OUTPUT_VARIABLE ELDYN_PY_SITE OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(ELDYN_PYTHON_INSTALL_DIR ${ELDYN_PY_SITE} CACHE PATH
      "Where `cmake --install --component python` puts the package eldyn/")
endif()
message(STATUS "eldyn: Python module for ${Python_EXECUTABLE} (${Python_VERSION}), installs into ${ELDYN_PYTHON_INSTALL_DIR}")
install(TARGETS _eldyn LIBRARY DESTINATION ${ELDYN_PYTHON_INSTALL_DIR}/eldyn COMPONENT python
        EXCLUDE_FROM_ALL)
set(ELDYN_PY_LIBS eldyn)
if(TARGET eldyn_symbolic)
  list(APPEND ELDYN_PY_LIBS eldyn_symbolic)
endif()
install(TARGETS ${ELDYN_PY_LIBS} LIBRARY DESTINATION ${ELDYN_PYTHON_INSTALL_DIR}/eldyn
        COMPONENT python NAMELINK_SKIP EXCLUDE_FROM_ALL)
install(FILES ${ELDYN_PY_FILES} DESTINATION ${ELDYN_PYTHON_INSTALL_DIR}/eldyn COMPONENT python
        EXCLUDE_FROM_ALL)

# --- tests: the pytest suite (python/tests/) against the C++ values of an oracle program ---
if(ELDYN_BUILD_TESTS)
  find_package(nlohmann_json REQUIRED)
  add_executable(eldyn_py_oracle tests/oracle.cpp)
  target_link_libraries(eldyn_py_oracle PRIVATE eldyn nlohmann_json::nlohmann_json)
  target_compile_options(eldyn_py_oracle PRIVATE -Wall -Wextra)
  add_test(NAME Python.pytest
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(Python.pytest PROPERTIES TIMEOUT 600 ENVIRONMENT
    "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};ELDYN_PY_ORACLE=$<TARGET_FILE:eldyn_py_oracle>;ELDYN_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  add_dependencies(eldyn_python eldyn_py_oracle)
endif()
