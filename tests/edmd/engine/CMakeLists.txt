# The reference event-driven hard-sphere engine (edmd_engine.h), in parts that
# share a private header (edmd_engine_impl.h).
add_library(annulus_edmd STATIC
  edmd_engine.cpp
  edmd_engine_boundaries.cpp
  edmd_engine_cells.cpp
  edmd_engine_events.cpp
  edmd_engine_guards.cpp
  edmd_engine_state.cpp)
target_include_directories(annulus_edmd PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(annulus_edmd PUBLIC annulus_core)
