// One run of a scene: the initial state (placement, data file or snapshot),
// the engine advanced from stop to stop (field samples at fixed times after
// equilibration, log rows, the equilibrated data file), and the outputs.
#ifndef ANNULUS_EDMD_APP_RUN_H
#define ANNULUS_EDMD_APP_RUN_H

#include "scene.h"

#include <ostream>
#include <string>
#include <vector>

namespace annulus::edmd::app {

struct RunOptions {
  std::string restart;        // snapshot file to continue from; empty: start at t = 0
  bool echo = true;           // log lines also to `out`
  bool progress = false;      // a progress line with ETA on `err`
  bool check_only = false;    // build the initial state and the engine, then stop
};

// The grains at t = 0: from the data file of the scene (checked against its
// grains) or placed at random.
std::vector<ParticleState> initial_state(const Scene &scene);

// Throws InputError on bad input (data file, snapshot, state the engine
// rejects) and std::runtime_error when an output cannot be written or the
// event limit is reached.
void run_scene(const Scene &scene, const RunOptions &options, std::ostream &out, std::ostream &err);

}    // namespace annulus::edmd::app

#endif
