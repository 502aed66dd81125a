# SPDX-License-Identifier: MIT
if(TARGET lbm)
  fluidise_add_gtest(coupler_tests SOURCES CouplerTest.cpp LIBS yade_engine LABELS "unit;coupling")
  fluidise_add_gtest(coupler_field_tests SOURCES CouplerFieldTest.cpp LIBS yade_engine LABELS "unit;coupling")
  fluidise_add_gtest(free_sphere_tests SOURCES FreeSphereTest.cpp LIBS yade_engine LABELS "unit;coupling")
endif()

# `cmake --install` into a scratch prefix, then YADE's interpreter imports the installed package.
if(TARGET _fluidise)
  set(inst ${CMAKE_BINARY_DIR}/tests/install-check)
  add_test(NAME install_python_package
           COMMAND sh -c "rm -rf '${inst}' && '${CMAKE_COMMAND}' --install '${CMAKE_BINARY_DIR}' --prefix '${inst}' >/dev/null && cd / && PYTHONPATH='${inst}/${FLUIDISE_PYTHON_INSTALL_DIR}' '${FLUIDISE_PYTHON_EXECUTABLE}' -c 'import fluidise, fluidise.yade, fluidise._fluidise as m; assert fluidise.__file__.startswith(\"${inst}\"); print(m.Coupler)' && test -x '${inst}/bin/fluidise'")
  set_tests_properties(install_python_package PROPERTIES LABELS "coupling;quick")
endif()

# Real YADE: each script asserts and exits non-zero on failure (`yade -n -x`).
if(TARGET _fluidise)
  find_program(YADE_EXECUTABLE yade REQUIRED)
  foreach(case fixed_sphere_loads snapshot_roundtrip settling_periodic dem_step total_shear force_balance rebuild_order)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/yade_${case}.py)
      add_test(NAME yade_${case} COMMAND ${YADE_EXECUTABLE} -n -x ${CMAKE_CURRENT_SOURCE_DIR}/yade_${case}.py
               WORKING_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
      set_tests_properties(yade_${case} PROPERTIES LABELS "coupling;yade" TIMEOUT 900
        ENVIRONMENT "PYTHONPATH=${FLUIDISE_PYTHON_DIR}:${CMAKE_CURRENT_SOURCE_DIR};FLUIDISE_CLI=$<TARGET_FILE:fluidise>;OMP_NUM_THREADS=1;FLUIDISE_THREADS=1")
    endif()
  endforeach()
  # the quick tier: each case within ~20 s (rebuild_order, ~50 s, runs in the full suite)
  foreach(case fixed_sphere_loads snapshot_roundtrip settling_periodic dem_step total_shear force_balance)
    if(TEST yade_${case})
      set_property(TEST yade_${case} APPEND PROPERTY LABELS quick)
    endif()
  endforeach()
endif()
