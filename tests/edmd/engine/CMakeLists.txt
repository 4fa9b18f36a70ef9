# The reference event-driven hard-sphere engine and its physics tests.
add_library(annulus_edmd STATIC edmd_engine.cpp edmd_placement.cpp)
target_include_directories(annulus_edmd PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(annulus_edmd PUBLIC annulus_core)

add_executable(test_edmd_engine
  tests/test_boundaries.cpp
  tests/test_bulk.cpp
  tests/test_scenes.cpp
  tests/test_single_grain.cpp
  tests/test_stress.cpp)
target_link_libraries(test_edmd_engine PRIVATE annulus_edmd GTest::gtest_main)
gtest_discover_tests(test_edmd_engine DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
