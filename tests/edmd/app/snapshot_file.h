// Snapshot files: the engine's whole state (Snapshot) as text with every
// double in C99 hexadecimal notation, so that a restart continues bitwise,
// with the grains it belongs to and the averaging window of the fields.
// Format 4 (docs/annulus_edmd.rst, "Snapshot"):
//   annulus-edmd snapshot 4
//   grains <annulus|box> <diameter> <mass>
//   time <t>
//   tallies <counts> <energies>          (snapshot_file.cpp, for_each_tally)
//   max_overlap <largest overlap seen, sigma>
//   particles <N>
//   <x y z vx vy vz t_local t_last_collision collisions wx wy wz>   N lines
//   [fields <signature>                  the averaging window, when sampled
//    window <samples> <samples_in_block> <values per block> <blocks> <sectors>
//    window_tallies <counts> <energies>  the tallies at the window's start
//    current <values>                    the sums of the block being filled
//    block <values>                      one line per complete block
//    sectors <values>]                   when there are sectors
//   end
// Format 3 files (no spins, tallies without the rough-contact counts),
// format 2 files (tallies without the impact statistics, no window_tallies)
// and format 1 files (no grains line, no fields, no end line) are still read.
#ifndef ANNULUS_EDMD_APP_SNAPSHOT_FILE_H
#define ANNULUS_EDMD_APP_SNAPSHOT_FILE_H

#include "edmd_engine.h"

#include <optional>
#include <string>
#include <vector>

namespace annulus::edmd::app {

// The time averages of the fields accumulated so far: the complete blocks'
// sums and those of the block being filled (FieldAccumulator's layout,
// nbins * SampleSums::kPerBin values each), and the sector counts.
struct FieldWindowState {
  // The settings the window depends on (grid, weighting, block, sample
  // times), as one line: a window continues only under equal settings.
  std::string signature;
  long long samples = 0;
  int samples_in_block = 0;
  std::vector<double> current_block;
  std::vector<std::vector<double>> blocks;
  std::vector<double> sector_counts;
  Tallies start_tallies;    // the engine's at the window's start
};

struct SnapshotFile {
  Snapshot state;
  // The grains of the scene that wrote it (format 2): a restart refuses
  // another diameter, mass or domain.
  bool has_grains = false;
  Domain domain = Domain::Annulus;
  double diameter = 0.0, mass = 0.0;
  std::optional<FieldWindowState> fields;
};

// Written whole (annulus::OutputFile: a unique temporary renamed over the
// file, a device written in place). Throws std::runtime_error with the
// system's reason when it cannot be written.
void write_snapshot(const std::string &path, const SnapshotFile &file);

// Throws InputError "<file>:<line>: ... (got '<value>')" on a malformed or
// truncated file, a value that is not finite where it must be, a local clock
// or a last collision after the snapshot time, or a particle count above
// kMaxSnapshotParticles. Memory grows with the file read, not with the
// counts it announces.
SnapshotFile read_snapshot_file(const std::string &path);
// The engine's state only.
Snapshot read_snapshot(const std::string &path);

constexpr std::uint64_t kMaxSnapshotParticles = 100000000;    // grains.count's limit

}    // namespace annulus::edmd::app

#endif
