# LAMMPS-free physics shared by the styles, the reference engine and the tests.
add_library(annulus_core STATIC
  annulus_drive.cpp
  contact_maps.cpp)
target_include_directories(annulus_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")

# The plugin: one shared object registering every style of the package.
add_library(annulusplugin MODULE
  annulus_plugin.cpp
  fix_annulus_boundary.cpp
  fix_annulus_base.cpp
  fix_annulus_wall.cpp)
target_link_libraries(annulusplugin PRIVATE annulus_core lammps_shared)
set_target_properties(annulusplugin PROPERTIES
  PREFIX "" SUFFIX ".so"
  LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/plugin")
