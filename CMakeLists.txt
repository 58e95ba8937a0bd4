# boresight: exterior orientation of photos from a low-cost GNSS/IMU box.
#
# One library target per source folder. Each target sees only the include roots of the folders it
# may depend on (calib <- io, sfm_bridge <- apps), so a forbidden include fails to compile.
cmake_minimum_required(VERSION 3.25)
project(boresight VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(BORESIGHT_BUILD_TESTS "Build the test suite" ON)
option(BORESIGHT_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_SOURCE_DIR}/cmake /usr/share/cmake/geographiclib)
include(BoresightTargets)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Ceres 2.1 REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core calib3d imgproc)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(apriltag REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(GEOGRAPHICLIB REQUIRED IMPORTED_TARGET geographiclib)
pkg_check_modules(EXIV2 REQUIRED IMPORTED_TARGET exiv2)

add_subdirectory(calib)
add_subdirectory(io)
add_subdirectory(sfm_bridge)
add_subdirectory(apps)

if(BORESIGHT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
