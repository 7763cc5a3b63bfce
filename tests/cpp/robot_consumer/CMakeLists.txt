# A project that uses an installed neurocore_robot (RobotArm) the way a downstream user would:
# find_package alone; Pinocchio's prefix comes from CMAKE_PREFIX_PATH in the environment.
cmake_minimum_required(VERSION 3.18)
project(neurocore_robot_consumer LANGUAGES CXX)

find_package(neurocore_robot CONFIG REQUIRED)
message(STATUS "neurocore_robot ${neurocore_robot_VERSION} from ${neurocore_robot_DIR}")

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE neurocore::robot)
# the shipped URDF, from the test that drives this build (robot_arm.cmake)
target_compile_definitions(consumer PRIVATE NEUROCORE_TWO_LINK_URDF="$ENV{NEUROCORE_TWO_LINK_URDF}")
