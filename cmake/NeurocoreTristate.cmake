# neurocore_tristate_option(<name> <doc> <out_var>): the cache option <name> (AUTO by default,
# offered as AUTO, ON or OFF in cmake-gui/ccmake) read into <out_var> as exactly AUTO, ON or
# OFF; CMake's other spellings of a boolean (1/0, TRUE/FALSE, YES/NO, Y/N, any case) count as
# ON or OFF, anything else stops the configure naming the option and the value. One parser for
# NEUROCORE_WITH_PINOCCHIO and NEUROCORE_WITH_MUJOCO (cmake/NeurocorePinocchio.cmake,
# cmake/NeurocoreMujoco.cmake).
function(neurocore_tristate_option name doc out_var)
  set(${name} AUTO CACHE STRING "${doc}: AUTO (when found), ON (required), OFF")
  set_property(CACHE ${name} PROPERTY STRINGS AUTO ON OFF)
  string(TOUPPER "${${name}}" mode)
  if(mode MATCHES "^(1|TRUE|YES|Y)$")
    set(mode ON)
  elseif(mode MATCHES "^(0|FALSE|NO|N)$")
    set(mode OFF)
  endif()
  if(NOT mode MATCHES "^(AUTO|ON|OFF)$")
    message(FATAL_ERROR "${name} must be AUTO, ON or OFF, got '${${name}}'")
  endif()
  set(${out_var} "${mode}" PARENT_SCOPE)
endfunction()
