// One run of a scene: the initial state (placement, data file or snapshot),
// the engine advanced from stop to stop (field samples at fixed times after
// equilibration, log rows, periodic snapshots, the equilibrated data file),
// and the outputs.
#ifndef ANNULUS_EDMD_APP_RUN_H
#define ANNULUS_EDMD_APP_RUN_H

#include "scene.h"

#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace annulus::edmd::app {

struct RunOptions {
  std::string restart;        // snapshot file to continue from; empty: start at t = 0
  bool echo = true;           // log lines also to `out`
  bool progress = false;      // a progress line with ETA on `err`
  bool check_only = false;    // build the initial state and the engine, then stop
};

// A run stopped by SIGTERM or SIGINT, after its snapshot (when the scene
// writes one) and its log were written; what() says where to continue from.
class Interrupted : public std::runtime_error {
 public:
  Interrupted(const std::string &what, int signal) : std::runtime_error(what), signal_(signal) {}
  int signal() const { return signal_; }

 private:
  int signal_;
};

// The grains at t = 0: from the data file of the scene (checked against its
// grains) or placed at random.
std::vector<ParticleState> initial_state(const Scene &scene);

// Whether two paths name one file: equal once absolute with the symlinks of
// their existing parts resolved, or (existing) the same file (hard links).
bool same_file(const std::string &a, const std::string &b);

// Throws InputError on bad input (data file, snapshot, state the engine
// rejects, an output path that cannot be written or names another output or
// an input), std::runtime_error when an output cannot be written or the
// event limit is reached, and Interrupted on SIGTERM or SIGINT. Nothing is
// written before every input and output has been checked.
void run_scene(const Scene &scene, const RunOptions &options, std::ostream &out, std::ostream &err);

}    // namespace annulus::edmd::app

#endif
