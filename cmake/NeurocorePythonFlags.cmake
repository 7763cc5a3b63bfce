# Build cost of the extension modules (docs/install.md, "What the build costs", measured with
# bench/build_cost.py: 212 s of CPU for the three modules before these settings, 140 s with
# them). None of them touches the core libraries (cpp/), which the simulation loop and the
# controllers' ticks run in: those keep the build type's flags (Release: -O3).
# - LTO: pybind11 links Release modules with -flto by default. The glue it optimizes only
#   converts arguments around calls into the core, whose objects are not LTO objects, so it
#   buys no measurable speed, and its link is one more serial step at the end. Off unless
#   asked (or CMAKE_INTERPROCEDURAL_OPTIMIZATION is set, which pybind11 then follows).
option(NEUROCORE_PYTHON_LTO "Link the Python extension modules with link-time optimization" OFF)
if(NOT NEUROCORE_PYTHON_LTO AND NOT DEFINED CMAKE_INTERPROCEDURAL_OPTIMIZATION)
  set(CMAKE_INTERPROCEDURAL_OPTIMIZATION OFF)  # pybind11_add_module adds no -flto then
endif()
# - Unity: _core's units compiled as two unity units (one per core of a 2-core machine), so
#   the pybind11 machinery they share (class_, the casters of Eigen and the standard
#   containers) is parsed, instantiated and compiled twice instead of once per unit. Several
#   units' anonymous namespaces then share one unit: a helper name defined in two of them
#   clashes (give it one home in a header, or configure with -DNEUROCORE_PYTHON_UNITY=OFF).
option(NEUROCORE_PYTHON_UNITY "Compile _core's binding units as two unity units" ON)
# - The glue at -O2 rather than Release's -O3: argument conversion and error translation around
#   calls into the core, where -O3's extra inlining and unrolling cost compile time only.
set(NEUROCORE_PYTHON_OPT "-O2" CACHE STRING
  "Optimization flag of the bindings' own units in Release (empty: the build type's)")
# - A precompiled header of pybind11's and Eigen's headers, built once for _core and reused by
#   _robot and _mujoco: measured 4 s of CPU less in all with the unity build (its own
#   compile, 10 s, eats most of what the four units save), so off by default.
option(NEUROCORE_PYTHON_PCH "Precompile pybind11's and Eigen's headers for the bindings" OFF)
# The settings above, for one extension module's target.
function(neurocore_binding_flags target)
  if(NEUROCORE_PYTHON_UNITY AND target STREQUAL "_core")
    get_target_property(sources _core SOURCES)
    list(LENGTH sources n)
    math(EXPR half "(${n} + 1) / 2")  # two unity units, whatever the number of sources
    set_target_properties(_core PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE ${half})
  endif()
  if(NEUROCORE_PYTHON_OPT AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE $<$<CONFIG:Release>:${NEUROCORE_PYTHON_OPT}>)
  endif()
  if(NEUROCORE_PYTHON_PCH)
    if(target STREQUAL "_core")
      target_precompile_headers(_core PRIVATE
        <pybind11/pybind11.h> <pybind11/numpy.h> <pybind11/stl.h> <pybind11/eigen.h>
        <Eigen/Core>)
    else()
      target_precompile_headers(${target} REUSE_FROM _core)
    endif()
  endif()
endfunction()
