# SPDX-License-Identifier: MIT
# target snapshot: HDF5 snapshot I/O (schema v1). Depends only on HDF5 (C API), linked PRIVATE:
# the public headers carry no HDF5 types.
find_package(HDF5 REQUIRED COMPONENTS C)
add_library(snapshot STATIC Snapshot.cpp SnapshotIO.cpp Validate.cpp Hdf5.cpp)
target_include_directories(snapshot PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(snapshot PRIVATE hdf5::hdf5 fluidise_warnings PUBLIC fluidise_options)
