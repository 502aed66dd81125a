# SPDX-License-Identifier: MIT
find_package(nlohmann_json 3 REQUIRED)

fluidise_add_gtest(analysis_tests
  SOURCES ContactNetworkTest.cpp LayerBinningTest.cpp LatticeTest.cpp HandNetworkTest.cpp
          HydraulicGradientTest.cpp CriticalOnsetTest.cpp LayerTableTest.cpp
  LIBS analysis nlohmann_json::nlohmann_json
  LABELS "unit;analysis")
