find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG REQUIRED)

pybind11_add_module(_core
  module.cpp bind_arm.cpp bind_riccati.cpp bind_identifier.cpp bind_reference.cpp
  bind_controllers.cpp bind_simulator.cpp bind_baselines.cpp bind_pid_gravity.cpp
  bind_python_controller.cpp)
target_link_libraries(_core PRIVATE neurocore::neurocore)
install(TARGETS _core LIBRARY DESTINATION neurocore COMPONENT python)

if(NEUROCORE_HAVE_PINOCCHIO)
  include(${CMAKE_CURRENT_SOURCE_DIR}/robot.cmake)
endif()
if(NEUROCORE_HAVE_MUJOCO)
  include(${CMAKE_CURRENT_SOURCE_DIR}/mujoco.cmake)
endif()
