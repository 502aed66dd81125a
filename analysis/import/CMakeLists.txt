# SPDX-License-Identifier: MIT
# target importers: LIGGGHTS 3.8 text dumps (plain or gzipped) -> snapshot::Snapshot.
# Depends on snapshot and zlib (PRIVATE: the public header carries no zlib types).
find_package(ZLIB REQUIRED)
add_library(importers STATIC LiggghtsReader.cpp LineReader.cpp DumpFrame.cpp ColumnLayout.cpp StlBox.cpp)
target_include_directories(importers PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(importers PUBLIC snapshot PRIVATE ZLIB::ZLIB fluidise_warnings)
