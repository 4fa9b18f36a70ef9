# Tests of annulus-edmd: its input and output, runs of the program, and the
# soft-sphere against hard-sphere cross-check.
add_executable(test_edmd_app
  test_bad_input.cpp
  test_files.cpp
  test_interrupts.cpp
  test_lammps_input.cpp
  test_outputs.cpp
  test_placement.cpp
  test_runs.cpp
  test_scene.cpp
  test_stress.cpp
  test_tracers.cpp)
target_link_libraries(test_edmd_app PRIVATE annulus_edmd_app GTest::gtest_main)
target_compile_definitions(test_edmd_app PRIVATE
  ANNULUS_EDMD_SCENES="${PROJECT_SOURCE_DIR}/examples/scenes"
  ANNULUS_EDMD_EXECUTABLE="$<TARGET_FILE:annulus-edmd>"
  ANNULUS_EDMD_TEST_OUTPUT="${CMAKE_CURRENT_BINARY_DIR}/test-output"
  LAMMPS_EXECUTABLE="${LAMMPS_EXECUTABLE}")
add_dependencies(test_edmd_app annulus-edmd)
gtest_discover_tests(test_edmd_app DISCOVERY_TIMEOUT 60)

# The soft-sphere against hard-sphere cross-check (tools/annulus-crosscheck),
# short, on the monolayer scene.
add_test(NAME crosscheck_monolayer
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/crosscheck/test_crosscheck.py
          ${PROJECT_SOURCE_DIR}/tools/annulus-crosscheck ${CMAKE_BINARY_DIR}
          ${PROJECT_SOURCE_DIR}/examples/scenes/monolayer.yaml
          ${CMAKE_CURRENT_BINARY_DIR}/crosscheck-monolayer)
set_tests_properties(crosscheck_monolayer PROPERTIES TIMEOUT 600)

# The same with rough grains and boundaries (docs/physics.rst section 8):
# mu = 0.1 everywhere, beta0 = e of each contact, the values the soft
# spheres' matched tangential model gives; the same bounds.
add_test(NAME crosscheck_monolayer_rough
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/crosscheck/test_crosscheck.py
          ${PROJECT_SOURCE_DIR}/tools/annulus-crosscheck ${CMAKE_BINARY_DIR}
          ${PROJECT_SOURCE_DIR}/examples/scenes/monolayer.yaml
          ${CMAKE_CURRENT_BINARY_DIR}/crosscheck-monolayer-rough
          --set "friction.grain={mu: 0.1, beta0: 0.91}" --set "friction.base={mu: 0.1, beta0: 0.91}"
          --set "friction.inner={mu: 0.1, beta0: 0.79}" --set "friction.outer={mu: 0.1, beta0: 0.79}")
set_tests_properties(crosscheck_monolayer_rough PROPERTIES TIMEOUT 600)
