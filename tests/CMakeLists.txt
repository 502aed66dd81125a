# SPDX-License-Identifier: MIT
find_package(GTest REQUIRED)
include(GoogleTest)

# fluidise_add_gtest(NAME SOURCES a.cpp ... LIBS lib ... LABELS unit;analysis)
# Label "unit": fast C++ unit tests, also run under ASan+UBSan by scripts/test.sh.
function(fluidise_add_gtest name)
  cmake_parse_arguments(A "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${A_SOURCES})
  target_link_libraries(${name} PRIVATE ${A_LIBS} GTest::gtest_main GTest::gmock fluidise_warnings fluidise_options)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  gtest_discover_tests(${name} PROPERTIES LABELS "${A_LABELS}" DISCOVERY_TIMEOUT 120
                       WORKING_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
endfunction()

foreach(dir snapshot analysis lbm yade_engine)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
