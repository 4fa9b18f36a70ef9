# annulus-edmd, the reference event-driven hard-sphere engine: the engine
# library (engine/) and the command-line program with its input and output
# (app/). Built with or without the tests; their tests are under engine/tests
# and app/tests, added by tests/CMakeLists.txt.
if(ANNULUS_BUILD_TESTS)
  # This directory is added before the top level enables testing: enabled
  # here, its (empty) test lists are written, replacing those of a build
  # directory configured when the tests were defined here.
  enable_testing()
endif()
add_subdirectory(engine)
add_subdirectory(app)
