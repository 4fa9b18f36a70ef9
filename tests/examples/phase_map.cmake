# Smoke test of tools/annulus-phase-map (examples/phase-map): a 2 x 2 grid of
# short four-layer runs, two at once, killed after its first point and
# resumed; the table, the figure, two clear classes and the bad options.
add_test(NAME phase_map_smoke
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/test_phase_map.py
          ${PROJECT_SOURCE_DIR}/tools/annulus-phase-map ${CMAKE_BINARY_DIR}
          ${PROJECT_SOURCE_DIR}/examples/scenes/phase_map_four_layers.yaml
          ${CMAKE_CURRENT_BINARY_DIR}/phase-map-smoke)
set_tests_properties(phase_map_smoke PROPERTIES TIMEOUT 300)
