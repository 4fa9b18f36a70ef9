// The tracer trajectory of annulus-edmd (output.tracers): the exact positions
// of chosen grains at a fixed interval, in the lab frame, for the PEPT tools
// (docs/annulus_edmd.rst, "Tracer trajectories"; docs/annulus_pept.rst).
#ifndef ANNULUS_EDMD_APP_TRACER_FILE_H
#define ANNULUS_EDMD_APP_TRACER_FILE_H

#include "edmd_engine.h"

#include <cstdio>
#include <functional>
#include <string>
#include <vector>

namespace annulus::edmd::app {

struct Scene;

class TracerFile {
 public:
  // Opens `path` (written in place, as the log is) and writes the header.
  // describe makes the message of a write error from the system's.
  TracerFile(const std::string &path, const Scene &scene, std::size_t grains,
             std::function<std::string(const std::string &)> describe);
  ~TracerFile();
  TracerFile(const TracerFile &) = delete;
  TracerFile &operator=(const TracerFile &) = delete;

  // One line per tracer at the engine's time.
  void sample(const Engine &engine);
  // Hands what was written to the system (at log rows and at the end): a
  // stopped run keeps every sample before its last log row.
  void flush();

 private:
  [[noreturn]] void fail(int error);

  std::string path_;
  std::function<std::string(const std::string &)> describe_;
  std::vector<std::size_t> ids_;
  std::FILE *file_ = nullptr;
};

}    // namespace annulus::edmd::app

#endif
