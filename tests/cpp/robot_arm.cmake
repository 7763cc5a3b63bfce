# RobotArm's test program, built only with Pinocchio (NEUROCORE_HAVE_PINOCCHIO): it owns its
# counting allocators. The UR5 and Panda tests use example-robot-data's URDFs when its CMake
# package is found (PyPI's example-robot-data installs it in the same cmeel prefix as
# libpinocchio), and skip otherwise.
add_executable(neurocore_robot_tests ${CMAKE_CURRENT_LIST_DIR}/test_robot_arm.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_robot_arm_serial_aba.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_baselines_robot.cpp)
target_link_libraries(neurocore_robot_tests PRIVATE neurocore::robot GTest::gtest
                      GTest::gtest_main)
# examples/: the plants and the URDF-arm adapter the tests share with the examples
target_include_directories(neurocore_robot_tests PRIVATE ${PROJECT_SOURCE_DIR}/examples)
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

# The installed package neurocore_robot: install this build, then build and run a consumer
# (robot_consumer/) with find_package alone, through consumer/run.cmake. Pinocchio's prefix
# reaches it through the CMAKE_PREFIX_PATH environment variable, as a user would set it.
if(NOT NEUROCORE_SANITIZE)
  get_filename_component(_nc_pin_install_prefix "${pinocchio_DIR}/../../.." ABSOLUTE)
  add_test(NAME neurocore_robot_install_consumer
    COMMAND ${CMAKE_COMMAND}
      -DBUILD_DIR=${CMAKE_BINARY_DIR}
      -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install-test-robot
      -DCONSUMER_SOURCE=${CMAKE_CURRENT_LIST_DIR}/robot_consumer
      -DGENERATOR=${CMAKE_GENERATOR}
      -DCXX=${CMAKE_CXX_COMPILER}
      -DBUILD_TYPE=$<IF:$<BOOL:${CMAKE_BUILD_TYPE}>,${CMAKE_BUILD_TYPE},Release>
      -P ${CMAKE_CURRENT_LIST_DIR}/consumer/run.cmake)
  set_tests_properties(neurocore_robot_install_consumer PROPERTIES LABELS install TIMEOUT 900
    ENVIRONMENT "CMAKE_PREFIX_PATH=${_nc_pin_install_prefix};NEUROCORE_TWO_LINK_URDF=${PROJECT_SOURCE_DIR}/python/neurocore/data/two_link_arm.urdf")
endif()
