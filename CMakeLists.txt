# ROCKDEM: a LAMMPS plugin for 2D bonded-particle rock models (PFC2D-style).
# Built against a LAMMPS 4Feb2025 source tree and its build (tools/rockdem build does this).
cmake_minimum_required(VERSION 3.16)
project(rockdem VERSION 0.1 LANGUAGES CXX)

set(LAMMPS_SOURCE_DIR "" CACHE PATH "LAMMPS src/ folder")
set(LAMMPS_BUILD_DIR "" CACHE PATH "LAMMPS cmake build folder (holds liblammps.so)")
if(NOT LAMMPS_SOURCE_DIR OR NOT EXISTS "${LAMMPS_SOURCE_DIR}/lammps.h")
  message(FATAL_ERROR "Set LAMMPS_SOURCE_DIR to a LAMMPS 4Feb2025 src/ folder")
endif()

# LAMMPS's plugin interface (MPI, OpenMP, integer sizes); it forces C++11, so set 17 after
list(APPEND CMAKE_MODULE_PATH "${LAMMPS_SOURCE_DIR}/../cmake/Modules")
include(CheckIncludeFileCXX)
include(LAMMPSInterfacePlugin)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

set(PKG ${CMAKE_CURRENT_SOURCE_DIR}/src-package/ROCKDEM)
# CONFIGURE_DEPENDS: a checkout that gains a style rebuilds without a manual cmake run
file(GLOB ROCKDEM_SOURCES CONFIGURE_DEPENDS ${PKG}/*.cpp)
add_library(rockdemplugin MODULE ${ROCKDEM_SOURCES})
target_include_directories(rockdemplugin PRIVATE ${PKG} ${LAMMPS_SOURCE_DIR})
target_link_libraries(rockdemplugin PRIVATE lammps)
target_compile_options(rockdemplugin PRIVATE -Wall -Wextra -Wno-unused-parameter)
set_target_properties(rockdemplugin PROPERTIES PREFIX "" SUFFIX ".so" LINK_FLAGS "-rdynamic")

# LAMMPS-free physics kernels: GoogleTest
enable_testing()
find_package(GTest)
if(GTest_FOUND)
  file(GLOB UNIT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/unit/*.cpp)
  add_executable(test_physics ${UNIT_SOURCES})
  target_include_directories(test_physics PRIVATE ${PKG})
  target_link_libraries(test_physics PRIVATE GTest::gtest_main)
  include(GoogleTest)
  gtest_discover_tests(test_physics)
else()
  message(WARNING "GoogleTest not found: unit tests of the physics kernels are not built")
endif()
