# SPDX-License-Identifier: MIT
find_package(HDF5 REQUIRED COMPONENTS C)
add_library(snapshot STATIC Snapshot.cpp)
target_include_directories(snapshot PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(snapshot PRIVATE fluidise_warnings PUBLIC fluidise_options)
