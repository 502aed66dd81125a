# SPDX-License-Identifier: MIT
# target lbm: D3Q19 PSM solver. PUBLIC Eigen3 (+OpenMP) only, never HDF5, pybind11, YADE, analysis.
