// The restart record of a boundary fix and the conversion of the per-atom
// contact histories it describes, LAMMPS-free.
//
// Global record (doubles): -format, the number of surfaces, per surface the
// cumulative work and dissipation, then (formats 2 and 3) the layout of a
// surface's per-atom block: its size, the slot of the damping prefactor of
// the last step's contact, the number of sub-model types and per type the
// sub-model's name code, the size and the index of its history; then a
// fingerprint of the model and the geometry, and the derived fix's extras.
// Format 1 (written before the layout was stored) starts with the number of
// surfaces (>= 1) and holds no layout and no fingerprint. The name codes
// of format 2 are indices in a list of names frozen with that format, those
// of format 3 the fingerprint of the name: a sub-model added to LAMMPS needs
// no new code.
//
// Per-atom block: per surface the model's history, the damping prefactor
// and (formats 2 and 3) the force and torque of the last step, then
// (formats 2 and 3) the state the last step left.
#ifndef ANNULUS_RESTART_LAYOUT_H
#define ANNULUS_RESTART_LAYOUT_H

#include <array>
#include <string>
#include <vector>

namespace annulus {

// The format written.
constexpr int kRestartFormat = 3;

// FNV-1a of the text, kept to the 53 bits a double holds exactly.
double text_fingerprint(const std::string &text);

// One sub-model's history in a surface's per-atom block.
struct SubModelHistory {
  std::string name;    // "none" for an absent sub-model, "unknown" for a code not understood
  int size = 0;
  int index = 0;
};

// The layout of a surface's per-atom block.
struct HistoryLayout {
  int size_block = 0;
  int memory_slot = 0;                        // the damping prefactor of the last step's contact
  std::vector<SubModelHistory> sub_models;    // per sub-model type, in LAMMPS's order
};

struct RestartRecord {
  int format = kRestartFormat;
  std::vector<std::array<double, 2>> tallies;    // per surface: work, dissipated
  HistoryLayout layout;                          // formats 2 and 3
  double fingerprint = 0.0;                      // formats 2 and 3
  std::vector<double> extras;                    // the derived fix's
};

// The record, in the format written.
std::vector<double> write_restart_record(const RestartRecord &record);
// Reads a record (formats 1 to 3) whose derived fix wrote `extras` values
// (LAMMPS does not tell a fix the size of its record: it is what the fix
// wrote). A format-3 name code is looked up among `known_names`. Throws
// std::runtime_error, with a message for the user, for another format.
RestartRecord read_restart_record(const double *values, int extras,
                                  const std::vector<std::string> &known_names);

// How the blocks of a file are read into this fix's blocks.
struct HistoryConversion {
  bool first_format = false;    // no layout: the blocks hold the history and the prefactor
  int size_block = 0;           // values per atom and surface in the file
  int memory_slot = 0;          // in the file's block
  bool same_layout = false;     // the file's layout is this fix's, slot for slot
  // Ranges copied from the file's block into ours: (from, to, count).
  std::vector<std::array<int, 3>> copies;
};

// The conversion of a file's layout into `ours`, sub-model by sub-model: the
// same model is copied; a model that keeps no history here drops the
// file's; one that keeps a history here while the file's model kept none
// starts from none, as a contact that begins now. Two different models that
// both keep one cannot be converted: throws std::runtime_error with a
// message for the user; `kinds` names the sub-model types.
HistoryConversion plan_history_conversion(const HistoryLayout &file, const HistoryLayout &ours,
                                          const std::vector<std::string> &kinds);
// The conversion of a file of format 1, for a fix whose model keeps
// `memory_slot` history values (the file's are assumed to be the same).
HistoryConversion first_format_conversion(int memory_slot);

// Values in an atom's restart block of `surfaces` surfaces (with the count
// that leads it) under the conversion; `state_size` the state values.
int restart_block_count(const HistoryConversion &conversion, int surfaces, int state_size);

// A surface's block from the file into ours (whose damping prefactor is at
// `memory_slot` followed by `force_values` values of the last step's force
// and torque); the force and torque are taken when `forces`.
void convert_history_block(const HistoryConversion &conversion, const double *from, double *to,
                           int memory_slot, int force_values, bool forces);

}    // namespace annulus

#endif
