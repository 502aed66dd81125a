# SPDX-License-Identifier: MIT
# lbm tests. "unit;lbm": fast (< ~2 s in Release), also run under ASan+UBSan.
# "lbm;physics": validations with steady states and convergence studies (Release only, ~1 min).
fluidise_add_gtest(lbm_unit_tests
  SOURCES ConservationTest.cpp ConvergenceTest.cpp DescriptorTest.cpp ForceTorqueTest.cpp GuardsTest.cpp IncrementalMappingTest.cpp PsmTest.cpp
          SolidFractionTest.cpp UnitsTest.cpp VtkWriterTest.cpp DragCasesTest.cpp
  LIBS lbm lbm_vtk lbm_cases
  LABELS "unit;lbm")
fluidise_add_gtest(lbm_physics_tests
  SOURCES FrameInvarianceTest.cpp PoiseuilleTest.cpp OpenBoundaryTest.cpp PsmPlugTest.cpp RemapToleranceTest.cpp ThroughputTest.cpp
          ZickHomsyTest.cpp CorrectedDragTest.cpp
  LIBS lbm lbm_cases
  LABELS "lbm;physics")
target_compile_definitions(lbm_physics_tests PRIVATE FLUIDISE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# lbm-validate refuses to report an unconverged run: exit status 1 and the message. A Zick-Homsy
# run at d = 5 needs ~800 steps (lbm/README.md); capped at 200 it must fail.
if(TARGET lbm-validate)
  add_test(NAME lbm_validate_cap_is_an_error
           COMMAND sh -c "out=$(\"$0\" zickhomsy TRT 0.8 5 0.125 eq28 --max-steps 200 2>&1); rc=$?; echo \"$out\"; \
test $rc -eq 1 && echo \"$out\" | grep -q 'not converged after 200 steps, last relative change'"
                   $<TARGET_FILE:lbm-validate>)
  set_tests_properties(lbm_validate_cap_is_an_error PROPERTIES LABELS "unit;lbm;quick")
endif()
