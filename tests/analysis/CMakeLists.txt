# SPDX-License-Identifier: MIT
find_package(nlohmann_json 3 REQUIRED)

# metrics on lattices and hand-made networks built in code
fluidise_add_gtest(analysis_tests
  SOURCES ContactNetworkTest.cpp LayerBinningTest.cpp LatticeTest.cpp HandNetworkTest.cpp
          HydraulicGradientTest.cpp CriticalOnsetTest.cpp LayerTableTest.cpp
  LIBS analysis nlohmann_json::nlohmann_json
  LABELS "unit;analysis")

if(TARGET fluidise)
  # the built executable: exit codes, messages, outputs
  fluidise_add_gtest(analysis_cli_tests
    SOURCES CliTest.cpp PriorCliTest.cpp
    LIBS snapshot nlohmann_json::nlohmann_json
    LABELS "unit;analysis")
  target_compile_definitions(analysis_cli_tests PRIVATE FLUIDISE_EXE="$<TARGET_FILE:fluidise>")
  add_dependencies(analysis_cli_tests fluidise)

  # `fluidise export`: the VTK writer, the view arrays against the analysis objects, and the command
  fluidise_add_gtest(analysis_export_tests
    SOURCES ExportTest.cpp ExportCliTest.cpp
    LIBS analysis snapshot
    LABELS "unit;analysis")
  target_compile_definitions(analysis_export_tests PRIVATE FLUIDISE_EXE="$<TARGET_FILE:fluidise>")
  add_dependencies(analysis_export_tests fluidise)

  # cross-check with LIGGGHTS's own computes on the liggghts_small fixture packing (tests/snapshot)
  add_executable(analysis_liggghts_tests LiggghtsCrossCheckTest.cpp)
  target_compile_definitions(analysis_liggghts_tests PRIVATE FLUIDISE_EXE="$<TARGET_FILE:fluidise>"
                             FLUIDISE_LIGGGHTS_SMALL_DIR="${CMAKE_BINARY_DIR}/tests/liggghts-small")
  target_link_libraries(analysis_liggghts_tests PRIVATE snapshot nlohmann_json::nlohmann_json GTest::gtest_main
                        fluidise_warnings fluidise_options)
  add_dependencies(analysis_liggghts_tests fluidise)
  set_target_properties(analysis_liggghts_tests PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  add_test(NAME analysis_liggghts_crosscheck COMMAND analysis_liggghts_tests
           WORKING_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  set_tests_properties(analysis_liggghts_crosscheck PROPERTIES LABELS "analysis;liggghts"
                       FIXTURES_REQUIRED liggghts_small TIMEOUT 120)
endif()

# fluidise.analysis from Debian's python3: the hand network, bad arrays, and the real LIGGGHTS packing of
# the liggghts_small fixture against `fluidise analyse` (and the report's files against the CLI's)
if(TARGET _analysis AND TARGET fluidise)
  add_test(NAME analysis_python_api
           COMMAND ${FLUIDISE_PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python_api.py
                   ${CMAKE_BINARY_DIR}/tests/liggghts-small $<TARGET_FILE:fluidise> ${PROJECT_SOURCE_DIR}/tests/data/snapshot
                   ${PROJECT_SOURCE_DIR}/analysis/README.md
           WORKING_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  set_tests_properties(analysis_python_api PROPERTIES LABELS "analysis;liggghts" FIXTURES_REQUIRED liggghts_small
    TIMEOUT 120 ENVIRONMENT "PYTHONPATH=${FLUIDISE_PYTHON_DIR};OMP_NUM_THREADS=1;MPLBACKEND=Agg")
endif()

# fluidise.analysis.from_yade on a live YADE scene (a 3x3x3 stack with counted contacts)
find_program(YADE_EXECUTABLE yade)
if(TARGET _analysis AND YADE_EXECUTABLE)
  add_test(NAME analysis_yade_scene COMMAND ${YADE_EXECUTABLE} -n -x ${CMAKE_CURRENT_SOURCE_DIR}/yade_scene.py
           WORKING_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  set_tests_properties(analysis_yade_scene PROPERTIES LABELS "analysis;yade" TIMEOUT 120
    ENVIRONMENT "FLUIDISE_PYTHON_DIR=${FLUIDISE_PYTHON_DIR};OMP_NUM_THREADS=1")
endif()
