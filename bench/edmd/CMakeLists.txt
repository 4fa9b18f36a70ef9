# Throughput of the reference event-driven engine (README.md here), on the
# reference scenes of its tests (tests/edmd/engine/tests/edmd_placement.h).
if(TARGET annulus_edmd_fixtures)
  add_executable(edmd_bench edmd_bench.cpp)
  target_link_libraries(edmd_bench PRIVATE annulus_edmd_fixtures)
endif()
