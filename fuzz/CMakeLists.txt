# SPDX-License-Identifier: MIT
# libFuzzer targets (configured only with -DFLUIDISE_FUZZ=ON and clang; see scripts/fuzz.sh, which
# also compiles the libraries with -fsanitize=fuzzer-no-link,address,undefined for coverage).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "FLUIDISE_FUZZ needs clang++ (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()
foreach(target fuzz_liggghts fuzz_snapshot)
  if(target STREQUAL fuzz_liggghts)
    add_executable(${target} FuzzLiggghts.cpp)
    target_link_libraries(${target} PRIVATE importers)
  else()
    add_executable(${target} FuzzSnapshot.cpp)
    target_link_libraries(${target} PRIVATE snapshot)
  endif()
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer -g)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${target} PRIVATE fluidise_warnings)
endforeach()
