# neurocore_cmeel_prefix(<distribution> <out_var>): the CMake prefix (site-packages/cmeel.prefix)
# that the Python package <distribution> (cmeel-eigen, libpinocchio, ...) installs, as seen by
# the Python that builds neurocore (scikit-build-core passes Python_EXECUTABLE; it sees its build
# requirements, in an isolated build environment too). <out_var> is empty when that Python or
# the distribution is missing.
function(neurocore_cmeel_prefix distribution out_var)
  set(python "${Python_EXECUTABLE}")
  if(NOT python)
    find_package(Python3 QUIET COMPONENTS Interpreter)
    set(python "${Python3_EXECUTABLE}")
  endif()
  set(prefix "")
  if(python)
    execute_process(
      COMMAND "${python}" -c
        "import importlib.metadata as m; print(m.distribution('${distribution}').locate_file('cmeel.prefix'))"
      OUTPUT_VARIABLE found OUTPUT_STRIP_TRAILING_WHITESPACE
      RESULT_VARIABLE result ERROR_QUIET)
    if(result EQUAL 0 AND IS_DIRECTORY "${found}")
      set(prefix "${found}")
    endif()
  endif()
  set(${out_var} "${prefix}" PARENT_SCOPE)
endfunction()
