# Speed lives here, never in the tests: Google Benchmark programs and the per-call latency
# harness. `make bench` builds them and bench/run_all.py runs them.
find_package(benchmark REQUIRED)

add_executable(neurocore_bench bench_core.cpp)
target_link_libraries(neurocore_bench PRIVATE neurocore::neurocore benchmark::benchmark)

add_executable(neurocore_latency latency.cpp)
target_link_libraries(neurocore_latency PRIVATE neurocore::neurocore)
