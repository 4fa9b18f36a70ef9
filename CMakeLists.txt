# USER-ANNULUS: a LAMMPS plugin package for vibrated annular granular beds.
#
# Configure with no options to bootstrap LAMMPS 4 Feb 2025 from Debian's source
# package (cached under ~/.cache/user-annulus), or point it at an existing
# LAMMPS build with -D LAMMPS_BINARY_DIR=... (and -D LAMMPS_SOURCE_DIR=...).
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
  "LAMMPS build directory holding liblammps.so; empty: bootstrap Debian's LAMMPS")
set(LAMMPS_SOURCE_DIR "" CACHE PATH
  "LAMMPS source tree (holding src/); empty: the one the LAMMPS build was made from")
set(ANNULUS_LAMMPS_RELEASE "trixie" CACHE STRING
  "Debian release whose LAMMPS the bootstrap builds: trixie (4 Feb 2025) or sid (newest)")
option(ANNULUS_BUILD_TESTS "Build the test programs" ON)

# --- LAMMPS ---------------------------------------------------------------------
set(lammps_build "${LAMMPS_BINARY_DIR}")
set(lammps_source "${LAMMPS_SOURCE_DIR}")
if(NOT lammps_build)
  message(STATUS "Bootstrapping LAMMPS (${ANNULUS_LAMMPS_RELEASE}); a first build takes minutes")
  execute_process(
    COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/tools/lammps-bootstrap.sh" "${ANNULUS_LAMMPS_RELEASE}"
    OUTPUT_VARIABLE lammps_cache OUTPUT_STRIP_TRAILING_WHITESPACE
    RESULT_VARIABLE bootstrap_result)
  if(NOT bootstrap_result EQUAL 0)
    message(FATAL_ERROR "LAMMPS bootstrap failed (see the messages above)")
  endif()
  set(lammps_build "${lammps_cache}/build")
  set(lammps_source "${lammps_cache}/source")
endif()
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
message(STATUS "LAMMPS source: ${lammps_source}")

find_package(MPI REQUIRED COMPONENTS CXX)
add_library(lammps_shared SHARED IMPORTED)
set_target_properties(lammps_shared PROPERTIES
  IMPORTED_LOCATION "${LAMMPS_LIBRARY}"
  INTERFACE_INCLUDE_DIRECTORIES "${lammps_source}/src;${lammps_source}/src/GRANULAR"
  INTERFACE_COMPILE_DEFINITIONS "LAMMPS_${lammps_sizes}"
  INTERFACE_LINK_LIBRARIES MPI::MPI_CXX)

# --- the package ------------------------------------------------------------------
add_subdirectory(src/USER-ANNULUS)
# tools/annulus-rolls: the roll analysis of written field files.
add_subdirectory(tools/rolls)

# A launcher of the LAMMPS executable that auto-loads the plugin.
configure_file(tools/lmp-annulus.in "${CMAKE_BINARY_DIR}/lmp-annulus" @ONLY
  FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE
  WORLD_READ WORLD_EXECUTE)

if(ANNULUS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
add_subdirectory(bench)
