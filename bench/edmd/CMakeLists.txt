# Throughput of the reference event-driven engine (README.md here).
if(TARGET annulus_edmd)
  add_executable(edmd_bench edmd_bench.cpp)
  target_link_libraries(edmd_bench PRIVATE annulus_edmd)
endif()
