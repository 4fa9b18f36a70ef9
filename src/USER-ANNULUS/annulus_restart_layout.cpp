// The restart record of a boundary fix and the conversion of its contact
// histories (see the header).
#include "annulus_restart_layout.h"

#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>

namespace annulus {

namespace {

  // The name codes of format 2: indices in this list, frozen with it.
  const std::vector<std::string> &format2_names()
  {
    static const std::vector<std::string> names = {"none",
                                                   "hooke",
                                                   "hertz",
                                                   "hertz/material",
                                                   "coeff_restitution",
                                                   "linear_nohistory",
                                                   "linear_history",
                                                   "linear_history_classic",
                                                   "mindlin_classic",
                                                   "mindlin",
                                                   "mindlin/force",
                                                   "mindlin_rescale",
                                                   "mindlin_rescale/force",
                                                   "sds",
                                                   "marshall"};
    return names;
  }

  std::string name_of_code(int format, double code, const std::vector<std::string> &known_names)
  {
    if (format == 2) {
      const auto &names = format2_names();
      const int k = static_cast<int>(code);
      return (k >= 0 && k < static_cast<int>(names.size()) && k == code) ? names[k] : "unknown";
    }
    for (const auto &name : known_names)
      if (text_fingerprint(name) == code) return name;
    return "unknown";
  }

  // Reads the record's values in order.
  class Reader {
   public:
    explicit Reader(const double *values) : values_(values) {}
    double next() { return values_[at_++]; }
    int next_int() { return static_cast<int>(next()); }
    std::vector<double> next_values(int count)
    {
      at_ += count;
      return std::vector<double>(values_ + at_ - count, values_ + at_);
    }

   private:
    const double *values_;
    int at_ = 0;
  };

}    // namespace

double text_fingerprint(const std::string &text)
{
  std::uint64_t hash = 1469598103934665603ULL;
  for (unsigned char c : text) {
    hash ^= c;
    hash *= 1099511628211ULL;
  }
  return static_cast<double>(hash & ((std::uint64_t(1) << 53) - 1));
}

std::vector<double> write_restart_record(const RestartRecord &record)
{
  std::vector<double> list = {-static_cast<double>(kRestartFormat),
                              static_cast<double>(record.tallies.size())};
  for (const auto &t : record.tallies) list.insert(list.end(), {t[0], t[1]});
  list.push_back(record.layout.size_block);
  list.push_back(record.layout.memory_slot);
  list.push_back(static_cast<double>(record.layout.sub_models.size()));
  for (const auto &sub : record.layout.sub_models)
    list.insert(list.end(), {text_fingerprint(sub.name), static_cast<double>(sub.size),
                             static_cast<double>(sub.index)});
  list.push_back(record.fingerprint);
  list.insert(list.end(), record.extras.begin(), record.extras.end());
  return list;
}

RestartRecord read_restart_record(const double *values, int extras,
                                  const std::vector<std::string> &known_names)
{
  Reader in(values);
  RestartRecord record;
  const double head = in.next();
  record.format = head > 0.0 ? 1 : static_cast<int>(-head);
  if (record.format == 1) {
    in = Reader(values);
  } else if (head != -2.0 && head != -3.0) {
    std::ostringstream message;
    message << "the restart file's record of this fix has format " << -head
            << ", this version of the plugin reads formats 1 to " << kRestartFormat;
    throw std::runtime_error(message.str());
  }
  const int surfaces = in.next_int();
  for (int k = 0; k < surfaces; k++) {
    const double work = in.next();
    record.tallies.push_back({work, in.next()});
  }
  if (record.format == 1) {
    record.extras = in.next_values(extras);
    return record;
  }
  record.layout.size_block = in.next_int();
  record.layout.memory_slot = in.next_int();
  const int ntypes = in.next_int();
  for (int k = 0; k < ntypes; k++) {
    SubModelHistory sub;
    sub.name = name_of_code(record.format, in.next(), known_names);
    sub.size = in.next_int();
    sub.index = in.next_int();
    record.layout.sub_models.push_back(sub);
  }
  record.fingerprint = in.next();
  record.extras = in.next_values(extras);
  return record;
}

HistoryConversion plan_history_conversion(const HistoryLayout &file, const HistoryLayout &ours,
                                          const std::vector<std::string> &kinds)
{
  HistoryConversion conversion;
  conversion.size_block = file.size_block;
  conversion.memory_slot = file.memory_slot;
  const int ntypes = static_cast<int>(file.sub_models.size());
  const int our_types = static_cast<int>(ours.sub_models.size());
  bool same_layout = file.size_block == ours.size_block && file.memory_slot == ours.memory_slot &&
                     ntypes == our_types;
  for (int k = 0; k < ntypes; k++) {
    const SubModelHistory &theirs = file.sub_models[k];
    const SubModelHistory *mine = k < our_types ? &ours.sub_models[k] : nullptr;
    const int our_size = mine ? mine->size : 0;
    const bool same_model = mine && mine->name == theirs.name && our_size == theirs.size;
    same_layout = same_layout && same_model && mine->index == theirs.index;
    if (our_size == 0 || theirs.size == 0) continue;
    if (!same_model) {
      const std::string kind = k < static_cast<int>(kinds.size()) ? kinds[k] : "sub-model";
      throw std::runtime_error(
          "the restart file holds the per-grain contact history of " + kind + " model " +
          theirs.name + " (" + std::to_string(theirs.size) +
          " values per grain and surface), which " + kind + " model " + mine->name +
          " of this fix (" + std::to_string(our_size) + " values) cannot use: give the " + kind +
          " model of the run that wrote the file, or define the fix with another ID to start "
          "without the file's contact histories and tallies");
    }
    conversion.copies.push_back({theirs.index, mine->index, theirs.size});
  }
  conversion.same_layout = same_layout;
  return conversion;
}

HistoryConversion first_format_conversion(int memory_slot)
{
  HistoryConversion conversion;
  conversion.first_format = true;
  conversion.size_block = memory_slot + 1;
  conversion.memory_slot = memory_slot;
  conversion.copies = {{0, 0, memory_slot}};
  return conversion;
}

int restart_block_count(const HistoryConversion &conversion, int surfaces, int state_size)
{
  return 1 + surfaces * conversion.size_block + (conversion.first_format ? 0 : state_size);
}

void convert_history_block(const HistoryConversion &conversion, const double *from, double *to,
                           int memory_slot, int force_values, bool forces)
{
  for (const auto &c : conversion.copies)
    for (int j = 0; j < c[2]; j++) to[c[1] + j] = from[c[0] + j];
  to[memory_slot] = from[conversion.memory_slot];
  if (forces)
    for (int j = 0; j < force_values; j++)
      to[memory_slot + 1 + j] = from[conversion.memory_slot + 1 + j];
}

}    // namespace annulus
