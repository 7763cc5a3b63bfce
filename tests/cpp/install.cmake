# ctest: `cmake --install` this build into a scratch prefix and build, then run, the consumer
# project in consumer/ against it with find_package(neurocore CONFIG) alone. Not in the
# sanitizer build: its library carries ASan/UBSan calls that a plain consumer cannot link, and
# packaging is what this test checks, which the regular build already covers.
if(NOT NEUROCORE_SANITIZE)
add_test(NAME neurocore_install_consumer
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${CMAKE_BINARY_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install-test
    -DCONSUMER_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DGENERATOR=${CMAKE_GENERATOR}
    -DCXX=${CMAKE_CXX_COMPILER}
    -DBUILD_TYPE=$<IF:$<BOOL:${CMAKE_BUILD_TYPE}>,${CMAKE_BUILD_TYPE},Release>
    -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.cmake)
set_tests_properties(neurocore_install_consumer PROPERTIES LABELS install TIMEOUT 900)
endif()
