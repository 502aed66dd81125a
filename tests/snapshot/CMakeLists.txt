# SPDX-License-Identifier: MIT
# Snapshot I/O tests. The broken-file tests edit files with the HDF5 C API directly.
find_package(HDF5 REQUIRED COMPONENTS C)
fluidise_add_gtest(snapshot_tests
  SOURCES SnapshotIOTest.cpp SnapshotBrokenFileTest.cpp ValidateTest.cpp
  LIBS snapshot hdf5::hdf5
  LABELS "unit;analysis")
