# SPDX-License-Identifier: MIT
# The DEM on YADE's MPI engine (yade.mpy, fluidise.mpi) with real mpiexec, 3 ranks oversubscribed:
# the exchange against the serial engine to round-off (frictionless grains), and the column with --mpi
# (a worker killed after stage 1, resumed, compared with the serial twin from the same dry state).
if(NOT TARGET _fluidise)
  return()
endif()
find_program(YADE_EXECUTABLE yade REQUIRED)
find_program(MPIEXEC_EXECUTABLE NAMES mpiexec mpirun)
if(NOT MPIEXEC_EXECUTABLE)
  message(STATUS "tests/mpi: no mpiexec (openmpi-bin), the distributed tests are left out")
  return()
endif()
set(script ${PROJECT_SOURCE_DIR}/scripts/fluidisation_column.py)
set(dir ${CMAKE_BINARY_DIR}/tests/mpi)
set(env "PYTHONPATH=${FLUIDISE_PYTHON_DIR};FLUIDISE_CLI=$<TARGET_FILE:fluidise>;FLUIDISE_THREADS=1")
set(drv ${CMAKE_CURRENT_SOURCE_DIR}/column_mpi.py)

add_test(NAME mpi_exchange_roundoff
         COMMAND ${FLUIDISE_PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/exchange_roundoff.py ${YADE_EXECUTABLE}
                 ${MPIEXEC_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/mpi_scene.py ${dir}/exchange)
# The dry stages on the workers against the serial column_run test (tests/column).
add_test(NAME mpi_column_deposition
         COMMAND ${FLUIDISE_PYTHON_EXECUTABLE} ${drv} deposition ${YADE_EXECUTABLE} ${MPIEXEC_EXECUTABLE} ${script}
                 ${CMAKE_BINARY_DIR}/tests/column/unbroken ${dir}/deposition)
# The other column runs start from the dry state of the column_run test.
add_test(NAME mpi_column_kill
         COMMAND ${FLUIDISE_PYTHON_EXECUTABLE} ${drv} kill ${YADE_EXECUTABLE} ${MPIEXEC_EXECUTABLE} ${script}
                 ${CMAKE_BINARY_DIR}/tests/column/unbroken ${dir}/column)
add_test(NAME mpi_column_resume
         COMMAND ${FLUIDISE_PYTHON_EXECUTABLE} ${drv} resume ${YADE_EXECUTABLE} ${MPIEXEC_EXECUTABLE} ${script} ${dir}/column)
add_test(NAME mpi_column_serial
         COMMAND ${FLUIDISE_PYTHON_EXECUTABLE} ${drv} serial ${YADE_EXECUTABLE} ${script}
                 ${CMAKE_BINARY_DIR}/tests/column/unbroken ${dir}/serial)
add_test(NAME mpi_column_compare
         COMMAND ${FLUIDISE_PYTHON_EXECUTABLE} ${drv} compare $<TARGET_FILE:fluidise> ${dir}/column ${dir}/serial)
set_tests_properties(mpi_column_deposition mpi_column_kill mpi_column_serial PROPERTIES FIXTURES_REQUIRED column_unbroken)
set_tests_properties(mpi_column_kill PROPERTIES FIXTURES_SETUP mpi_killed)
set_tests_properties(mpi_column_resume PROPERTIES FIXTURES_REQUIRED mpi_killed FIXTURES_SETUP mpi_resumed)
set_tests_properties(mpi_column_serial PROPERTIES FIXTURES_SETUP mpi_serial)
set_tests_properties(mpi_column_compare PROPERTIES FIXTURES_REQUIRED "mpi_resumed;mpi_serial")
set_tests_properties(mpi_exchange_roundoff mpi_column_deposition mpi_column_kill mpi_column_resume mpi_column_serial mpi_column_compare
                     PROPERTIES LABELS "mpi;yade" TIMEOUT 900 ENVIRONMENT "${env}" RUN_SERIAL TRUE)
# The distributed deposition runs ~26,000 DEM steps on 3 oversubscribed ranks (737 s measured with a
# two-threaded job beside it): a longer hang guard than the others.
set_tests_properties(mpi_column_deposition PROPERTIES TIMEOUT 1800)
