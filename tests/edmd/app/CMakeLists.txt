# annulus-edmd, the command-line program of the reference event-driven
# engine: scene files, initial states, LAMMPS data files, snapshots, the log
# and the field files (docs/annulus_edmd.rst).
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)

add_library(annulus_edmd_app STATIC
  data_file.cpp
  lammps_input.cpp
  placement.cpp
  program.cpp
  run.cpp
  run_log.cpp
  scene.cpp
  snapshot_file.cpp)
target_include_directories(annulus_edmd_app PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(annulus_edmd_app PUBLIC annulus_edmd annulus_core yaml-cpp CLI11::CLI11)

add_executable(annulus-edmd main.cpp)
target_link_libraries(annulus-edmd PRIVATE annulus_edmd_app)
set_target_properties(annulus-edmd PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")

add_executable(test_edmd_app
  tests/test_bad_input.cpp
  tests/test_files.cpp
  tests/test_interrupts.cpp
  tests/test_lammps_input.cpp
  tests/test_outputs.cpp
  tests/test_placement.cpp
  tests/test_runs.cpp
  tests/test_scene.cpp
  tests/test_stress.cpp)
target_link_libraries(test_edmd_app PRIVATE annulus_edmd_app GTest::gtest_main)
target_compile_definitions(test_edmd_app PRIVATE
  ANNULUS_EDMD_SCENES="${CMAKE_CURRENT_SOURCE_DIR}/../scenes"
  ANNULUS_EDMD_EXECUTABLE="$<TARGET_FILE:annulus-edmd>"
  ANNULUS_EDMD_TEST_OUTPUT="${CMAKE_CURRENT_BINARY_DIR}/test-output"
  LAMMPS_EXECUTABLE="${LAMMPS_EXECUTABLE}")
add_dependencies(test_edmd_app annulus-edmd)
gtest_discover_tests(test_edmd_app DISCOVERY_TIMEOUT 60)
