# neurocore._robot, RobotArm's bindings: its own extension module, built only with Pinocchio,
# so that _core never links libpinocchio (see bind_robot_arm.cpp).
pybind11_add_module(_robot ${CMAKE_CURRENT_LIST_DIR}/bind_robot_arm.cpp)
target_link_libraries(_robot PRIVATE neurocore::robot)
neurocore_binding_flags(_robot)
# Installed, it finds libpinocchio's shared libraries where pip puts them: PyPI's libpinocchio
# in the same site-packages, under cmeel.prefix/lib (the build tree keeps CMake's absolute
# build RPATH).
set_target_properties(_robot PROPERTIES INSTALL_RPATH "$ORIGIN/../cmeel.prefix/lib")
install(TARGETS _robot LIBRARY DESTINATION neurocore COMPONENT python)
