# SPDX-License-Identifier: MIT
# snapshot: HDF5 snapshot I/O (depends only on HDF5)
add_subdirectory(snapshot)
# importers: LIGGGHTS dumps -> Snapshot (depends on snapshot, zlib)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/import/CMakeLists.txt)
  add_subdirectory(import)
endif()
