#include "run_log.h"

#include "annulus_output_file.h"

#include <cerrno>
#include <cinttypes>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>
#include <utility>

namespace annulus::edmd::app {

RunLog::RunLog(const std::string &path, std::ostream *echo,
               std::function<std::string(const std::string &)> describe) :
    path_(path),
    describe_(std::move(describe)), echo_(echo)
{
  if (path.empty()) return;
  struct stat st;
  if (stat(path.c_str(), &st) == 0 && S_ISFIFO(st.st_mode)) {
    // A FIFO without a reader would block the run at its start: refused,
    // as annulus::OutputFile does.
    const int fd = open(path.c_str(), O_WRONLY | O_NONBLOCK);
    if (fd < 0) fail(errno);
    fcntl(fd, F_SETFL, fcntl(fd, F_GETFL) & ~O_NONBLOCK);
    file_ = fdopen(fd, "w");
    if (!file_) close(fd);
  } else {
    // In place: a device stays a device, a symlink is written through; an
    // open file named through /proc (/dev/stdout) is appended to, as
    // annulus::OutputFile does, so that other outputs sent there stay.
    file_ = std::fopen(path.c_str(), annulus::is_special_file(path) ? "a" : "w");
  }
  if (!file_) fail(errno);
}

void RunLog::fail(int error)
{
  const std::string what = "cannot write " + path_ + ": " +
                           (error == ENXIO ? std::string("no process reads the FIFO")
                                           : std::string(std::strerror(error)));
  throw std::runtime_error(describe_ ? describe_(what) : what);
}

RunLog::~RunLog()
{
  if (file_) std::fclose(file_);
}

const char *RunLog::column_names()
{
  return "time[s] events events_per_s[1/s] E_kin[J] E_pot[J] W_base[J] D_grain[J] D_base[J] "
         "D_inner[J] D_outer[J] D_lid[J] collisions_per_grain tc_elastic_fraction";
}

void RunLog::line(const std::string &text)
{
  if (file_ && (std::fprintf(file_, "%s\n", text.c_str()) < 0 || std::fflush(file_) != 0)) {
    const int error = errno;
    std::fclose(file_);
    file_ = nullptr;
    fail(error);
  }
  if (echo_) *echo_ << text << '\n' << std::flush;
}

void RunLog::comment(const std::string &text)
{
  line("# " + text);
}

void RunLog::columns()
{
  line(column_names());
}

void RunLog::row(const Engine &engine)
{
  const Tallies &t = engine.tallies();
  const auto now = std::chrono::steady_clock::now();
  double rate = 0.0;
  if (have_last_) {
    const double seconds = std::chrono::duration<double>(now - last_wall_).count();
    if (seconds > 0.0) rate = static_cast<double>(t.events - last_events_) / seconds;
  }
  last_wall_ = now;
  last_events_ = t.events;
  have_last_ = true;
  const std::uint64_t collisions = t.collisions();
  // A grain-grain collision counts for both grains.
  const double per_grain =
      engine.size() ? static_cast<double>(collisions + t.grain.collisions) / engine.size() : 0.0;
  const std::uint64_t impacts = t.impacts();
  const double tc_fraction = impacts ? static_cast<double>(t.tc_elastic()) / impacts : 0.0;
  char text[512];
  std::snprintf(text, sizeof text,
                "%.9g %" PRIu64 " %.4g %.10g %.10g %.10g %.10g %.10g %.10g %.10g %.10g %.6g %.6g",
                engine.time(), t.events, rate, engine.kinetic_energy(), engine.potential_energy(),
                t.work_base, t.grain.dissipated, t.base.dissipated, t.inner.dissipated,
                t.outer.dissipated, t.lid.dissipated, per_grain, tc_fraction);
  line(text);
}

}    // namespace annulus::edmd::app
