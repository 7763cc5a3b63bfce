# RobotArm: robots from URDF simulated by Pinocchio, built only with NEUROCORE_HAVE_PINOCCHIO
# (see ../cmake/NeurocorePinocchio.cmake). Its own library, so that neurocore::neurocore never
# depends on Pinocchio, and one translation unit: Pinocchio's headers stay out of
# robot_arm.hpp (pimpl), so only robot_arm.cpp compiles them.
add_library(neurocore_robot STATIC src/robot_arm.cpp src/robot_nominal_model.cpp
  src/serial_aba.cpp)
add_library(neurocore::robot ALIAS neurocore_robot)
set_target_properties(neurocore_robot PROPERTIES EXPORT_NAME robot)
target_link_libraries(neurocore_robot PUBLIC neurocore::neurocore
  PRIVATE pinocchio::pinocchio_default pinocchio::pinocchio_parsers)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(neurocore_robot PRIVATE -Wall -Wextra -Wpedantic)
endif()

# Installed as its own CMake package, so that find_package(neurocore) keeps needing nothing
# but Eigen: find_package(neurocore_robot CONFIG) + neurocore::robot (it finds Pinocchio).
install(TARGETS neurocore_robot EXPORT neurocoreRobotTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT devel
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set(_nc_robot_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/neurocore_robot)
install(EXPORT neurocoreRobotTargets NAMESPACE neurocore:: DESTINATION ${_nc_robot_cmake_dir}
  COMPONENT devel)
configure_package_config_file(neurocore_robotConfig.cmake.in
  "${CMAKE_CURRENT_BINARY_DIR}/neurocore_robotConfig.cmake"
  INSTALL_DESTINATION ${_nc_robot_cmake_dir})
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/neurocore_robotConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/neurocore_robotConfig.cmake"
  "${CMAKE_CURRENT_BINARY_DIR}/neurocore_robotConfigVersion.cmake"
  DESTINATION ${_nc_robot_cmake_dir} COMPONENT devel)
