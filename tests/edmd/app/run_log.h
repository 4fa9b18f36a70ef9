// The thermo-like log of a run: '#' lines describing the run, one line of
// column names with their units, then one row per log interval:
//   time[s] events events_per_s[1/s] E_kin[J] E_pot[J] W_base[J]
//   D_grain[J] D_base[J] D_inner[J] D_outer[J] D_lid[J]
//   collisions_per_grain tc_elastic_fraction
// Energies and event counts are the engine's running tallies since t = 0
// (they continue across a restart); events_per_s is the rate of the wall
// clock since the previous row; tc_elastic_fraction is the share of the
// impacts (Tallies::impacts) that the TC model made elastic.
#ifndef ANNULUS_EDMD_APP_RUN_LOG_H
#define ANNULUS_EDMD_APP_RUN_LOG_H

#include "edmd_engine.h"

#include <chrono>
#include <cstdio>
#include <functional>
#include <ostream>
#include <string>

namespace annulus::edmd::app {

// The log is written as the run goes, line by line, so that it can be read
// (tail -f) during the run: it is opened in place, not replaced by renaming.
// A symlink is written through to its target, a device or a FIFO in place.
class RunLog {
 public:
  // path empty: no file; echo: also write the lines to it (may be null).
  // Throws std::runtime_error with the system's reason when the file cannot
  // be opened, and later when a line cannot be written (a full disk).
  // describe: makes the message of an error from the system's ("cannot
  // write PATH: reason"), e.g. naming the scene key.
  RunLog(const std::string &path, std::ostream *echo,
         std::function<std::string(const std::string &)> describe = {});
  ~RunLog();
  RunLog(const RunLog &) = delete;
  RunLog &operator=(const RunLog &) = delete;
  void comment(const std::string &text);    // a '#' line
  void columns();
  void row(const Engine &engine);

  static const char *column_names();

 private:
  void line(const std::string &text);

  [[noreturn]] void fail(int error);

  std::string path_;
  std::function<std::string(const std::string &)> describe_;
  std::FILE *file_ = nullptr;
  std::ostream *echo_;
  std::chrono::steady_clock::time_point last_wall_;
  std::uint64_t last_events_ = 0;
  bool have_last_ = false;
};

}    // namespace annulus::edmd::app

#endif
