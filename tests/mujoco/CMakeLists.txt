# eldyn's MJCF loader against MuJoCo itself (mj_rne, mj_crb, mj_passive, mj_kinematics) on the
# MJCF files of tests/data/mjcf/, and the converter that made most of them from URDF
# (scripts/urdf-to-mjcf). Built when the library reads MJCF (ELDYN_HAVE_MUJOCO, top
# CMakeLists.txt); run once, not per kernel variant (the loader calls no kernel of its own).
if(NOT ELDYN_HAVE_MUJOCO)
  message(STATUS "eldyn tests: the library reads no MJCF, the MJCF tests are not built")
  return()
endif()

# URDF -> MJCF through MuJoCo (the data in tests/data/mjcf/; scripts/urdf-to-mjcf runs it)
add_executable(eldyn_urdf_to_mjcf ${CMAKE_CURRENT_SOURCE_DIR}/urdf_to_mjcf.cpp)
target_include_directories(eldyn_urdf_to_mjcf SYSTEM PRIVATE ${ELDYN_MUJOCO_INCLUDE_DIR})
target_link_libraries(eldyn_urdf_to_mjcf PRIVATE ${ELDYN_MUJOCO_LIBRARY})
target_compile_options(eldyn_urdf_to_mjcf PRIVATE -Wall -Wextra)

# the loader on MuJoCo's own files (test_mjcf.cpp), on files written for a current MuJoCo
# (test_mjcf_current.cpp) and cut by root, tips and locks (test_mjcf_subtree.cpp)
add_executable(eldyn_mjcf_tests ${CMAKE_CURRENT_SOURCE_DIR}/test_mjcf.cpp
               ${CMAKE_CURRENT_SOURCE_DIR}/test_mjcf_current.cpp
               ${CMAKE_CURRENT_SOURCE_DIR}/test_mjcf_subtree.cpp)
target_include_directories(eldyn_mjcf_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_include_directories(eldyn_mjcf_tests SYSTEM PRIVATE ${ELDYN_MUJOCO_INCLUDE_DIR})
target_link_libraries(eldyn_mjcf_tests PRIVATE eldyn ${ELDYN_MUJOCO_LIBRARY} tinyxml2::tinyxml2
                      GTest::gtest_main)
target_compile_options(eldyn_mjcf_tests PRIVATE -Wall -Wextra -Wno-missing-field-initializers)
target_compile_definitions(eldyn_mjcf_tests PRIVATE
  ELDYN_MODELS_DIR="${PROJECT_SOURCE_DIR}/models"
  ELDYN_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
  ELDYN_CLI="${ELDYN_TEST_CLI}")
if(TARGET eldyn_cli)
  add_dependencies(eldyn_mjcf_tests eldyn_cli)
endif()
gtest_discover_tests(eldyn_mjcf_tests DISCOVERY_TIMEOUT 60)
