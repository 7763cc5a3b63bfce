find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG REQUIRED)

# The extension modules' build settings (LTO, unity, -O2, PCH) and neurocore_binding_flags():
# one file, which bench/ includes too, so that its call-floor module is built as _core is.
include(${PROJECT_SOURCE_DIR}/cmake/NeurocorePythonFlags.cmake)

# (in two halves of about equal compile time, for NEUROCORE_PYTHON_UNITY's two units)
pybind11_add_module(_core
  module.cpp bind_controllers.cpp bind_riccati.cpp bind_identifier.cpp bind_vector_env.cpp
  bind_python_controller.cpp
  bind_arm.cpp bind_simulator.cpp bind_baselines.cpp bind_pid_gravity.cpp bind_reference.cpp)
target_link_libraries(_core PRIVATE neurocore::neurocore)
neurocore_binding_flags(_core)
install(TARGETS _core LIBRARY DESTINATION neurocore COMPONENT python)

if(NEUROCORE_HAVE_PINOCCHIO)
  include(${CMAKE_CURRENT_SOURCE_DIR}/robot.cmake)
endif()
if(NEUROCORE_HAVE_MUJOCO)
  include(${CMAKE_CURRENT_SOURCE_DIR}/mujoco.cmake)
endif()
