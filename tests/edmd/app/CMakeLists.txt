# annulus-edmd, the command-line program of the reference event-driven
# engine: scene files, initial states, LAMMPS data files, snapshots, the log
# and the field files (docs/annulus_edmd.rst).
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)

add_library(annulus_edmd_app STATIC
  data_file.cpp
  lammps_input.cpp
  placement.cpp
  program.cpp
  run.cpp
  run_log.cpp
  scene.cpp
  snapshot_file.cpp
  tracer_file.cpp)
target_include_directories(annulus_edmd_app PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(annulus_edmd_app PUBLIC annulus_edmd annulus_core yaml-cpp CLI11::CLI11)

add_executable(annulus-edmd main.cpp)
target_link_libraries(annulus-edmd PRIVATE annulus_edmd_app)
set_target_properties(annulus-edmd PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")
include(GNUInstallDirs)
install(TARGETS annulus-edmd RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
