# annulus-rolls: the package's roll analysis redone on written field files
# (docs/annulus_rolls.rst). Needs only the LAMMPS-free core.
find_package(CLI11 REQUIRED)
add_executable(annulus-rolls annulus_rolls_main.cpp)
target_link_libraries(annulus-rolls PRIVATE annulus_core CLI11::CLI11)
set_target_properties(annulus-rolls PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")
