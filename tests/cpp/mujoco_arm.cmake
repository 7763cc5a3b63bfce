# MujocoArm's test program, built only with MuJoCo (NEUROCORE_HAVE_MUJOCO): it owns its counting
# allocators. With Pinocchio too it links RobotArm for the agreement tests on the UR5 and the
# Panda (example-robot-data's URDFs, found by robot_arm.cmake), which skip otherwise.
add_executable(neurocore_mujoco_tests ${CMAKE_CURRENT_LIST_DIR}/test_mujoco_arm.cpp)
target_link_libraries(neurocore_mujoco_tests PRIVATE neurocore::mujoco GTest::gtest
                      GTest::gtest_main)
target_include_directories(neurocore_mujoco_tests PRIVATE ${PROJECT_SOURCE_DIR}/examples)
target_compile_definitions(neurocore_mujoco_tests PRIVATE
  NEUROCORE_TWO_LINK_MJCF="${PROJECT_SOURCE_DIR}/python/neurocore/data/two_link_arm.xml"
  NEUROCORE_EXAMPLE_ROBOT_DATA_DIR="${_nc_erd_robots}")
if(NEUROCORE_HAVE_PINOCCHIO)
  target_link_libraries(neurocore_mujoco_tests PRIVATE neurocore::robot)
  target_compile_definitions(neurocore_mujoco_tests PRIVATE NEUROCORE_TEST_ROBOT_ARM=1)
endif()
gtest_discover_tests(neurocore_mujoco_tests DISCOVERY_TIMEOUT 60)
