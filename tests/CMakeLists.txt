# SPDX-License-Identifier: MIT
find_package(GTest REQUIRED)
include(GoogleTest)

# Labels: "unit", fast C++ unit tests, also run under ASan+UBSan by scripts/test.sh; "physics", the
# solver against analytical and published references in seconds; "quick", the tier for the
# edit-build-test loop (ctest -L quick: ~1.5 min on 2 cores): every unit and physics test, the Python
# tests of the package that need no YADE, and the short YADE tests (the coupling cases, the column's bad
# input); the column and MPI runs, minutes each, are left to the full suite. Each directory labels its
# tests quick; fluidise_add_gtest does it for every unit or physics GoogleTest.
# fluidise_add_gtest(NAME SOURCES a.cpp ... LIBS lib ... LABELS unit;analysis)
function(fluidise_add_gtest name)
  cmake_parse_arguments(A "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  if("unit" IN_LIST A_LABELS OR "physics" IN_LIST A_LABELS)
    list(APPEND A_LABELS quick)
  endif()
  add_executable(${name} ${A_SOURCES})
  target_link_libraries(${name} PRIVATE ${A_LIBS} GTest::gtest_main GTest::gmock fluidise_warnings fluidise_options)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 WORKING_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  # A label list given through gtest_discover_tests PROPERTIES is split into separate arguments (the
  # tests would get the first label only), so the labels are set by a ctest include file read after
  # the discovery file, from the list of discovered tests it defines (<target>_TESTS).
  set(labels_file ${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake)
  file(WRITE ${labels_file} "foreach(t IN LISTS ${name}_TESTS)\n"
       "  set_tests_properties(\"\${t}\" PROPERTIES LABELS \"${A_LABELS}\")\nendforeach()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${labels_file})
endfunction()

foreach(dir snapshot analysis lbm yade_engine column views mpi)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
