# SPDX-License-Identifier: MIT
if(TARGET lbm)
  fluidise_add_gtest(coupler_tests SOURCES CouplerTest.cpp LIBS yade_engine LABELS "unit;coupling")
endif()

# Real YADE: each script asserts and exits non-zero on failure (`yade -n -x`).
if(TARGET _fluidise)
  find_program(YADE_EXECUTABLE yade REQUIRED)
  foreach(case fixed_sphere_loads snapshot_roundtrip settling_periodic)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/yade_${case}.py)
      add_test(NAME yade_${case} COMMAND ${YADE_EXECUTABLE} -n -x ${CMAKE_CURRENT_SOURCE_DIR}/yade_${case}.py
               WORKING_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
      set_tests_properties(yade_${case} PROPERTIES LABELS "coupling;yade" TIMEOUT 900
        ENVIRONMENT "PYTHONPATH=${FLUIDISE_PYTHON_DIR};FLUIDISE_CLI=$<TARGET_FILE:fluidise>;OMP_NUM_THREADS=1")
    endif()
  endforeach()
endif()
