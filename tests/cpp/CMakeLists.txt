find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(neurocore_tests
  test_two_link_arm.cpp
)
target_link_libraries(neurocore_tests PRIVATE neurocore::neurocore GTest::gtest GTest::gtest_main)
gtest_discover_tests(neurocore_tests DISCOVERY_TIMEOUT 60)
