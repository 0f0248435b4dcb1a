# Docs.blocks: every code block of README.md and docs/*.md that is meant to run runs as written
# (run_blocks.py: the convention, one pytest case per block named FILE:LINE), against the tool,
# the Python module and the library of this build, in temporary directories.
# The Python the module is built for (python/CMakeLists.txt prefers Debian's /usr/bin/python3).
if(Python_EXECUTABLE)
  set(ELDYN_DOCS_PYTHON ${Python_EXECUTABLE})
elseif(EXISTS /usr/bin/python3)
  set(ELDYN_DOCS_PYTHON /usr/bin/python3)
else()
  find_program(ELDYN_DOCS_PYTHON python3 REQUIRED)
endif()
get_target_property(ELDYN_DOCS_EIGEN Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
list(TRANSFORM ELDYN_DOCS_EIGEN PREPEND "-isystem ")
list(JOIN ELDYN_DOCS_EIGEN " " ELDYN_DOCS_EIGEN)
add_test(NAME Docs.blocks
         COMMAND ${ELDYN_DOCS_PYTHON} -m pytest -v -rs -p no:cacheprovider --durations=5
                 tests/docs/run_blocks.py
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(Docs.blocks PROPERTIES TIMEOUT 900 ENVIRONMENT
  "PYTHONDONTWRITEBYTECODE=1;\
ELDYN_SOURCE_DIR=${PROJECT_SOURCE_DIR};\
ELDYN_CLI=$<$<TARGET_EXISTS:eldyn_cli>:$<TARGET_FILE:eldyn_cli>>;\
ELDYN_PYTHON_DIR=$<$<TARGET_EXISTS:_eldyn>:$<TARGET_FILE_DIR:_eldyn>/..>;\
ELDYN_HAVE_SYMBOLIC=$<TARGET_EXISTS:eldyn_symbolic>;\
ELDYN_CXX=${CMAKE_CXX_COMPILER};\
ELDYN_CXX_FLAGS=-I${PROJECT_SOURCE_DIR}/include ${ELDYN_DOCS_EIGEN};\
ELDYN_LIBRARY=$<TARGET_FILE:eldyn>")
