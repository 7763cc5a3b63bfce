configure_file(version.hpp.in "${CMAKE_CURRENT_BINARY_DIR}/include/neurocore/version.hpp" @ONLY)

add_library(neurocore STATIC
  src/baseline_controllers.cpp
  src/check.cpp
  src/controllers.cpp
  src/dnn_identifier.cpp
  src/model_file.cpp
  src/nominal_model.cpp
  src/pid_gravity.cpp
  src/reference.cpp
  src/riccati.cpp
  src/rt_loop.cpp
  src/simulator.cpp
  src/vector_env.cpp
  src/status.cpp
  src/two_link_arm.cpp
)
add_library(neurocore::neurocore ALIAS neurocore)
target_compile_features(neurocore PUBLIC cxx_std_17)
target_include_directories(neurocore PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# RtLoop uses pthread scheduling calls
find_package(Threads REQUIRED)
target_link_libraries(neurocore PUBLIC Eigen3::Eigen Threads::Threads)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(neurocore PRIVATE -Wall -Wextra -Wpedantic)
  # Lets sqrt and friends compile to single instructions instead of libm calls that may set
  # errno. Safe: no neurocore code reads errno, and NaN/Inf results are checked explicitly.
  target_compile_options(neurocore PRIVATE -fno-math-errno)
endif()

# Installed CMake package: find_package(neurocore CONFIG) + neurocore::neurocore.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS neurocore EXPORT neurocoreTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT devel
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/neurocore DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT devel)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/include/neurocore/version.hpp"
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/neurocore COMPONENT devel)
set(_nc_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/neurocore)
install(EXPORT neurocoreTargets NAMESPACE neurocore:: DESTINATION ${_nc_cmake_dir}
  COMPONENT devel)
configure_package_config_file(neurocoreConfig.cmake.in
  "${CMAKE_CURRENT_BINARY_DIR}/neurocoreConfig.cmake" INSTALL_DESTINATION ${_nc_cmake_dir})
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/neurocoreConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/neurocoreConfig.cmake"
  "${CMAKE_CURRENT_BINARY_DIR}/neurocoreConfigVersion.cmake"
  DESTINATION ${_nc_cmake_dir} COMPONENT devel)

if(NEUROCORE_HAVE_PINOCCHIO)
  include(robot.cmake)
endif()
if(NEUROCORE_HAVE_MUJOCO)
  include(mujoco.cmake)
endif()
