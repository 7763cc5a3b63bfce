# The real-time loop runner's own test program (GoogleTest, no timing thresholds).
add_executable(neurocore_rt_loop_tests ${CMAKE_CURRENT_SOURCE_DIR}/rt_loop/rt_loop_test.cpp)
target_link_libraries(neurocore_rt_loop_tests PRIVATE neurocore::neurocore GTest::gtest
                      GTest::gtest_main)
gtest_discover_tests(neurocore_rt_loop_tests DISCOVERY_TIMEOUT 60)
