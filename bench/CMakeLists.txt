# Speed lives here, never in the tests: Google Benchmark programs and the per-call latency
# harness. `make bench` builds them and bench/run_all.py runs them.
find_package(benchmark REQUIRED)

add_executable(neurocore_bench bench_core.cpp)
target_link_libraries(neurocore_bench PRIVATE neurocore::neurocore benchmark::benchmark)
# examples/decoupled_joints.hpp, the n-joint plant of the closed-loop benchmarks
target_include_directories(neurocore_bench PRIVATE ${PROJECT_SOURCE_DIR}/examples)

add_executable(neurocore_latency latency.cpp)
target_link_libraries(neurocore_latency PRIVATE neurocore::neurocore)

# bench/python_floor.cpp: what a pybind11 call costs with nothing inside, for bench/compare.py;
# built when the configure step finds pybind11 (the Makefile passes the venv's pybind11_DIR).
find_package(Python 3.9 COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG QUIET)
if(pybind11_FOUND)
  # built with _core's settings (no LTO, the glue's -O2, cmake/NeurocorePythonFlags.cmake),
  # so that the floor is the same call as step_buffer's without neurocore's work
  include(${PROJECT_SOURCE_DIR}/cmake/NeurocorePythonFlags.cmake)
  pybind11_add_module(_bench_floor python_floor.cpp)
  neurocore_binding_flags(_bench_floor)
else()
  message(STATUS "neurocore: pybind11 not found, no Python call floor benchmark")
endif()

# bench/instructions.py counts this program's instructions per tick under callgrind, here and
# on an older commit (the source uses only API both have).
add_executable(neurocore_tick_instructions tick_instructions.cpp)
target_link_libraries(neurocore_tick_instructions PRIVATE neurocore::neurocore)
