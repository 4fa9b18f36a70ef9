# LAMMPS-free physics shared by the styles, the reference engine and the tests.
find_library(FFTW3_LIBRARY NAMES fftw3 REQUIRED)
find_path(FFTW3_INCLUDE_DIR NAMES fftw3.h REQUIRED)
add_library(annulus_core STATIC
  annulus_binning.cpp
  annulus_contact_step.cpp
  annulus_drive.cpp
  annulus_field_file.cpp
  annulus_fields.cpp
  annulus_modes.cpp
  annulus_output_file.cpp
  annulus_restart_layout.cpp
  annulus_rolls.cpp
  annulus_stability.cpp
  annulus_study.cpp
  contact_maps.cpp)
target_include_directories(annulus_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_include_directories(annulus_core PRIVATE "${FFTW3_INCLUDE_DIR}")
target_link_libraries(annulus_core PUBLIC "${FFTW3_LIBRARY}")

# The plugin: one shared object registering every style of the package.
add_library(annulusplugin MODULE
  annulus_args.cpp
  annulus_plugin.cpp
  compute_annulus_bin.cpp
  fix_annulus_ave.cpp
  fix_annulus_ave_files.cpp
  fix_annulus_boundary.cpp
  fix_annulus_boundary_contact.cpp
  fix_annulus_boundary_restart.cpp
  fix_annulus_contact_model.cpp
  fix_annulus_base.cpp
  fix_annulus_base_audit.cpp
  fix_annulus_wall.cpp)
target_link_libraries(annulusplugin PRIVATE annulus_core lammps_shared)
# Every symbol must resolve at link time, not at plugin load.
target_link_options(annulusplugin PRIVATE -Wl,--no-undefined)
set_target_properties(annulusplugin PROPERTIES
  PREFIX "" SUFFIX ".so"
  LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/plugin")
include(GNUInstallDirs)
install(TARGETS annulusplugin LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}/user-annulus/plugin")
