// The random initial state of a scene: non-overlapping grains placed
// uniformly in the annulus (within a height range above the base) or in the
// periodic box, with Maxwellian velocities, all from the scene's seed.
#ifndef ANNULUS_EDMD_APP_PLACEMENT_H
#define ANNULUS_EDMD_APP_PLACEMENT_H

#include "edmd_engine.h"
#include "scene.h"

#include <cstdint>
#include <vector>

namespace annulus::edmd::app {

// A small portable generator (the standard distributions differ between
// library implementations; these numbers do not): splitmix64 bits, uniform
// doubles in [0, 1) and Box-Muller normal deviates.
class Random {
 public:
  explicit Random(std::uint64_t seed) : state_(seed) {}
  std::uint64_t bits();
  double uniform();    // [0, 1)
  double normal();     // mean 0, variance 1

 private:
  std::uint64_t state_;
  bool have_spare_ = false;
  double spare_ = 0.0;
};

// Places scene.grains grains with gaps of at least kPlacementClearance sigma
// to each other and to the walls and the lid; throws InputError naming
// initial.height (or grains.count) when they do not fit.
std::vector<ParticleState> place_grains(const Scene &scene);

constexpr double kPlacementClearance = 1.0e-6;

}    // namespace annulus::edmd::app

#endif
