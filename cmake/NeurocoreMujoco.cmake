# Optional component: MujocoArm, a plant simulated by MuJoCo (MJCF or URDF models, contact).
#
# NEUROCORE_WITH_MUJOCO = AUTO (default: build it when MuJoCo is found), ON (fail when it is
# not), OFF (never look). MuJoCo is looked for as a CMake package (a system install, or anything
# on CMAKE_PREFIX_PATH), then in the Python environment that builds: PyPI's `mujoco` (through
# its `mujoco-core` wheel) ships libmujoco.so.<version> and include/mujoco/*.h inside the
# Python package folder, found here without importing it.
#
# Sets NEUROCORE_HAVE_MUJOCO (ON/OFF), the target mujoco::mujoco, NEUROCORE_MUJOCO_LIBRARY_DIR
# (for the installed extension's RPATH) and says which in the configure log.
include(${CMAKE_CURRENT_LIST_DIR}/NeurocoreTristate.cmake)
neurocore_tristate_option(NEUROCORE_WITH_MUJOCO
  "MujocoArm (MJCF/URDF robots through MuJoCo)" _nc_mj_mode)

set(NEUROCORE_HAVE_MUJOCO OFF)
set(NEUROCORE_MUJOCO_FROM_PYTHON OFF)
if(NOT _nc_mj_mode STREQUAL "OFF")
  find_package(mujoco CONFIG QUIET)
  if(mujoco_FOUND AND TARGET mujoco::mujoco)
    set(NEUROCORE_HAVE_MUJOCO ON)
    set(_nc_mj_where "${mujoco_DIR}")
  else()
    # The Python package's folder, from its import spec (no import: that would load the library)
    set(_nc_python "${Python_EXECUTABLE}")
    if(NOT _nc_python)
      find_package(Python3 QUIET COMPONENTS Interpreter)
      set(_nc_python "${Python3_EXECUTABLE}")
    endif()
    set(_nc_mj_pkg "")
    if(_nc_python)
      execute_process(
        COMMAND "${_nc_python}" -c
          "import importlib.util as u; s = u.find_spec('mujoco'); print(s.submodule_search_locations[0])"
        OUTPUT_VARIABLE _nc_mj_pkg OUTPUT_STRIP_TRAILING_WHITESPACE
        RESULT_VARIABLE _nc_mj_result ERROR_QUIET)
      if(NOT _nc_mj_result EQUAL 0)
        set(_nc_mj_pkg "")
      endif()
    endif()
    if(_nc_mj_pkg AND EXISTS "${_nc_mj_pkg}/include/mujoco/mujoco.h")
      file(GLOB _nc_mj_libs "${_nc_mj_pkg}/libmujoco.so*" "${_nc_mj_pkg}/libmujoco*.dylib")
      list(SORT _nc_mj_libs)
      list(LENGTH _nc_mj_libs _nc_mj_nlibs)
      if(_nc_mj_nlibs GREATER 0)
        list(GET _nc_mj_libs -1 _nc_mj_lib)
        add_library(mujoco::mujoco SHARED IMPORTED)
        set_target_properties(mujoco::mujoco PROPERTIES
          IMPORTED_LOCATION "${_nc_mj_lib}"
          INTERFACE_INCLUDE_DIRECTORIES "${_nc_mj_pkg}/include")
        set(NEUROCORE_HAVE_MUJOCO ON)
        set(NEUROCORE_MUJOCO_FROM_PYTHON ON)
        set(_nc_mj_where "${_nc_mj_lib}")
      endif()
    endif()
  endif()
  if(NEUROCORE_HAVE_MUJOCO)
    get_target_property(_nc_mj_inc mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
    file(STRINGS "${_nc_mj_inc}/mujoco/mujoco.h" _nc_mj_ver REGEX "define mjVERSION_HEADER")
    string(REGEX MATCH "[0-9]+" _nc_mj_ver "${_nc_mj_ver}")
    message(STATUS "neurocore: MuJoCo (header version ${_nc_mj_ver}) from ${_nc_mj_where}: "
      "building MujocoArm (MJCF/URDF robots; with the Python bindings, neurocore._mujoco)")
  elseif(_nc_mj_mode STREQUAL "ON")
    message(FATAL_ERROR "NEUROCORE_WITH_MUJOCO=ON but MuJoCo was not found. Install it with "
      "'pip install mujoco' into the Python environment that builds (or pass "
      "-DPython_EXECUTABLE= one that has it), or put its CMake prefix on CMAKE_PREFIX_PATH; or "
      "configure with -DNEUROCORE_WITH_MUJOCO=OFF")
  else()
    message(STATUS "neurocore: MuJoCo not found, building without MujocoArm - "
      "'pip install mujoco' for it")
  endif()
else()
  message(STATUS "neurocore: NEUROCORE_WITH_MUJOCO=OFF, building without MujocoArm")
endif()
