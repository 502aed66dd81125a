# SPDX-License-Identifier: MIT
# target lbm_vtk: ParaView output of rho, u, eps as legacy VTK STRUCTURED_POINTS (binary); depends on lbm only.
add_library(lbm_vtk STATIC VtkWriter.cpp)
target_link_libraries(lbm_vtk PUBLIC lbm PRIVATE fluidise_warnings)
