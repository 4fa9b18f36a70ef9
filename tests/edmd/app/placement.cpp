#include "placement.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace annulus::edmd::app {

std::uint64_t Random::bits()
{
  std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

double Random::uniform()
{
  return static_cast<double>(bits() >> 11) * 0x1.0p-53;
}

double Random::normal()
{
  if (have_spare_) {
    have_spare_ = false;
    return spare_;
  }
  const double u = 1.0 - uniform();    // (0, 1]: the logarithm stays finite
  const double radius = std::sqrt(-2.0 * std::log(u)), angle = 2.0 * M_PI * uniform();
  spare_ = radius * std::sin(angle);
  have_spare_ = true;
  return radius * std::cos(angle);
}

namespace {

  // Grains binned in cubic cells at least one contact distance wide, so that
  // an overlap test looks at the 27 cells around a candidate only.
  class CellGrid {
   public:
    CellGrid(const double lo[3], const double hi[3], double contact, bool periodic, size_t grains) :
        contact_(contact), periodic_(periodic)
    {
      // Cells of one contact distance, or wider in a dilute volume so that
      // there are at most about 8 cells per grain.
      double cells = 1.0;
      for (int k = 0; k < 3; k++) cells *= std::max(1.0, (hi[k] - lo[k]) / contact);
      const double widen = std::max(1.0, std::cbrt(cells / (8.0 * grains + 27.0)));
      for (int k = 0; k < 3; k++) {
        lo_[k] = lo[k];
        length_[k] = hi[k] - lo[k];
        n_[k] = std::max(1, static_cast<int>(std::floor(length_[k] / (contact * widen))));
      }
      cells_.resize(static_cast<size_t>(n_[0]) * n_[1] * n_[2]);
    }

    bool fits(const double p[3], const std::vector<ParticleState> &placed) const
    {
      int c[3];
      cell_of(p, c);
      int offsets[3][3], count[3];
      for (int k = 0; k < 3; k++) {
        // Each neighbouring cell once, even when there are fewer than 3.
        count[k] = 0;
        for (int d = -1; d <= 1; d++) {
          int j = c[k] + d;
          if (periodic_)
            j = (j + n_[k]) % n_[k];
          else if (j < 0 || j >= n_[k])
            continue;
          if (std::find(offsets[k], offsets[k] + count[k], j) == offsets[k] + count[k])
            offsets[k][count[k]++] = j;
        }
      }
      for (int a = 0; a < count[0]; a++)
        for (int b = 0; b < count[1]; b++)
          for (int e = 0; e < count[2]; e++)
            for (size_t i : cells_[index(offsets[0][a], offsets[1][b], offsets[2][e])]) {
              double d2 = 0.0;
              const double q[3] = {placed[i].x, placed[i].y, placed[i].z};
              for (int k = 0; k < 3; k++) {
                double d = p[k] - q[k];
                if (periodic_) d -= length_[k] * std::round(d / length_[k]);
                d2 += d * d;
              }
              if (d2 < contact_ * contact_) return false;
            }
      return true;
    }

    void add(const double p[3], size_t i)
    {
      int c[3];
      cell_of(p, c);
      cells_[index(c[0], c[1], c[2])].push_back(i);
    }

   private:
    void cell_of(const double p[3], int c[3]) const
    {
      for (int k = 0; k < 3; k++)
        c[k] = std::clamp(static_cast<int>((p[k] - lo_[k]) / length_[k] * n_[k]), 0, n_[k] - 1);
    }
    size_t index(int i, int j, int k) const
    {
      return (static_cast<size_t>(k) * n_[1] + j) * n_[0] + i;
    }

    double lo_[3], length_[3];
    int n_[3];
    double contact_;
    bool periodic_;
    std::vector<std::vector<size_t>> cells_;
  };

}    // namespace

std::vector<ParticleState> place_grains(const Scene &scene)
{
  const EngineConfig &c = scene.engine;
  const double sigma = c.diameter, gap = kPlacementClearance * sigma;
  const bool annulus = c.domain == Domain::Annulus;
  double lo[3], hi[3];
  // Centres: radii and heights that keep the grain clear of every boundary.
  const double r_min = c.geometry.lowest_centre_radius(0.5 * sigma, gap),
               r_max = c.geometry.highest_centre_radius(0.5 * sigma, gap);
  const double highest_base = c.base_top();
  if (annulus) {
    lo[0] = lo[1] = -c.geometry.outer_radius();
    hi[0] = hi[1] = c.geometry.outer_radius();
    lo[2] = highest_base + scene.initial.height_from;
    hi[2] = highest_base + scene.initial.height_to;
  } else {
    for (int k = 0; k < 3; k++) {
      lo[k] = 0.0;
      hi[k] = c.box[k];
    }
  }
  CellGrid cells(lo, hi, sigma + gap, !annulus, scene.grains);
  Random random(scene.seed);
  std::vector<ParticleState> grains;
  grains.reserve(scene.grains);
  // Random sequential addition; the scene already refused packings it cannot reach.
  const std::uint64_t max_attempts = 1000 * static_cast<std::uint64_t>(scene.grains) + 100000;
  for (std::uint64_t attempt = 0; grains.size() < scene.grains; attempt++) {
    if (attempt == max_attempts)
      throw InputError(scene.path + ": initial.height: only " + std::to_string(grains.size()) +
                       " of " + std::to_string(scene.grains) +
                       " grains placed without overlaps in " + std::to_string(max_attempts) +
                       " attempts; widen the height range or lower grains.count");
    double p[3];
    if (annulus) {
      // Uniform in area: r^2 uniform between the extreme radii.
      const double r =
          std::sqrt(r_min * r_min + random.uniform() * (r_max * r_max - r_min * r_min));
      const double theta = 2.0 * M_PI * random.uniform();
      p[0] = r * std::cos(theta);
      p[1] = r * std::sin(theta);
      p[2] = lo[2] + random.uniform() * (hi[2] - lo[2]);
    } else {
      for (int k = 0; k < 3; k++) p[k] = random.uniform() * c.box[k];
    }
    if (!cells.fits(p, grains)) continue;
    cells.add(p, grains.size());
    ParticleState g{};
    g.x = p[0];
    g.y = p[1];
    g.z = p[2];
    grains.push_back(g);
  }
  for (auto &g : grains) {
    g.vx = scene.initial.velocity_sd * random.normal();
    g.vy = scene.initial.velocity_sd * random.normal();
    g.vz = scene.initial.velocity_sd * random.normal();
  }
  return grains;
}

}    // namespace annulus::edmd::app
