# The reference event-driven hard-sphere engine: the engine library and its
# physics tests (engine/), and the command-line program with its scene files
# and input/output (app/).
add_subdirectory(engine)
add_subdirectory(app)

# The soft-sphere against hard-sphere cross-check (tools/annulus-crosscheck),
# short, on the monolayer scene.
add_test(NAME crosscheck_monolayer
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/../crosscheck/test_crosscheck.py
          ${PROJECT_SOURCE_DIR}/tools/annulus-crosscheck ${CMAKE_BINARY_DIR}
          ${CMAKE_CURRENT_SOURCE_DIR}/scenes/monolayer.yaml
          ${CMAKE_CURRENT_BINARY_DIR}/crosscheck-monolayer)
set_tests_properties(crosscheck_monolayer PROPERTIES TIMEOUT 600)
