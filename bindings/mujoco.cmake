# neurocore._mujoco, MujocoArm's bindings: its own extension module, built only with MuJoCo, so
# that _core never links libmujoco (see bind_mujoco_arm.cpp).
pybind11_add_module(_mujoco ${CMAKE_CURRENT_LIST_DIR}/bind_mujoco_arm.cpp)
target_link_libraries(_mujoco PRIVATE neurocore::mujoco)
neurocore_binding_flags(_mujoco)
# Installed, it finds libmujoco.so.<version> where pip puts PyPI's mujoco: the package folder
# site-packages/mujoco next to site-packages/neurocore (the build tree keeps CMake's absolute
# build RPATH).
if(NEUROCORE_MUJOCO_FROM_PYTHON)
  set_target_properties(_mujoco PROPERTIES INSTALL_RPATH "$ORIGIN/../mujoco")
endif()
install(TARGETS _mujoco LIBRARY DESTINATION neurocore COMPONENT python)
