# The engine's physics tests, and the reference scenes and initial states
# (edmd_placement.h) they share with the engine's benchmark (bench/edmd).
add_library(annulus_edmd_fixtures STATIC edmd_placement.cpp)
target_include_directories(annulus_edmd_fixtures PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(annulus_edmd_fixtures PUBLIC annulus_edmd)

add_executable(test_edmd_engine
  test_boundaries.cpp
  test_bulk.cpp
  test_contact_diagnostics.cpp
  test_scenes.cpp
  test_rough.cpp
  test_single_grain.cpp
  test_stress.cpp)
target_link_libraries(test_edmd_engine PRIVATE annulus_edmd_fixtures GTest::gtest_main)
target_include_directories(test_edmd_engine PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
gtest_discover_tests(test_edmd_engine DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
