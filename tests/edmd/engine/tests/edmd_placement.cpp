#include "edmd_placement.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <stdexcept>

namespace annulus::edmd {

EngineConfig reference_annulus(double amplitude, double e_inner, double e_outer)
{
  constexpr double sigma = reference::kDiameter;
  EngineConfig c;
  c.diameter = sigma;
  c.mass = reference::kMass;
  c.gravity = reference::kGravity;
  c.geometry = AnnulusGeometry(reference::kInnerRadiusDiameters * sigma,
                               reference::kOuterRadiusDiameters * sigma);
  c.drive = BaseDrive(DriveShape::Sawtooth, amplitude, reference::kFrequency);
  c.e_grain = c.e_base = reference::kGrainRestitution;
  c.e_inner = e_inner;
  c.e_outer = e_outer;
  c.tc = -1.0;    // the engine's default
  return c;
}

EngineConfig elastic_box(double tc)
{
  EngineConfig c;
  c.domain = Domain::PeriodicBox;
  c.diameter = 1.0;
  c.mass = 1.0;
  c.gravity = 0.0;
  c.e_grain = 1.0;
  c.tc = tc;
  return c;
}

std::vector<ParticleState> fcc_in_box(EngineConfig &config, int cells, double number_density,
                                      double temperature, std::uint64_t seed)
{
  const double sigma = config.diameter;
  const double a = std::cbrt(4.0 / number_density) * sigma;    // cubic unit cell edge
  const double edge = cells * a;
  config.box[0] = config.box[1] = config.box[2] = edge;
  const double basis[4][3] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
  std::vector<ParticleState> out;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int i = 0; i < cells; ++i)
    for (int j = 0; j < cells; ++j)
      for (int k = 0; k < cells; ++k)
        for (const auto &b : basis) {
          ParticleState p;
          // A quarter-cell shift keeps every grain off the box faces.
          p.x = (i + b[0] + 0.25) * a;
          p.y = (j + b[1] + 0.25) * a;
          p.z = (k + b[2] + 0.25) * a;
          p.vx = normal(rng);
          p.vy = normal(rng);
          p.vz = normal(rng);
          out.push_back(p);
        }
  double mean[3] = {0, 0, 0};
  for (const ParticleState &p : out) {
    mean[0] += p.vx;
    mean[1] += p.vy;
    mean[2] += p.vz;
  }
  for (double &m : mean) m /= out.size();
  double sum2 = 0.0;
  for (ParticleState &p : out) {
    p.vx -= mean[0];
    p.vy -= mean[1];
    p.vz -= mean[2];
    sum2 += p.vx * p.vx + p.vy * p.vy + p.vz * p.vz;
  }
  const double scale = std::sqrt(temperature / config.mass / (sum2 / (3.0 * out.size())));
  for (ParticleState &p : out) {
    p.vx *= scale;
    p.vy *= scale;
    p.vz *= scale;
  }
  return out;
}

std::vector<ParticleState> lattice_in_annulus(const EngineConfig &config, std::size_t count,
                                              double speed, std::uint64_t seed)
{
  const double sigma = config.diameter;
  const double spacing = 1.05 * sigma;
  const double r_min = config.geometry.lowest_centre_radius(0.5 * spacing);
  const double r_max = config.geometry.highest_centre_radius(0.5 * spacing);
  const double z_first = config.drive.top() + 0.5 * spacing;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::normal_distribution<double> normal(0.0, speed);
  std::vector<ParticleState> out;
  const int half = static_cast<int>(std::ceil(r_max / spacing)) + 1;
  for (int layer = 0; out.size() < count; ++layer) {
    const double z = z_first + layer * spacing;
    if (z > config.lid_height - 0.5 * spacing)
      throw std::invalid_argument("lattice_in_annulus: the grains do not fit below the lid");
    const double ox = uniform(rng) * spacing, oy = uniform(rng) * spacing;
    std::vector<ParticleState> sites;
    for (int i = -half; i <= half; ++i)
      for (int j = -half; j <= half; ++j) {
        ParticleState p{};
        p.x = i * spacing + ox;
        p.y = j * spacing + oy;
        p.z = z;
        const double r = std::hypot(p.x, p.y);
        if (r < r_min || r > r_max) continue;
        sites.push_back(p);
      }
    if (sites.empty()) throw std::invalid_argument("lattice_in_annulus: annulus too narrow");
    // A random subset of the sites when the layer is the last, partial one,
    // kept in lattice order: neighbours get nearby indices, which keeps the
    // engine's memory accesses local.
    std::vector<std::size_t> chosen(sites.size());
    std::iota(chosen.begin(), chosen.end(), std::size_t{0});
    std::shuffle(chosen.begin(), chosen.end(), rng);
    chosen.resize(std::min(chosen.size(), count - out.size()));
    std::sort(chosen.begin(), chosen.end());
    for (std::size_t k : chosen) {
      ParticleState &p = sites[k];
      p.vx = normal(rng);
      p.vy = normal(rng);
      p.vz = normal(rng);
      out.push_back(p);
    }
  }
  return out;
}

}    // namespace annulus::edmd
