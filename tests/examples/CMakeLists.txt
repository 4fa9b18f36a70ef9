# Smoke versions of the examples: each example's input, shortened, run and
# checked by a Python driver.
include(${CMAKE_CURRENT_SOURCE_DIR}/phase_map.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/examples.cmake OPTIONAL)
