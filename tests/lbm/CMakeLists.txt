# SPDX-License-Identifier: MIT
# lbm tests. "unit;lbm": fast (< ~2 s in Release), also run under ASan+UBSan.
# "lbm;physics": validations with steady states and convergence studies (Release only, ~1 min).
fluidise_add_gtest(lbm_unit_tests
  SOURCES ConservationTest.cpp DescriptorTest.cpp ForceTorqueTest.cpp GuardsTest.cpp PsmTest.cpp
          SolidFractionTest.cpp UnitsTest.cpp VtkWriterTest.cpp
  LIBS lbm lbm_vtk
  LABELS "unit;lbm")
fluidise_add_gtest(lbm_physics_tests
  SOURCES FrameInvarianceTest.cpp PoiseuilleTest.cpp OpenBoundaryTest.cpp PsmPlugTest.cpp ZickHomsyTest.cpp
  LIBS lbm lbm_cases
  LABELS "lbm;physics")
