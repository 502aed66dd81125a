# SPDX-License-Identifier: MIT
# snapshot: HDF5 snapshot I/O (depends only on HDF5)
add_subdirectory(snapshot)
# importers: LIGGGHTS dumps -> Snapshot (depends on snapshot, zlib)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/import/CMakeLists.txt)
  add_subdirectory(import)
endif()

# analysis: micromechanics metrics over one shared contact network (snapshot + Eigen; never lbm)
find_package(nlohmann_json 3 REQUIRED)
add_library(analysis STATIC
  ContactNetwork.cpp LayerBinning.cpp CoordinationNumber.cpp StableFraction.cpp SlidingIndex.cpp
  ConstraintRatio.cpp BrokenContacts.cpp Stress.cpp VoidRatio.cpp HydraulicGradient.cpp
  CriticalOnset.cpp LayerTable.cpp LayerAnalysis.cpp SeriesAnalysis.cpp ArrayInput.cpp
  export/VtkXml.cpp export/SnapshotViews.cpp export/StagedFiles.cpp export/ExportSeries.cpp)
target_include_directories(analysis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(analysis PUBLIC snapshot Eigen3::Eigen PRIVATE nlohmann_json::nlohmann_json fluidise_warnings)

# fluidise: the command-line tool (needs the HDF5 I/O and the importers)
if(TARGET importers)
  find_package(Boost REQUIRED COMPONENTS program_options)
  add_executable(fluidise cli/main.cpp cli/AnalyseCommand.cpp cli/InfoCommand.cpp cli/ConvertCommand.cpp
                 cli/ExportCommand.cpp cli/CliSupport.cpp)
  target_link_libraries(fluidise PRIVATE analysis importers Boost::program_options fluidise_warnings)
  install(TARGETS fluidise RUNTIME DESTINATION bin) # `cmake --install build`: /usr/local/bin/fluidise
endif()
