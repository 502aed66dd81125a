# SPDX-License-Identifier: MIT
# Snapshot I/O and LIGGGHTS importer tests.
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(ZLIB REQUIRED)

# unit tests: the broken-file tests edit files with the HDF5 C API, the importer tests write gzip
fluidise_add_gtest(snapshot_tests
  SOURCES SnapshotIOTest.cpp SnapshotBrokenFileTest.cpp ValidateTest.cpp FluidFieldTest.cpp
  LIBS snapshot hdf5::hdf5
  LABELS "unit;analysis")
# the reader's direct and HDF5 paths on other writers' layouts, and a file of the previous writer
fluidise_add_gtest(snapshot_read_path_tests
  SOURCES ReadPathTest.cpp
  LIBS snapshot hdf5::hdf5
  LABELS "unit;analysis")
target_compile_definitions(snapshot_read_path_tests PRIVATE
                           FLUIDISE_SNAPSHOT_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data/snapshot")
fluidise_add_gtest(importer_tests
  SOURCES LiggghtsReaderTest.cpp
  LIBS importers ZLIB::ZLIB
  LABELS "unit;analysis")

# Fixture: a real small LIGGGHTS packing (tests/data/liggghts/in.small, ~3 s on one core) in
# ${CMAKE_BINARY_DIR}/tests/liggghts-small/{atoms,pairs,walls}.dump and walls.stl.
find_program(LIGGGHTS_EXECUTABLE liggghts)
if(LIGGGHTS_EXECUTABLE)
  set(small_dir ${CMAKE_BINARY_DIR}/tests/liggghts-small)
  add_test(NAME liggghts_small_packing
           COMMAND sh ${PROJECT_SOURCE_DIR}/tests/data/liggghts/run_packing.sh ${small_dir} ${LIGGGHTS_EXECUTABLE})
  set_tests_properties(liggghts_small_packing PROPERTIES FIXTURES_SETUP liggghts_small LABELS "liggghts"
                       TIMEOUT 300)

  # the importer on that packing (needs the fixture, so not through fluidise_add_gtest)
  add_executable(liggghts_packing_tests LiggghtsPackingTest.cpp)
  target_compile_definitions(liggghts_packing_tests PRIVATE FLUIDISE_LIGGGHTS_SMALL_DIR="${small_dir}")
  target_link_libraries(liggghts_packing_tests PRIVATE importers ZLIB::ZLIB GTest::gtest_main
                        fluidise_warnings fluidise_options)
  set_target_properties(liggghts_packing_tests PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  gtest_discover_tests(liggghts_packing_tests TEST_PREFIX "liggghts_packing."
                       PROPERTIES LABELS "liggghts" FIXTURES_REQUIRED liggghts_small
                       DISCOVERY_TIMEOUT 120 WORKING_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
else()
  message(WARNING "liggghts not found: the LIGGGHTS packing tests are not registered")
endif()
