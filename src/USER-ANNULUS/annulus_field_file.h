// The text files of time-averaged annulus fields, written alike by fix
// annulus/ave and the reference engine (docs/fix_annulus_ave.rst).
//   <file>        one row per (r, z) bin
//   <file>.z      eta(z) over the cross-section
//   <file>.r      radial temperature profiles over a height band
//   <file>.modes  azimuthal modes of the density (when sectors were binned)
// Every file starts with '#' lines: the source, the grid, the units, the
// number of samples and blocks, the roll classification, and the names of
// the columns.
#ifndef ANNULUS_FIELD_FILE_H
#define ANNULUS_FIELD_FILE_H

#include "annulus_fields.h"
#include "annulus_rolls.h"

#include <limits>
#include <string>
#include <vector>

namespace annulus {

struct FieldFileSettings {
  std::string source;                     // e.g. "LAMMPS fix annulus/ave" or "annulus-edmd"
  double time = 0.0;                      // simulation time of the writing
  bool reduced = false;                   // lengths / sigma, velocities / sqrt(g sigma), ...
  double diameter = 1.0;                  // sigma, for the reduced units
  double mass = 1.0;                      // m, for the reduced units
  double gravity = 1.0;                   // g, for the reduced units
  double band_lo = 0.0, band_hi = 0.0;    // height band of the radial profiles (box units)
  bool overlap_weighting = false;
  int samples_per_block = 1;
  double min_weight = 10.0;     // reliability threshold (grains over the window)
  double significance = 5.0;    // of the roll classifier
  // Rows whose centre lies below this height (box units) do not enter the
  // roll classification: the layer the moving base sweeps and the grains
  // touching it, whose flux the base drives directly (its highest position
  // plus one grain diameter). -inf: every row.
  double roll_z_min = -std::numeric_limits<double>::infinity();
  // Eq. (5): with inner-wall restitution e_iw the outer one of equal
  // dissipation; reported when inner_restitution > 0.
  double inner_restitution = 0.0, outer_restitution = 0.0;
  double inner_radius = 0.0, outer_radius = 0.0;
};

// The analysis written to the files, computed once from the accumulator.
struct FieldAnalysis {
  std::vector<BinStatistics> bins;
  StreamFunction psi;
  RollClassification rolls;
  std::vector<BinField> eta_profile;
  std::vector<BinField> temperature_profiles[4];    // T2_x, T2_z, Tf_x, Tf_z over the band
  std::vector<double> mode_amplitudes;              // m = 0..ntheta/2, empty without sectors
  // The amplitude of each mode for grains placed at random (0 for m = 0):
  // for every sample's grains independent (the total count over the window)
  // and for one sample's grains (the floor when the samples are correlated).
  std::vector<double> mode_floor_independent, mode_floor_one_sample;
};

FieldAnalysis analyse_fields(const FieldAccumulator &acc, const FieldFileSettings &settings,
                             const std::vector<double> &sector_counts);

// Writes the files; throws std::runtime_error naming the file when it cannot.
// Each file is written to a temporary name and renamed, so that a reader
// never sees half a file and a failed write leaves the previous one intact.
void write_field_files(const std::string &path, const FieldAccumulator &acc,
                       const FieldAnalysis &analysis, const FieldFileSettings &settings);

}    // namespace annulus

#endif
