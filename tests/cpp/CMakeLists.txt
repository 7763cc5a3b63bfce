find_package(GTest REQUIRED)
include(GoogleTest)

# Every test_*.cpp here is one GoogleTest file of the one test binary.
file(GLOB NEUROCORE_TEST_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp")
add_executable(neurocore_tests ${NEUROCORE_TEST_SOURCES})
target_link_libraries(neurocore_tests PRIVATE neurocore::neurocore GTest::gtest GTest::gtest_main)
gtest_discover_tests(neurocore_tests DISCOVERY_TIMEOUT 60)

# Further test programs (consumer project, randomized robustness) add themselves here.
file(GLOB NEUROCORE_TEST_MODULES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cmake")
foreach(module ${NEUROCORE_TEST_MODULES})
  include(${module})
endforeach()
