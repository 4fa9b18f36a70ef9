// Snapshot files: the engine's whole state (Snapshot) as text with every
// double in C99 hexadecimal notation, so that a restart continues bitwise.
//   annulus-edmd snapshot 1
//   time <t>
//   tallies <8 counts> <7 energies>      (in the order of struct Tallies)
//   max_overlap <largest overlap seen, sigma>
//   particles <N>
//   <x y z vx vy vz t_local t_last_collision collisions>   N lines
#ifndef ANNULUS_EDMD_APP_SNAPSHOT_FILE_H
#define ANNULUS_EDMD_APP_SNAPSHOT_FILE_H

#include "edmd_engine.h"

#include <string>

namespace annulus::edmd::app {

// Throws std::runtime_error naming the file when it cannot be written.
void write_snapshot(const std::string &path, const Snapshot &snapshot);
// Throws InputError "<file>:<line>: ..." on a malformed or truncated file.
Snapshot read_snapshot(const std::string &path);

}    // namespace annulus::edmd::app

#endif
