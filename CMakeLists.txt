cmake_minimum_required(VERSION 3.18)

# One source of truth for the version: pyproject.toml (scikit-build-core passes it in).
if(DEFINED SKBUILD_PROJECT_VERSION)
  set(_nc_version "${SKBUILD_PROJECT_VERSION}")
else()
  file(READ "${CMAKE_CURRENT_SOURCE_DIR}/pyproject.toml" _nc_pyproject)
  string(REGEX MATCH "\nversion = \"([0-9]+\\.[0-9]+\\.[0-9]+)\"" _ "${_nc_pyproject}")
  set(_nc_version "${CMAKE_MATCH_1}")
endif()
project(neurocore VERSION ${_nc_version} LANGUAGES CXX)

option(NEUROCORE_BUILD_TESTS "Build the GoogleTest suite" ${PROJECT_IS_TOP_LEVEL})
option(NEUROCORE_BUILD_BENCH "Build the Google Benchmark programs" OFF)
option(NEUROCORE_BUILD_PYTHON "Build the pybind11 extension neurocore._core" OFF)
option(NEUROCORE_BUILD_EXAMPLES "Build the example programs" OFF)
option(NEUROCORE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

if(NEUROCORE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# Eigen 3.4: first the system's (Debian's libeigen3-dev, or anything on CMAKE_PREFIX_PATH);
# else the headers of the Python package cmeel-eigen, a build requirement in pyproject.toml,
# which installs a CMake prefix at site-packages/cmeel.prefix, so `pip install .` works where
# the system has no Eigen 3.4. A version range would fail against Debian's 3.4.0 config file,
# so ask for 3.4 and fall back to an unversioned lookup plus our own check.
include(cmake/NeurocoreCmeelPrefix.cmake)
find_package(Eigen3 3.4 QUIET NO_MODULE)
if(NOT Eigen3_FOUND)
  neurocore_cmeel_prefix(cmeel-eigen _nc_cmeel_prefix)
  if(_nc_cmeel_prefix)
    find_package(Eigen3 3.4 QUIET NO_MODULE PATHS "${_nc_cmeel_prefix}" NO_DEFAULT_PATH)
  endif()
endif()
if(NOT Eigen3_FOUND)
  find_package(Eigen3 QUIET NO_MODULE)
endif()
if(NOT Eigen3_FOUND)
  message(FATAL_ERROR "neurocore needs Eigen 3.4: install it with 'apt-get install libeigen3-dev' "
    "(or your system's package), or 'pip install cmeel-eigen' into the Python environment")
endif()
if(Eigen3_VERSION VERSION_LESS 3.4)
  message(FATAL_ERROR "neurocore needs Eigen >= 3.4, found ${Eigen3_VERSION} in ${Eigen3_DIR} "
    "(apt-get install libeigen3-dev, or pip install cmeel-eigen)")
endif()
message(STATUS "neurocore: Eigen ${Eigen3_VERSION} from ${Eigen3_DIR}")

# Optional: RobotArm (URDF robots simulated by Pinocchio); sets NEUROCORE_HAVE_PINOCCHIO
include(cmake/NeurocorePinocchio.cmake)
# Optional: MujocoArm (MJCF/URDF robots simulated by MuJoCo); sets NEUROCORE_HAVE_MUJOCO
include(cmake/NeurocoreMujoco.cmake)

add_subdirectory(cpp)

if(NEUROCORE_BUILD_PYTHON)
  add_subdirectory(bindings)
endif()

if(NEUROCORE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests/cpp)
endif()

if(NEUROCORE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(NEUROCORE_BUILD_BENCH AND NEUROCORE_HAVE_PINOCCHIO)
  include(bench/robot.cmake)
endif()

if(NEUROCORE_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
