find_package(GTest REQUIRED)
include(GoogleTest)

# One GoogleTest binary from one file per concept.
add_executable(neurocore_tests
  test_baselines.cpp
  test_pid_gravity.cpp
  test_controllers.cpp
  test_identifier.cpp
  test_joint_counts.cpp
  test_realtime_rules.cpp
  test_actuators.cpp
  test_reference_simulator.cpp
  test_riccati.cpp
  test_safety.cpp
  test_simulator.cpp
  test_two_link_arm.cpp
  test_vector_env.cpp)
target_link_libraries(neurocore_tests PRIVATE neurocore::neurocore GTest::gtest GTest::gtest_main)
# examples/decoupled_joints.hpp: the n-joint plant the tests share with the examples and bench
target_include_directories(neurocore_tests PRIVATE ${PROJECT_SOURCE_DIR}/examples)
gtest_discover_tests(neurocore_tests DISCOVERY_TIMEOUT 60)

# Further test programs: the installed package's consumer, the randomized robustness program,
# the real-time loop.
include(${CMAKE_CURRENT_SOURCE_DIR}/install.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/robustness.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/rt_loop.cmake)
if(NEUROCORE_HAVE_PINOCCHIO)
  include(${CMAKE_CURRENT_SOURCE_DIR}/robot_arm.cmake)
endif()
if(NEUROCORE_HAVE_MUJOCO)
  include(${CMAKE_CURRENT_SOURCE_DIR}/mujoco_arm.cmake)
endif()
