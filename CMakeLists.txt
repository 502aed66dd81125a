# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.20)
project(fluidise VERSION 0.1.0 LANGUAGES C CXX) # C: FindHDF5 probes with a C compile

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON) # static libs are linked into the Python module
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_INSTALL_RPATH_USE_LINK_PATH ON) # installed binaries keep the HDF5 run path they were built with
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(BUILD_TESTING "Build the GoogleTest suite" ON)
option(FLUIDISE_BUILD_PYTHON "Build the pybind11 module used inside YADE" ON)
option(FLUIDISE_NATIVE "Compile for the build machine's CPU (-march=native)" ON)
option(FLUIDISE_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(FLUIDISE_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(FLUIDISE_BENCH "Build the benchmark programs" ON)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

# Warnings apply to our targets only (added through this interface target, never globally).
add_library(fluidise_warnings INTERFACE)
target_compile_options(fluidise_warnings INTERFACE -Wall -Wextra -Wpedantic)

add_library(fluidise_options INTERFACE)
if(FLUIDISE_NATIVE AND NOT FLUIDISE_FUZZ)
  target_compile_options(fluidise_options INTERFACE -march=native)
endif()
if(FLUIDISE_SANITIZE)
  target_compile_options(fluidise_options INTERFACE -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
  target_link_options(fluidise_options INTERFACE -fsanitize=address,undefined -fno-sanitize-recover=all)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP)

add_subdirectory(lbm)
add_subdirectory(analysis)
add_subdirectory(yade_engine) # its pybind11 module only with FLUIDISE_BUILD_PYTHON

if(FLUIDISE_BENCH)
  foreach(dir analysis lbm yade_engine)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/${dir}/CMakeLists.txt)
      add_subdirectory(bench/${dir})
    endif()
  endforeach()
endif()
if(FLUIDISE_FUZZ AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/CMakeLists.txt)
  add_subdirectory(fuzz)
endif()

if(BUILD_TESTING)
  enable_testing()
  add_subdirectory(tests)
endif()
