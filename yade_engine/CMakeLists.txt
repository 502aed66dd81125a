# SPDX-License-Identifier: MIT
# yade_engine: the C++ core of the YADE coupling (no YADE or Python types) + the pybind11 module.
add_library(yade_engine STATIC SnapshotArrays.cpp)
target_include_directories(yade_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(yade_engine PUBLIC snapshot fluidise_options PRIVATE fluidise_warnings)
if(TARGET lbm AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/Coupler.cpp)
  target_sources(yade_engine PRIVATE Coupler.cpp)
  target_link_libraries(yade_engine PUBLIC lbm)
  target_compile_definitions(yade_engine PUBLIC FLUIDISE_HAVE_COUPLER=1)
endif()

if(NOT FLUIDISE_BUILD_PYTHON)
  return()
endif()

# YADE runs on Debian's interpreter: build the module for /usr/bin/python3, not the first python3 on PATH.
if(EXISTS /usr/bin/python3 AND NOT DEFINED Python_EXECUTABLE)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python COMPONENTS Interpreter Development.Module REQUIRED)
find_package(pybind11 CONFIG REQUIRED)

set(FLUIDISE_PYTHON_DIR ${CMAKE_BINARY_DIR}/python CACHE INTERNAL "build-tree Python package root")
set(FLUIDISE_PYTHON_EXECUTABLE ${Python_EXECUTABLE} CACHE INTERNAL "the interpreter the module is built for")
pybind11_add_module(_fluidise NO_EXTRAS module.cpp) # NO_EXTRAS: no LTO (its lto-wrapper warns), no strip
target_link_libraries(_fluidise PRIVATE yade_engine fluidise_warnings)
set_target_properties(_fluidise PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${FLUIDISE_PYTHON_DIR}/fluidise)

# fluidise._analysis: the analysis library's compute objects for fluidise.analysis (its own module: the
# coupling core above never links the metrics; this one never links the lattice).
if(TARGET analysis AND TARGET importers)
  pybind11_add_module(_analysis NO_EXTRAS AnalysisModule.cpp)
  target_link_libraries(_analysis PRIVATE analysis importers fluidise_warnings)
  set_target_properties(_analysis PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${FLUIDISE_PYTHON_DIR}/fluidise)
endif()

# The pure-Python part is copied next to the module, so scripts run from the build tree
# (PYTHONPATH=build/python, set by the scripts themselves).
file(GLOB FLUIDISE_PY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/fluidise/*.py)
foreach(src ${FLUIDISE_PY_SOURCES})
  get_filename_component(name ${src} NAME)
  configure_file(${src} ${FLUIDISE_PYTHON_DIR}/fluidise/${name} COPYONLY)
endforeach()

# `cmake --install build` puts the package where Debian's python3 (and so YADE) finds it: with the
# default prefix /usr/local that is /usr/local/lib/python3.11/dist-packages (on Debian's sys.path).
set(FLUIDISE_PYTHON_INSTALL_DIR lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages
    CACHE STRING "where the fluidise Python package is installed, relative to CMAKE_INSTALL_PREFIX")
install(TARGETS _fluidise LIBRARY DESTINATION ${FLUIDISE_PYTHON_INSTALL_DIR}/fluidise)
install(FILES ${FLUIDISE_PY_SOURCES} DESTINATION ${FLUIDISE_PYTHON_INSTALL_DIR}/fluidise)
if(TARGET _analysis)
  install(TARGETS _analysis LIBRARY DESTINATION ${FLUIDISE_PYTHON_INSTALL_DIR}/fluidise)
endif()
