# SPDX-License-Identifier: MIT
# lbm tests. "unit;lbm": fast, also run under ASan+UBSan. "lbm;physics": heavier validations (Release only).
fluidise_add_gtest(lbm_unit_tests
  SOURCES PoiseuilleTest.cpp
  LIBS lbm
  LABELS "unit;lbm")
