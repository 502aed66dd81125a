# SPDX-License-Identifier: MIT
# fluidise-bench-analysis: HDF5 read time vs the time of all metrics on a 1e6-grain synthetic packing.
add_executable(fluidise-bench-analysis BenchAnalysis.cpp)
target_link_libraries(fluidise-bench-analysis PRIVATE analysis fluidise_warnings)
