# USER-ANNULUS: a LAMMPS plugin package for vibrated annular granular beds.
#
# tools/setup.sh builds LAMMPS 4 Feb 2025 from Debian's source package (cached
# under ~/.cache/user-annulus) and configures with it. By hand: point it at a
# LAMMPS build with -D LAMMPS_BINARY_DIR=... (and -D LAMMPS_SOURCE_DIR=...), or
# at an installed LAMMPS (cmake/AnnulusLammps.cmake).
cmake_minimum_required(VERSION 3.16)
project(USER-ANNULUS VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
add_compile_options(-Wall -Wextra)

set(LAMMPS_BINARY_DIR "" CACHE PATH
  "LAMMPS build directory holding liblammps.so; empty: an installed LAMMPS (find_package)")
set(LAMMPS_SOURCE_DIR "" CACHE PATH
  "LAMMPS source tree (holding src/); empty with LAMMPS_BINARY_DIR: the one that build was made from")
option(ANNULUS_BUILD_TESTS "Build the test programs" ON)
option(ANNULUS_WERROR "Turn the compiler's warnings on the project's code into errors (CI)" OFF)
option(ANNULUS_SANITIZE
  "Build with AddressSanitizer and UndefinedBehaviorSanitizer; only the LAMMPS-free programs can run so"
  OFF)
if(ANNULUS_WERROR)
  add_compile_options(-Werror)
endif()
if(ANNULUS_SANITIZE)
  # Stop at the first undefined behaviour instead of printing and going on.
  set(sanitize_flags -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_compile_options(${sanitize_flags})
  add_link_options(${sanitize_flags})
endif()

# --- LAMMPS ---------------------------------------------------------------------
include(cmake/AnnulusLammps.cmake)

# --- the package ------------------------------------------------------------------
include(GNUInstallDirs)
add_subdirectory(src/USER-ANNULUS)
# annulus-rolls (tools/rolls): the roll analysis of written field files,
# installed beside annulus-edmd.
add_subdirectory(tools/rolls)
install(TARGETS annulus-rolls RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
# annulus-edmd, the reference event-driven hard-sphere engine (kept under
# tests/edmd, where its physics tests are), built with or without the tests.
add_subdirectory(tests/edmd)

# A launcher of the LAMMPS executable that auto-loads the plugin, for the
# build tree and, installed beside annulus-edmd, for the installed plugin
# (found from the launcher's own directory, wherever the prefix).
set(annulus_plugin_dir "${CMAKE_BINARY_DIR}/plugin")
configure_file(tools/lmp-annulus.in "${CMAKE_BINARY_DIR}/lmp-annulus" @ONLY
  FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE
  WORLD_READ WORLD_EXECUTE)
set(annulus_plugin_dir "$(dirname \"$0\")/../${CMAKE_INSTALL_LIBDIR}/user-annulus/plugin")
configure_file(tools/lmp-annulus.in "${CMAKE_BINARY_DIR}/install/lmp-annulus" @ONLY)
install(PROGRAMS "${CMAKE_BINARY_DIR}/install/lmp-annulus" DESTINATION "${CMAKE_INSTALL_BINDIR}")

if(ANNULUS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
add_subdirectory(bench)
