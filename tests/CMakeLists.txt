find_package(GTest REQUIRED)
include(GoogleTest)

# LAMMPS-free unit tests of the core.
add_executable(test_core
  core/test_binning.cpp
  core/test_contact_maps.cpp
  core/test_contact_step.cpp
  core/test_drive.cpp
  core/test_fields.cpp
  core/test_geometry.cpp
  core/test_modes.cpp
  core/test_output_file.cpp
  core/test_restart_layout.cpp
  core/test_rolls.cpp
  core/test_study.cpp)
target_link_libraries(test_core PRIVATE annulus_core GTest::gtest_main)
gtest_discover_tests(test_core DISCOVERY_TIMEOUT 60)

# Tests of the styles through the LAMMPS library interface.
add_library(lammps_session STATIC lammps/lammps_session.cpp lammps/scenes.cpp)
target_include_directories(lammps_session PUBLIC lammps "${lammps_source}/src")
target_link_libraries(lammps_session PUBLIC lammps_shared)
target_compile_definitions(lammps_session PRIVATE
  ANNULUS_PLUGIN_FILE="$<TARGET_FILE:annulusplugin>")
add_dependencies(lammps_session annulusplugin)

set(style_tests
  test_binning_styles
  test_restitution
  test_energy_balance
  test_restart
  test_bad_input
  test_stability
  test_stress_scenes
  test_run_boundaries
  test_oblique_impact)
foreach(name IN LISTS style_tests)
  add_executable(${name} lammps/${name}.cpp)
  target_link_libraries(${name} PRIVATE lammps_session annulus_core GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120)
endforeach()

# The material and contact files of potentials/.
add_executable(test_potentials lammps/test_potentials.cpp)
target_link_libraries(test_potentials PRIVATE lammps_session annulus_core GTest::gtest_main)
target_compile_definitions(test_potentials PRIVATE
  ANNULUS_POTENTIALS_DIR="${PROJECT_SOURCE_DIR}/potentials")
gtest_discover_tests(test_potentials DISCOVERY_TIMEOUT 120)

# Smoke versions of the examples.
add_subdirectory(examples)

# Two-rank runs; Open MPI needs leave to run as root and to oversubscribe.
add_executable(test_mpi_tallies mpi/test_mpi_tallies.cpp)
target_link_libraries(test_mpi_tallies PRIVATE lammps_session annulus_core GTest::gtest)
add_test(NAME mpi_tallies_2_ranks
  COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 --oversubscribe
          $<TARGET_FILE:test_mpi_tallies>)
set_tests_properties(mpi_tallies_2_ranks PROPERTIES
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1;OMPI_MCA_mpi_yield_when_idle=1")

# The tests of the reference event-driven hard-sphere engine and of its
# program (built with the package, tests/edmd).
add_subdirectory(edmd/engine/tests)
add_subdirectory(edmd/app/tests)

# annulus-rolls on field files of a short engine run: the file's own
# analysis, parts of the window, directories, and its bad input.
add_test(NAME annulus_rolls_files
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/rolls/test_annulus_rolls.py
          ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR}/examples/scenes/monolayer.yaml
          ${CMAKE_CURRENT_BINARY_DIR}/annulus-rolls-files)
set_tests_properties(annulus_rolls_files PROPERTIES TIMEOUT 300)

# The Python package tools/annulus (docs/python.rst) on the field files of a
# short engine run: the values as the file has them, mixed sets refused.
add_test(NAME python_annulus_package
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/python/test_annulus_package.py
          ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR}/examples/scenes/monolayer.yaml
          ${CMAKE_CURRENT_BINARY_DIR}/python-annulus-package)
set_tests_properties(python_annulus_package PROPERTIES TIMEOUT 300)

# Tracers in LAMMPS (docs/annulus_pept.rst): the stock dump recipe on grains
# in free flight, converted to the tracer trajectory format.
add_test(NAME python_lammps_tracers
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/python/test_lammps_tracers.py
          ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/python-lammps-tracers)
set_tests_properties(python_lammps_tracers PROPERTIES TIMEOUT 120)

# Virtual PEPT (docs/annulus_pept.rst): the emulator and the analysis on
# synthetic trajectories with known answers, and the analysis of exact
# engine tracers against the exact fields of the same run.
add_test(NAME python_pept
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/python/test_pept.py
          ${CMAKE_CURRENT_BINARY_DIR}/python-pept)
set_tests_properties(python_pept PROPERTIES TIMEOUT 300)
add_test(NAME pept_convergence
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/python/test_pept_convergence.py
          ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR}/examples/scenes/monolayer.yaml
          ${CMAKE_CURRENT_BINARY_DIR}/pept-convergence)
set_tests_properties(pept_convergence PROPERTIES TIMEOUT 300)

# tools/annulus-sweep (docs/annulus_sweep.rst) without a cluster: the sweep
# file, its errors (annulus-edmd --check on every point), the resume rule on
# short one-layer points, and the Slurm backend against stand-in commands.
add_test(NAME python_sweep
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/python/test_sweep.py
          ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR}/examples/scenes/phase_map_one_layer.yaml
          ${CMAKE_CURRENT_BINARY_DIR}/python-sweep)
set_tests_properties(python_sweep PROPERTIES TIMEOUT 300)

# The same sweeps on a real one-node Slurm cluster started (and stopped) by
# the test: a task cancelled mid-run and resumed, the table identical to the
# local backend's. Skipped (77) where Slurm is not installed or cannot start.
add_test(NAME slurm_sweep
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/slurm/test_slurm_sweep.py
          ${PROJECT_SOURCE_DIR}/tools/annulus-sweep ${CMAKE_BINARY_DIR}
          ${PROJECT_SOURCE_DIR}/examples/scenes/phase_map_four_layers.yaml
          ${CMAKE_CURRENT_BINARY_DIR}/slurm-sweep)
set_tests_properties(slurm_sweep PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
