# Example programs. rt_hybrid is installed (devel component) as neurocore_rt_hybrid, so an
# installed package can show its real-time numbers on the target machine.
include(GNUInstallDirs)

add_executable(rt_hybrid rt_hybrid.cpp)
target_link_libraries(rt_hybrid PRIVATE neurocore::neurocore)
set_target_properties(rt_hybrid PROPERTIES OUTPUT_NAME neurocore_rt_hybrid)
install(TARGETS rt_hybrid RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT devel)

# The hybrid controller for six joints in the real-time loop: on six decoupled joints, or with
# Pinocchio on a URDF arm (--urdf PATH, e.g. example-robot-data's UR5) through RobotArm. Not
# installed: built with Pinocchio it needs libpinocchio's shared libraries at run time.
add_executable(rt_hybrid_6dof rt_hybrid_6dof.cpp)
target_link_libraries(rt_hybrid_6dof PRIVATE neurocore::neurocore)
if(NEUROCORE_HAVE_PINOCCHIO)
  target_link_libraries(rt_hybrid_6dof PRIVATE neurocore::robot)
  target_compile_definitions(rt_hybrid_6dof PRIVATE NEUROCORE_EXAMPLE_WITH_ROBOT_ARM)
endif()
set_target_properties(rt_hybrid_6dof PROPERTIES OUTPUT_NAME neurocore_rt_hybrid_6dof)

add_executable(minimal_loop minimal_loop.cpp)
target_link_libraries(minimal_loop PRIVATE neurocore::neurocore)

add_executable(simulate_6dof simulate_6dof.cpp)
target_link_libraries(simulate_6dof PRIVATE neurocore::neurocore)
