# Where LAMMPS comes from, in this order:
#  1. LAMMPS_BINARY_DIR: a LAMMPS CMake build directory (tools/setup.sh passes
#     the one tools/lammps-bootstrap.sh builds and caches);
#  2. an installed LAMMPS, found by find_package(LAMMPS CONFIG) (its
#     LAMMPSConfig.cmake, e.g. with -D LAMMPS_DIR=<prefix>/lib/cmake/LAMMPS or
#     CMAKE_PREFIX_PATH), with LAMMPS_SOURCE_DIR for the headers it does not
#     install;
#  3. none: an error saying how to get one. A plain configure never fetches or
#     builds LAMMPS.
# Defines the target lammps_shared (the library with its headers and those of
# its GRANULAR package), lammps_source (the source tree) and LAMMPS_EXECUTABLE.
set(lammps_how_to
  "Run tools/setup.sh (it builds LAMMPS 4 Feb 2025 once with tools/lammps-bootstrap.sh, cached in ~/.cache/user-annulus, and configures with it), or give -D LAMMPS_BINARY_DIR=<a LAMMPS CMake build directory>, or an installed LAMMPS with -D LAMMPS_DIR=<prefix>/lib/cmake/LAMMPS and -D LAMMPS_SOURCE_DIR=<the source tree it was built from>.")
# The plugin uses LAMMPS headers that an installed LAMMPS does not ship.
set(lammps_private_headers
  src/GRANULAR/granular_model.h src/GRANULAR/gran_sub_mod.h src/GRANULAR/gran_sub_mod_normal.h
  src/GRANULAR/gran_sub_mod_damping.h src/GRANULAR/pair_granular.h src/lammpsplugin.h
  src/math_extra.h src/respa.h src/version.h)

find_package(MPI REQUIRED COMPONENTS CXX)
set(lammps_source "${LAMMPS_SOURCE_DIR}")

if(LAMMPS_BINARY_DIR)
  set(lammps_build "${LAMMPS_BINARY_DIR}")
  if(NOT EXISTS "${lammps_build}/CMakeCache.txt")
    message(FATAL_ERROR "LAMMPS_BINARY_DIR=${lammps_build} is not a LAMMPS CMake build directory")
  endif()
  load_cache("${lammps_build}" READ_WITH_PREFIX LMP_
    LAMMPS_SIZES lammps_SOURCE_DIR PKG_GRANULAR PKG_PLUGIN BUILD_MPI BUILD_SHARED_LIBS)
  if(NOT lammps_source)
    get_filename_component(lammps_source "${LMP_lammps_SOURCE_DIR}/.." ABSOLUTE)
  endif()
  foreach(required PKG_GRANULAR PKG_PLUGIN BUILD_SHARED_LIBS BUILD_MPI)
    if(NOT LMP_${required})
      message(FATAL_ERROR "The LAMMPS build in ${lammps_build} needs ${required}=on")
    endif()
  endforeach()
  find_library(LAMMPS_LIBRARY NAMES lammps PATHS "${lammps_build}" NO_DEFAULT_PATH REQUIRED)
  find_program(LAMMPS_EXECUTABLE NAMES lmp PATHS "${lammps_build}" NO_DEFAULT_PATH REQUIRED)
  string(TOUPPER "${LMP_LAMMPS_SIZES}" lammps_sizes)
  message(STATUS "LAMMPS build: ${lammps_build} (LAMMPS_${lammps_sizes})")
  add_library(lammps_shared SHARED IMPORTED)
  set_target_properties(lammps_shared PROPERTIES
    IMPORTED_LOCATION "${LAMMPS_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${lammps_source}/src;${lammps_source}/src/GRANULAR"
    INTERFACE_COMPILE_DEFINITIONS "LAMMPS_${lammps_sizes}"
    INTERFACE_LINK_LIBRARIES MPI::MPI_CXX)
else()
  find_package(LAMMPS CONFIG QUIET)
  if(NOT LAMMPS_FOUND)
    message(FATAL_ERROR "No LAMMPS found: LAMMPS_BINARY_DIR is not set and find_package(LAMMPS CONFIG) "
      "found no installed LAMMPSConfig.cmake. ${lammps_how_to}")
  endif()
  if(NOT TARGET LAMMPS::lmp)
    message(FATAL_ERROR "The installed LAMMPS in ${LAMMPS_DIR} has no LAMMPS::lmp executable "
      "(a shared-library build, BUILD_SHARED_LIBS=on, installs both). ${lammps_how_to}")
  endif()
  if(NOT lammps_source)
    string(REPLACE ";" ", " lammps_private_headers "${lammps_private_headers}")
    message(FATAL_ERROR "The installed LAMMPS ${LAMMPS_VERSION} (${LAMMPS_DIR}) ships only LAMMPS's "
      "public headers; the plugin also needs headers of LAMMPS's core and of its GRANULAR package "
      "that are not installed (${lammps_private_headers}): give -D LAMMPS_SOURCE_DIR=<the LAMMPS "
      "source tree it was built from, holding src/>.")
  endif()
  foreach(header IN LISTS lammps_private_headers)
    if(NOT EXISTS "${lammps_source}/${header}")
      message(FATAL_ERROR "LAMMPS_SOURCE_DIR=${lammps_source} has no ${header}: it must be the "
        "LAMMPS source tree (holding src/ with the GRANULAR package) of the installed LAMMPS.")
    endif()
  endforeach()
  # The headers must be those of the installed library's version; LAMMPS
  # numbers its versions YYYYMMDD from the date in version.h.
  file(STRINGS "${lammps_source}/src/version.h" version_line REGEX "define LAMMPS_VERSION ")
  string(REGEX REPLACE ".*\"([0-9]+) ([A-Za-z]+) ([0-9]+)\".*" "\\1;\\2;\\3" version_parts "${version_line}")
  list(GET version_parts 0 day)
  list(GET version_parts 1 month_name)
  list(GET version_parts 2 year)
  set(months x Jan Feb Mar Apr May Jun Jul Aug Sep Oct Nov Dec)
  list(FIND months "${month_name}" month)
  math(EXPR source_version "${year} * 10000 + ${month} * 100 + ${day}")
  if(NOT source_version EQUAL LAMMPS_VERSION)
    message(FATAL_ERROR "LAMMPS_SOURCE_DIR=${lammps_source} is LAMMPS ${source_version}, but the "
      "installed LAMMPS (${LAMMPS_DIR}) is ${LAMMPS_VERSION}: the plugin must be compiled against "
      "the headers of the LAMMPS it is loaded into.")
  endif()
  get_target_property(LAMMPS_EXECUTABLE LAMMPS::lmp LOCATION)
  message(STATUS "LAMMPS installed: ${LAMMPS_DIR} (${LAMMPS_VERSION})")
  message(STATUS "  The plugin needs it built with PKG_GRANULAR=on, PKG_PLUGIN=on, BUILD_MPI=on "
    "(a missing GRANULAR package fails the plugin's link)")
  add_library(lammps_shared INTERFACE)
  target_link_libraries(lammps_shared INTERFACE LAMMPS::lammps MPI::MPI_CXX)
  target_include_directories(lammps_shared INTERFACE
    "${lammps_source}/src" "${lammps_source}/src/GRANULAR")
endif()
message(STATUS "LAMMPS source: ${lammps_source}")
message(STATUS "LAMMPS executable: ${LAMMPS_EXECUTABLE}")
