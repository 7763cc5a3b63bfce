# Optional component: RobotArm, robots from URDF simulated by Pinocchio.
#
# NEUROCORE_WITH_PINOCCHIO = AUTO (default: build it when Pinocchio is found), ON (fail when it
# is not), OFF (never look). Pinocchio is looked for as a CMake package (a system install, or
# anything on CMAKE_PREFIX_PATH), then in the Python environment: PyPI's libpinocchio installs
# its C++ library and CMake files in the cmeel prefix site-packages/cmeel.prefix (what
# `python -m cmeel cmake` prints), next to its dependencies (Boost, urdfdom, coal) and
# cmeel-urdfdom-headers, whose headers Pinocchio's URDF parser needs.
#
# Sets NEUROCORE_HAVE_PINOCCHIO (ON/OFF) and says which in the configure log.
include(${CMAKE_CURRENT_LIST_DIR}/NeurocoreTristate.cmake)
neurocore_tristate_option(NEUROCORE_WITH_PINOCCHIO
  "RobotArm (URDF robots through Pinocchio)" _nc_pin_mode)

# Not with the sanitizers: Eigen allocates its dynamic storage differently when compiled with
# AddressSanitizer (its own aligned malloc, not malloc's), so an Eigen vector allocated inside
# the uninstrumented libpinocchio and freed in instrumented code is a heap-buffer-overflow
# (seen in Eigen::internal::handmade_aligned_free). RobotArm is tested in the regular build.
if(NEUROCORE_SANITIZE AND NOT _nc_pin_mode STREQUAL "OFF")
  if(_nc_pin_mode STREQUAL "ON")
    message(FATAL_ERROR "NEUROCORE_WITH_PINOCCHIO=ON cannot be combined with NEUROCORE_SANITIZE: "
      "libpinocchio is not built with AddressSanitizer and Eigen's allocator differs between "
      "the two")
  endif()
  message(STATUS "neurocore: no RobotArm in a sanitizer build (libpinocchio is not "
    "instrumented, and Eigen allocates differently under AddressSanitizer)")
  set(_nc_pin_mode OFF)
  set(_nc_pin_quiet ON)
endif()

set(NEUROCORE_HAVE_PINOCCHIO OFF)
if(NOT _nc_pin_mode STREQUAL "OFF")
  # libpinocchio's cmeel prefix (neurocore_cmeel_prefix, as for Eigen) goes on
  # CMAKE_PREFIX_PATH, so that Pinocchio's own dependencies are found there too
  neurocore_cmeel_prefix(libpinocchio _nc_pin_prefix)
  if(_nc_pin_prefix)
    list(APPEND CMAKE_PREFIX_PATH "${_nc_pin_prefix}")
  endif()
  # (Pinocchio's and coal's config files trip CMake 3.30+'s FindBoost policy warning CMP0167
  # and a deprecation warning: theirs to fix, harmless here.)
  find_package(pinocchio CONFIG QUIET)
  set(_nc_why "")
  if(pinocchio_NOT_FOUND_MESSAGE)  # e.g. libpinocchio without cmeel-urdfdom-headers
    set(_nc_why " (${pinocchio_NOT_FOUND_MESSAGE})")
  endif()
  if(pinocchio_FOUND)
    set(NEUROCORE_HAVE_PINOCCHIO ON)
    message(STATUS "neurocore: Pinocchio ${pinocchio_VERSION} from ${pinocchio_DIR}: "
      "building RobotArm (URDF robots; with the Python bindings, neurocore._robot)")
  elseif(_nc_pin_mode STREQUAL "ON")
    message(FATAL_ERROR "NEUROCORE_WITH_PINOCCHIO=ON but Pinocchio was not found${_nc_why}. "
      "Install it with "
      "'pip install libpinocchio cmeel-urdfdom-headers' into the Python environment that "
      "builds (or pass -DPython_EXECUTABLE= one that has it), or put its CMake prefix on "
      "CMAKE_PREFIX_PATH; or configure with -DNEUROCORE_WITH_PINOCCHIO=OFF")
  else()
    message(STATUS "neurocore: Pinocchio not found${_nc_why}, building without RobotArm (URDF "
      "robots) - 'pip install libpinocchio cmeel-urdfdom-headers' for it")
  endif()
elseif(NOT _nc_pin_quiet)
  message(STATUS "neurocore: NEUROCORE_WITH_PINOCCHIO=OFF, building without RobotArm")
endif()
