# RobotArm's benchmark (URDF robots through Pinocchio), only with NEUROCORE_HAVE_PINOCCHIO and
# example-robot-data's URDFs; bench/run_all.py runs it.
find_package(benchmark REQUIRED)
find_package(example-robot-data CONFIG QUIET)
if(example-robot-data_FOUND)
  get_filename_component(_nc_erd_robots
    "${example-robot-data_DIR}/../../../share/example-robot-data/robots" ABSOLUTE)
  add_executable(neurocore_bench_robot ${CMAKE_CURRENT_LIST_DIR}/bench_robot.cpp)
  target_link_libraries(neurocore_bench_robot PRIVATE neurocore::robot benchmark::benchmark)
  target_compile_definitions(neurocore_bench_robot PRIVATE
    NEUROCORE_TWO_LINK_URDF="${PROJECT_SOURCE_DIR}/python/neurocore/data/two_link_arm.urdf"
    NEUROCORE_EXAMPLE_ROBOT_DATA_DIR="${_nc_erd_robots}")
  # MujocoArm's step on the same UR5, in the same program, when MuJoCo is there too
  if(NEUROCORE_HAVE_MUJOCO)
    target_link_libraries(neurocore_bench_robot PRIVATE neurocore::mujoco)
    target_compile_definitions(neurocore_bench_robot PRIVATE NEUROCORE_BENCH_MUJOCO=1)
  endif()
else()
  message(STATUS "neurocore: example-robot-data not found, no RobotArm benchmark")
endif()
