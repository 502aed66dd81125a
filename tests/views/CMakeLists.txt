# SPDX-License-Identifier: MIT
# `fluidise export` read back with VTK's own readers (Debian python3-vtk9, installed by scripts/setup.sh),
# through the compiled module and fluidise.views (no YADE). Runs on the interpreter the module is built for.
if(TARGET _fluidise AND TARGET fluidise)
  add_test(NAME views_export_roundtrip
           COMMAND ${FLUIDISE_PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/export_roundtrip.py
           WORKING_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  set_tests_properties(views_export_roundtrip PROPERTIES LABELS "analysis;views;quick" TIMEOUT 120
    ENVIRONMENT "PYTHONPATH=${FLUIDISE_PYTHON_DIR};FLUIDISE_CLI=$<TARGET_FILE:fluidise>;OMP_NUM_THREADS=1;MPLBACKEND=Agg")
endif()
