# Benchmark programs (never run by the tests). The engine's needs the
# engine library, defined with the tests.
add_subdirectory(edmd)
