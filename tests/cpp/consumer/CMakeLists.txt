# A project that uses an installed neurocore the way a downstream user would: only
# find_package, no path into the source or build tree.
cmake_minimum_required(VERSION 3.18)
project(neurocore_consumer LANGUAGES CXX)

find_package(neurocore CONFIG REQUIRED)
message(STATUS "neurocore ${neurocore_VERSION} from ${neurocore_DIR}")

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE neurocore::neurocore)
