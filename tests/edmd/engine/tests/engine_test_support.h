// Shared scenes and checks of the engine tests.
#ifndef ANNULUS_EDMD_ENGINE_TEST_SUPPORT_H
#define ANNULUS_EDMD_ENGINE_TEST_SUPPORT_H

#include "edmd_engine.h"
#include "edmd_placement.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace annulus::edmd::testing {

constexpr double kSigma = 0.005, kMass = 1.874e-4, kGravity = 9.81;
constexpr double kInf = std::numeric_limits<double>::infinity();

// The reference annulus (docs/physics.rst section 2) with A_0* = 0.302.
inline EngineConfig reference_annulus(double e_inner, double e_outer)
{
  return annulus::edmd::reference_annulus(0.302 * kSigma, e_inner, e_outer);
}

// Smallest gap (in sigma) between two grains, or between a grain and a
// boundary, in a state (brute force).
inline double min_gap(const EngineConfig &c, const std::vector<ParticleState> &s, double t)
{
  double gap = kInf;
  const double sigma = c.diameter;
  for (std::size_t i = 0; i < s.size(); ++i) {
    for (std::size_t j = i + 1; j < s.size(); ++j) {
      double d[3] = {s[j].x - s[i].x, s[j].y - s[i].y, s[j].z - s[i].z};
      if (c.domain == Domain::PeriodicBox)
        for (int k = 0; k < 3; ++k) d[k] -= c.box[k] * std::round(d[k] / c.box[k]);
      gap = std::min(gap, std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) / sigma - 1.0);
    }
    if (c.domain == Domain::Annulus) {
      const double r = std::hypot(s[i].x, s[i].y);
      gap = std::min(gap, (c.geometry.outer_radius() - r) / sigma - 0.5);
      if (c.geometry.inner_radius() > 0.0)
        gap = std::min(gap, (r - c.geometry.inner_radius()) / sigma - 0.5);
      const double base = c.flat_base ? c.drive.mean_height() : c.drive.position(t);
      gap = std::min(gap, (s[i].z - base) / sigma - 0.5);
      if (std::isfinite(c.lid_height)) gap = std::min(gap, (c.lid_height - s[i].z) / sigma - 0.5);
    }
  }
  return gap;
}

inline double total_energy(const Engine &e)
{
  return e.kinetic_energy() + e.potential_energy();
}

inline double total_dissipated(const Tallies &t)
{
  return t.dissipated();
}

// Granular temperature T = m <c_x^2> (the mean velocity is zero in the box).
inline double box_temperature(const Engine &e)
{
  return 2.0 * e.kinetic_energy() / (3.0 * e.size());
}

inline double carnahan_starling_chi(double phi)
{
  return (1.0 - 0.5 * phi) / std::pow(1.0 - phi, 3);
}

}    // namespace annulus::edmd::testing

#endif
