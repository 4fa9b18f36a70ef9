# Benchmark programs (never run by the tests). The engine's needs the
# engine tests' reference scenes, defined with the tests.
add_subdirectory(edmd)
