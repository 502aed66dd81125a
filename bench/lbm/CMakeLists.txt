# SPDX-License-Identifier: MIT
# lbm-bench: MLUPS of the fluid and PSM sweeps against an in-run triad roofline (prints a machine-readable
# last line). lbm-validate: one validation case per call, CSV line out (driven by studies/lbm/lbm_validation.py).
add_executable(lbm-bench LbmBench.cpp Triad.cpp)
target_link_libraries(lbm-bench PRIVATE lbm fluidise_warnings)
set_target_properties(lbm-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

add_executable(lbm-validate LbmValidate.cpp)
target_link_libraries(lbm-validate PRIVATE lbm_cases fluidise_warnings)
set_target_properties(lbm-validate PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# lbm-drag: drag on fixed cubic arrays and random packings in periodic boxes (docs/drag.md; driven by
# studies/drag/drag_runs.py).
add_executable(lbm-drag LbmDrag.cpp)
target_link_libraries(lbm-drag PRIVATE lbm_cases fluidise_warnings)
set_target_properties(lbm-drag PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# lbm-bench-drag: a coupled step's cost with the corrected drag against the default mapping, same run.
add_executable(lbm-bench-drag DragCost.cpp)
target_link_libraries(lbm-bench-drag PRIVATE lbm_cases fluidise_warnings)
set_target_properties(lbm-bench-drag PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
