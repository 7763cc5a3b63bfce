# MujocoArm: robots from MJCF or URDF simulated by MuJoCo, built only with
# NEUROCORE_HAVE_MUJOCO (see ../cmake/NeurocoreMujoco.cmake). Its own library, so that
# neurocore::neurocore never depends on MuJoCo; MuJoCo's headers stay out of mujoco_arm.hpp
# (pimpl), so only mujoco_arm.cpp compiles them. Not installed as a CMake package (yet): the
# library it links lives inside a Python package, which a C++ consumer rarely has.
add_library(neurocore_mujoco STATIC src/mujoco_arm.cpp)
add_library(neurocore::mujoco ALIAS neurocore_mujoco)
target_link_libraries(neurocore_mujoco PUBLIC neurocore::neurocore PRIVATE mujoco::mujoco)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(neurocore_mujoco PRIVATE -Wall -Wextra -Wpedantic)
endif()
