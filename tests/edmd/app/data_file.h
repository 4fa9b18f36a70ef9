// LAMMPS data files (atom_style sphere) of the grains, so that a soft-sphere
// LAMMPS run and the hard-sphere engine can start from the same state.
//   Atoms # sphere:  id type diameter density x y z
//   Velocities:      id vx vy vz wx wy wz   (no rotation: w = 0)
// Values are written with 17 significant digits, so a file read back gives
// the written state exactly.
#ifndef ANNULUS_EDMD_APP_DATA_FILE_H
#define ANNULUS_EDMD_APP_DATA_FILE_H

#include "edmd_engine.h"

#include <string>
#include <vector>

namespace annulus::edmd::app {

struct DataFileGrains {
  std::vector<ParticleState> particles;    // in order of atom ID
  std::vector<double> diameters, densities;
  double box_lo[3] = {0.0, 0.0, 0.0}, box_hi[3] = {0.0, 0.0, 0.0};
};

// The state at `time` (particles at that time). The box encloses the
// annulus (x, y within R_o + sigma; z from sigma below the lowest base
// position to 50 sigma above the highest grain or the lid), or is the
// periodic box itself. Throws std::runtime_error naming the file.
void write_data_file(const std::string &path, const EngineConfig &config,
                     const std::vector<ParticleState> &particles, double time);

// Reads atom_style sphere Atoms (optional image flags) and an optional
// Velocities section; other sections are refused. Throws InputError
// "<file>:<line>: ..." on anything malformed.
DataFileGrains read_data_file(const std::string &path);

}    // namespace annulus::edmd::app

#endif
