cmake_minimum_required(VERSION 3.16)
project(tvr LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(TVR_BUILD_RTL "Build the Verilator testbench (tvr-sim) and the RTL tests" ON)
set(TVR_DATA_DIR "${CMAKE_SOURCE_DIR}/data" CACHE PATH "Where scripts/fetch-data.sh puts the real volumes")

# Warnings for the project's own code, as an interface target.
add_library(tvr_warnings INTERFACE)
target_compile_options(tvr_warnings INTERFACE -Wall -Wextra)

find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)
# Debian's OpenImageIO CMake target wants OpenCV's headers; pkg-config does not.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
find_path(GLM_INCLUDE_DIR glm/glm.hpp REQUIRED)
find_package(Catch2 REQUIRED)

enable_testing()
include(CTest)
include(Catch)

add_subdirectory(ref)
add_subdirectory(bench)
if(TVR_BUILD_RTL)
  find_package(verilator REQUIRED HINTS $ENV{VERILATOR_ROOT} /usr/share/verilator)
  add_subdirectory(tb)
endif()
add_subdirectory(viewer)
add_subdirectory(tests)
