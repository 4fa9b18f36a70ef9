// The text files of time-averaged annulus fields, written alike by fix
// annulus/ave and the reference engine, and read back for a new roll
// analysis by annulus-rolls, built from tools/rolls (docs/annulus_rolls.rst,
// docs/fix_annulus_ave.rst).
//   <file>         one row per (r, z) bin
//   <file>.z       profiles against height: eta(z), the rows' net flux and
//                  the walls' down-flux
//   <file>.r       radial temperature profiles over a height band
//   <file>.modes   azimuthal modes of the density (when sectors were binned)
//   <file>.rolls   the roll series: one row per complete block
//   <file>.blocks  each complete block's count and j_z of every bin: what a
//                  new roll analysis needs
// Every file starts with the same '#' lines: the source, the grid, the units,
// the number of samples and blocks, the roll analysis (class, order
// parameter, criterion, walls, every cell), then its own lines and the names
// of its columns.
#ifndef ANNULUS_FIELD_FILE_H
#define ANNULUS_FIELD_FILE_H

#include "annulus_fields.h"
#include "annulus_rolls.h"

#include <limits>
#include <string>
#include <vector>

namespace annulus {

constexpr int kFieldFileFormat = 2;

// The collisions of one kind over the averaging window, as the hard-sphere
// engine counts them (docs/annulus_edmd.rst, "Per-boundary diagnostics"):
// written to the header as '# contacts NAME: ...'.
struct ContactSummary {
  std::string name;           // grains, base, inner, outer or lid
  double configured = 0.0;    // the restitution the scene sets
  unsigned long long collisions = 0;
  double tc_elastic_share = 0.0;    // of the impacts made elastic by the TC model
  double graze_share = 0.0;         // of the collisions whose rebound a speed floor set
  double dissipated = 0.0;          // energy lost (box units)
  double energy_weighted = 0.0, collision_weighted = 0.0;    // effective restitutions
};

// The line (without '# ') that gives c in the field files' headers and the
// engine's log; energy_scale converts the dissipated energy to the file's
// unit (that of the temperatures).
std::string contact_line(const ContactSummary &c, double energy_scale = 1.0);

struct FieldFileSettings {
  std::string source;                     // e.g. "LAMMPS fix annulus/ave" or "annulus-edmd"
  double time = 0.0;                      // simulation time of the writing
  bool reduced = false;                   // lengths / sigma, velocities / sqrt(g sigma), ...
  double diameter = 1.0;                  // sigma, for the reduced units and the wall band
  double mass = 1.0;                      // m, for the reduced units
  double gravity = 1.0;                   // g, for the reduced units
  double band_lo = 0.0, band_hi = 0.0;    // height band of the radial profiles (box units)
  bool overlap_weighting = false;
  int samples_per_block = 1;
  double min_weight = 10.0;    // reliability threshold (grains over the window)
  RollCriterion criterion;
  // Rows whose centre lies below this height (box units) do not enter the
  // roll analysis: the layer the moving base sweeps and the grains touching
  // it, whose flux the base drives directly (its highest position plus one
  // grain diameter). -inf: every row.
  double roll_z_min = -std::numeric_limits<double>::infinity();
  // Time of the start of the averaging window and the duration of a block
  // (time units), for the roll series; block_duration 0 when unknown.
  double window_start = 0.0, block_duration = 0.0;
  // Eq. (5): with inner-wall restitution e_iw the outer one of equal
  // dissipation; reported when inner_restitution > 0.
  double inner_restitution = 0.0, outer_restitution = 0.0;
  double inner_radius = 0.0, outer_radius = 0.0;
  std::vector<ContactSummary> contacts;    // empty: no such lines
};

// The analysis written to the files, computed once from the accumulator.
struct FieldAnalysis {
  std::vector<BinStatistics> bins;
  RollAnalysis rolls;    // with the stream function
  std::vector<BinField> eta_profile;
  std::vector<BinField> temperature_profiles[4];    // T2_x, T2_z, Tf_x, Tf_z over the band
  std::vector<double> mode_amplitudes;              // m = 0..ntheta/2, empty without sectors
  // The amplitude of each mode for grains placed at random (0 for m = 0):
  // for every sample's grains independent (the total count over the window)
  // and for one sample's grains (the floor when the samples are correlated).
  std::vector<double> mode_floor_independent, mode_floor_one_sample;
};

// Throws std::invalid_argument when the roll criterion does not suit the
// grid (see analyse_rolls).
FieldAnalysis analyse_fields(const FieldAccumulator &acc, const FieldFileSettings &settings,
                             const std::vector<double> &sector_counts);

// Writes the files; throws std::runtime_error naming the file when it cannot.
// Each file is written whole (annulus_output_file.h: a unique temporary
// renamed over it), so that a reader never sees half a file, and every file
// of the set is complete in its temporary before any is renamed: a failed
// writing (a full disk, a vanished directory) leaves the previous set intact
// and whole. When FILE is a device or a FIFO, every file of the set is
// written into it in turn, in one opening. Every file's header has the same
// '# time:' and '# samples:' lines: a reader can tell files of one writing
// (read_field_window() refuses a FILE.blocks of another).
void write_field_files(const std::string &path, const FieldAccumulator &acc,
                       const FieldAnalysis &analysis, const FieldFileSettings &settings);

// The files of the set of FILE (FILE.modes with `modes`): FILE and its
// companions, or FILE alone when it is a device or a FIFO.
std::vector<std::string> field_file_paths(const std::string &path, bool modes);

// Why the set of FILE could not be written (output_problem() of each of its
// files, the first problem found, naming the file when it is a companion),
// or "".
std::string field_files_problem(const std::string &path, bool modes);

// The outcome of write_field_files_to_first().
struct FieldFilesWritten {
  int index = -1;                       // the path written, -1 when none could be
  std::vector<std::string> failures;    // why each path before it (or every one) failed
};

// Where a set goes: FILE, then the fallbacks of a writing that fails,
// fallback_name in the working directory and in the system's temporary
// directory ($TMPDIR, else /tmp), each once and none the same as FILE.
std::vector<std::string> field_file_destinations(const std::string &path,
                                                 const std::string &fallback_name);

// Writes the whole set to the first of `paths` that takes it (a fallback when
// FILE cannot be written): never half a set in one place.
FieldFilesWritten write_field_files_to_first(const std::vector<std::string> &paths,
                                             const FieldAccumulator &acc,
                                             const FieldAnalysis &analysis,
                                             const FieldFileSettings &settings);

// A window of a written field file set (FILE and FILE.blocks), in the files'
// units (reduced or box), ready for analyse_rolls().
struct FieldWindow {
  CylindricalGrid grid;       // in the file's length unit
  RollInput input;            // likewise (diameter 1 in reduced units)
  RollCriterion criterion;    // the one the file was written with
  std::string source;
  int blocks_in_file = 0;                 // complete blocks in FILE.blocks
  int first_block = 1, last_block = 0;    // the blocks used, 1-based, inclusive
  int samples_per_block = 1;
  double min_weight = 0.0;
  double block_duration = 0.0, window_start = 0.0;    // time units
  double length_unit = 1.0;                           // file length unit in box units (sigma, or 1)
  bool reduced = false;
  bool walls = false;    // e_iw, e_ow known
  double inner_restitution = 0.0, outer_restitution = 0.0, equal_dissipation = 0.0;
};

// Reads FILE and FILE.blocks. With first_block = 1 and last_block = 0 the
// window is the file's own (its j_z, counts and reliability, the partial last
// block included); otherwise the mean of blocks first..last of FILE.blocks,
// with the reliability of those blocks alone. Throws std::runtime_error
// ("PATH:LINE: what is wrong") on a missing or malformed file, a file of
// another format, blocks out of range, or a FILE.blocks from another writing
// than FILE (its '# time:' or '# samples:' line differs: a set mixed by a
// writer killed while renaming, or by two writers).
FieldWindow read_field_window(const std::string &path, int first_block = 1, int last_block = 0);

}    // namespace annulus

#endif
