# RobotArm's test program, built only with Pinocchio (NEUROCORE_HAVE_PINOCCHIO): it owns its
# counting allocators. The UR5 and Panda tests use example-robot-data's URDFs when its CMake
# package is found (PyPI's example-robot-data installs it in the same cmeel prefix as
# libpinocchio), and skip otherwise.
add_executable(neurocore_robot_tests ${CMAKE_CURRENT_LIST_DIR}/test_robot_arm.cpp)
target_link_libraries(neurocore_robot_tests PRIVATE neurocore::robot GTest::gtest
                      GTest::gtest_main)
find_package(example-robot-data CONFIG QUIET)
set(_nc_erd_robots "")
if(example-robot-data_FOUND)
  get_filename_component(_nc_erd_robots
    "${example-robot-data_DIR}/../../../share/example-robot-data/robots" ABSOLUTE)
endif()
if(_nc_erd_robots)
  message(STATUS "neurocore: RobotArm tests use example-robot-data's URDFs in ${_nc_erd_robots}")
else()
  message(STATUS "neurocore: example-robot-data not found, the UR5 and Panda tests will skip")
endif()
target_compile_definitions(neurocore_robot_tests PRIVATE
  NEUROCORE_TWO_LINK_URDF="${PROJECT_SOURCE_DIR}/python/neurocore/data/two_link_arm.urdf"
  NEUROCORE_EXAMPLE_ROBOT_DATA_DIR="${_nc_erd_robots}")
gtest_discover_tests(neurocore_robot_tests DISCOVERY_TIMEOUT 60)
