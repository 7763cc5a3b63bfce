# Driven by the ctest in ../install.cmake (cmake -P): installs the neurocore build BUILD_DIR
# (component devel) into WORK_DIR/prefix, checks the installed tree, then configures, builds
# and runs the consumer project against that prefix alone.
foreach(var BUILD_DIR WORK_DIR CONSUMER_SOURCE GENERATOR CXX BUILD_TYPE)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run.cmake needs -D${var}=...")
  endif()
endforeach()

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    string(REPLACE ";" " " cmd "${ARGN}")
    message(FATAL_ERROR "failed (${rc}): ${cmd}")
  endif()
endfunction()

set(prefix "${WORK_DIR}/prefix")
file(REMOVE_RECURSE "${WORK_DIR}")
run(${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${prefix}" --component devel)

# what a C++ user needs is there, and nothing of the Python extension
file(GLOB_RECURSE installed RELATIVE "${prefix}" "${prefix}/*")
foreach(want include/neurocore/neurocore.hpp include/neurocore/rt_loop.hpp
        include/neurocore/version.hpp)
  if(NOT want IN_LIST installed)
    message(FATAL_ERROR "install lacks ${want}; installed: ${installed}")
  endif()
endforeach()
foreach(pattern "libneurocore\\.a$" "cmake/neurocore/neurocoreConfig\\.cmake$"
        "cmake/neurocore/neurocoreTargets\\.cmake$")
  set(hits ${installed})
  list(FILTER hits INCLUDE REGEX "${pattern}")
  if(NOT hits)
    message(FATAL_ERROR "install lacks a file matching ${pattern}")
  endif()
endforeach()
set(stray ${installed})
list(FILTER stray INCLUDE REGEX "(_core|\\.py$|check\\.hpp$|fast_sincos)")
if(stray)
  message(FATAL_ERROR "the devel component carries files it should not: ${stray}")
endif()

run(${CMAKE_COMMAND} -S "${CONSUMER_SOURCE}" -B "${WORK_DIR}/build" -G "${GENERATOR}"
    -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_BUILD_TYPE=${BUILD_TYPE}
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
run(${CMAKE_COMMAND} --build "${WORK_DIR}/build")
run("${WORK_DIR}/build/consumer")
