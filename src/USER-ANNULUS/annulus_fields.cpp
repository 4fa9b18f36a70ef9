#include "annulus_fields.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace annulus {

namespace {
  constexpr double kPi = 3.14159265358979323846264338327950288;
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

  // The fields of one bin (or of a combination of bins) from its summed
  // SampleSums values over `samples` samples and the volume `volume`, flattened
  // so that block statistics can treat them alike.
  enum FieldIndex {
    F_COUNT = 0,
    F_ETA,
    F_VELOCITY,                             // 3: r, theta, z
    F_SECOND = F_VELOCITY + 3,              // 4: r, theta, z, x
    F_FLUCT = F_SECOND + NUM_COMPONENTS,    // 4
    F_SECOND_ISO = F_FLUCT + NUM_COMPONENTS,
    F_FLUCT_ISO,
    F_FLUX,    // 3: r, theta, z
    F_NUM = F_FLUX + 3
  };
  // The fields from F_VELOCITY up to F_FLUX are ratios to the grains' weight:
  // undefined (NaN) without grains.
  bool needs_grains(int f)
  {
    return f >= F_VELOCITY && f < F_FLUX;
  }

  void fields(const double *s, double samples, double volume, double *f)
  {
    const double w = s[SampleSums::kWeight];
    f[F_COUNT] = w / samples;
    f[F_ETA] = s[SampleSums::kVolume] / (samples * volume);
    for (int k = 0; k < 3; ++k) f[F_FLUX + k] = s[SampleSums::kVelocity + k] / (samples * volume);
    if (w > 0.0) {
      for (int k = 0; k < 3; ++k) f[F_VELOCITY + k] = s[SampleSums::kVelocity + k] / w;
      const BinTemperatures t = bin_temperatures(s);
      for (int k = 0; k < NUM_COMPONENTS; ++k) {
        f[F_SECOND + k] = t.second_moment[k];
        f[F_FLUCT + k] = t.fluctuation[k];
      }
      f[F_SECOND_ISO] = 2.0 * f[F_SECOND + COMP_X] + f[F_SECOND + COMP_Z];
      f[F_FLUCT_ISO] = 2.0 * f[F_FLUCT + COMP_X] + f[F_FLUCT + COMP_Z];
    } else {
      for (int i = F_VELOCITY; i < F_FLUX; ++i) f[i] = kNaN;
    }
  }

  // Mean and sample variance of values added one at a time (Welford).
  struct Moments {
    long n = 0;
    double mean = 0.0, m2 = 0.0;
    void add(double x)
    {
      ++n;
      const double delta = x - mean;
      mean += delta / n;
      m2 += delta * (x - mean);
    }
    // Standard error of the mean of the values; NaN with fewer than two.
    double standard_error() const
    {
      if (n < 2) return kNaN;
      return std::sqrt(m2 / (n - 1) / n);
    }
  };

  void add_to(std::vector<double> &into, const std::vector<double> &from)
  {
    for (std::size_t i = 0; i < into.size(); ++i) into[i] += from[i];
  }
}    // namespace

BinTemperatures bin_temperatures(const double *s)
{
  BinTemperatures t;
  const double w = s[SampleSums::kWeight], m = s[SampleSums::kMass];
  for (int k = 0; k < NUM_COMPONENTS; ++k) {
    t.second_moment[k] = w > 0.0 ? 0.5 * s[SampleSums::kEnergy + k] / w : kNaN;
    t.fluctuation[k] = kNaN;
  }
  if (w > 0.0 && m > 0.0) {
    for (int k = COMP_R; k <= COMP_Z; ++k) {
      const double p = s[SampleSums::kMomentum + k];
      t.fluctuation[k] = t.second_moment[k] - 0.5 * p * p / (m * w);
    }
    t.fluctuation[COMP_X] = 0.5 * (t.fluctuation[COMP_R] + t.fluctuation[COMP_THETA]);
  }
  return t;
}

FieldAccumulator::FieldAccumulator(const CylindricalGrid &grid, bool overlap_weighting,
                                   int samples_per_block) :
    grid_(grid),
    overlap_weighting_(overlap_weighting), samples_per_block_(samples_per_block)
{
  if (samples_per_block < 1) throw std::invalid_argument("samples_per_block must be >= 1");
  reset();
}

SampleSums FieldAccumulator::empty_sums() const
{
  SampleSums sums;
  sums.values.assign(static_cast<std::size_t>(grid_.nbins()) * SampleSums::kPerBin, 0.0);
  return sums;
}

void FieldAccumulator::add_grains(const std::vector<Grain> &grains, SampleSums &sums) const
{
  sums.values.assign(static_cast<std::size_t>(grid_.nbins()) * SampleSums::kPerBin, 0.0);
  for (const Grain &g : grains) add_grain(g, sums);
}

void FieldAccumulator::add_grain(const Grain &grain, SampleSums &sums) const
{
  if (sums.values.size() != static_cast<std::size_t>(grid_.nbins()) * SampleSums::kPerBin)
    throw std::invalid_argument("SampleSums do not match the grid (use empty_sums())");
  const GridSpec &sp = grid_.spec();
  const double px = grain.x - sp.x0, py = grain.y - sp.y0;
  const double r = std::sqrt(px * px + py * py);
  double v[NUM_COMPONENTS];
  if (r > 0.0) {
    v[COMP_R] = (px * grain.vx + py * grain.vy) / r;
    v[COMP_THETA] = (px * grain.vy - py * grain.vx) / r;
  } else {
    v[COMP_R] = grain.vx;
    v[COMP_THETA] = grain.vy;
  }
  v[COMP_Z] = grain.vz;
  v[COMP_X] = grain.vx;
  const double m = grain.mass;
  const double volume = 4.0 / 3.0 * kPi * grain.radius * grain.radius * grain.radius;

  auto add = [&](int bin, double w) {
    double *s = &sums.values[static_cast<std::size_t>(bin) * SampleSums::kPerBin];
    s[SampleSums::kWeight] += w;
    s[SampleSums::kVolume] += w * volume;
    s[SampleSums::kMass] += w * m;
    for (int k = 0; k < 3; ++k) {
      s[SampleSums::kMomentum + k] += w * m * v[k];
      s[SampleSums::kVelocity + k] += w * v[k];
    }
    for (int k = 0; k < NUM_COMPONENTS; ++k) s[SampleSums::kEnergy + k] += w * m * v[k] * v[k];
  };

  if (overlap_weighting_ && volume > 0.0) {
    grid_.sphere_overlaps(grain.x, grain.y, grain.z, grain.radius,
                          [&](int bin, double overlap) { add(bin, overlap / volume); });
  } else {
    const int bin = grid_.locate(grain.x, grain.y, grain.z);
    if (bin >= 0) add(bin, 1.0);
  }
}

void FieldAccumulator::commit_sample(const SampleSums &sums)
{
  if (sums.values.size() != window_.size())
    throw std::invalid_argument("SampleSums do not match the grid (use empty_sums())");
  add_to(window_, sums.values);
  add_to(current_block_, sums.values);
  ++samples_;
  if (++samples_in_block_ == samples_per_block_) {
    blocks_.push_back(current_block_);
    current_block_.assign(current_block_.size(), 0.0);
    samples_in_block_ = 0;
  }
}

int FieldAccumulator::complete_blocks() const
{
  return static_cast<int>(blocks_.size());
}

void FieldAccumulator::reset()
{
  const std::size_t n = static_cast<std::size_t>(grid_.nbins()) * SampleSums::kPerBin;
  samples_ = 0;
  window_.assign(n, 0.0);
  current_block_.assign(n, 0.0);
  samples_in_block_ = 0;
  blocks_.clear();
}

std::vector<BinStatistics> FieldAccumulator::statistics(double min_weight) const
{
  const int nbins = grid_.nbins();
  std::vector<BinStatistics> out(nbins);
  double f[F_NUM], fb[F_NUM];
  for (int b = 0; b < nbins; ++b) {
    const double volume = grid_.bin_volume(b);
    const double *s = &window_[static_cast<std::size_t>(b) * SampleSums::kPerBin];
    fields(s, static_cast<double>(samples_), volume, f);

    Moments mom[F_NUM];
    int blocks_with_grains = 0;
    for (const auto &block : blocks_) {
      const double *sb = &block[static_cast<std::size_t>(b) * SampleSums::kPerBin];
      fields(sb, samples_per_block_, volume, fb);
      const bool has_grains = sb[SampleSums::kWeight] > 0.0;
      if (has_grains) ++blocks_with_grains;
      for (int i = 0; i < F_NUM; ++i)
        if (has_grains || !needs_grains(i)) mom[i].add(fb[i]);
    }

    BinStatistics &st = out[b];
    auto set = [&](BinField &field, int i) {
      field.value = f[i];
      field.error = mom[i].standard_error();
    };
    st.weight_per_sample = f[F_COUNT];
    set(st.eta, F_ETA);
    for (int k = 0; k < 3; ++k) {
      set(st.velocity[k], F_VELOCITY + k);
      set(st.number_flux[k], F_FLUX + k);
    }
    for (int k = 0; k < NUM_COMPONENTS; ++k) {
      set(st.second_moment[k], F_SECOND + k);
      set(st.fluctuation[k], F_FLUCT + k);
    }
    set(st.second_moment_iso, F_SECOND_ISO);
    set(st.fluctuation_iso, F_FLUCT_ISO);
    st.reliable = bin_reliable(s[SampleSums::kWeight], blocks_with_grains, min_weight);
  }
  return out;
}

std::vector<std::vector<double>> FieldAccumulator::block_counts() const
{
  const int nbins = grid_.nbins();
  std::vector<std::vector<double>> out;
  out.reserve(blocks_.size());
  for (const auto &block : blocks_) {
    std::vector<double> c(nbins);
    for (int b = 0; b < nbins; ++b)
      c[b] = block[static_cast<std::size_t>(b) * SampleSums::kPerBin + SampleSums::kWeight] /
             samples_per_block_;
    out.push_back(std::move(c));
  }
  return out;
}

std::vector<std::vector<double>> FieldAccumulator::block_number_flux(Component component) const
{
  if (component != COMP_R && component != COMP_THETA && component != COMP_Z)
    throw std::invalid_argument("number flux components are r, theta and z");
  const int nbins = grid_.nbins();
  std::vector<std::vector<double>> out;
  out.reserve(blocks_.size());
  for (const auto &block : blocks_) {
    std::vector<double> j(nbins);
    for (int b = 0; b < nbins; ++b)
      j[b] = block[static_cast<std::size_t>(b) * SampleSums::kPerBin + SampleSums::kVelocity +
                   component] /
             (samples_per_block_ * grid_.bin_volume(b));
    out.push_back(std::move(j));
  }
  return out;
}

void add_sector_counts(const CylindricalGrid &grid, const std::vector<Grain> &grains,
                       std::vector<double> &counts)
{
  if (counts.size() != static_cast<std::size_t>(grid.ntheta()))
    throw std::invalid_argument("sector counts do not match the grid's sectors");
  for (const Grain &g : grains)
    if (grid.locate(g.x, g.y, g.z) >= 0) counts[grid.sector(g.x, g.y)] += 1.0;
}

std::vector<BinField> packing_fraction_profile(const FieldAccumulator &acc)
{
  const CylindricalGrid &grid = acc.grid();
  const int nr = grid.nr(), nz = grid.nz();
  std::vector<BinField> out(nz);
  for (int iz = 0; iz < nz; ++iz) {
    double volume = 0.0;
    for (int ir = 0; ir < nr; ++ir) volume += grid.bin_volume(grid.bin(ir, iz));
    auto eta = [&](const std::vector<double> &values, double samples) {
      double v = 0.0;
      for (int ir = 0; ir < nr; ++ir)
        v += values[static_cast<std::size_t>(grid.bin(ir, iz)) * SampleSums::kPerBin +
                    SampleSums::kVolume];
      return v / (samples * volume);
    };
    Moments mom;
    for (const auto &block : acc.block_sums()) mom.add(eta(block, acc.samples_per_block()));
    out[iz].value = eta(acc.window_sums(), static_cast<double>(acc.samples()));
    out[iz].error = mom.standard_error();
  }
  return out;
}

std::vector<BinField> temperature_profile(const FieldAccumulator &acc, Component component,
                                          bool fluctuation, double z_from, double z_to)
{
  if (component < COMP_R || component >= NUM_COMPONENTS)
    throw std::invalid_argument("temperature component out of range");
  const CylindricalGrid &grid = acc.grid();
  const int nr = grid.nr(), nz = grid.nz();
  std::vector<BinField> out(nr);
  // Count-weighted mean of the bins' temperatures; NaN without grains.
  auto band_temperature = [&](const std::vector<double> &values, const std::vector<int> &bins) {
    double weight = 0.0, weighted = 0.0;
    for (int b : bins) {
      const double *s = &values[static_cast<std::size_t>(b) * SampleSums::kPerBin];
      const double w = s[SampleSums::kWeight];
      if (!(w > 0.0)) continue;
      const BinTemperatures t = bin_temperatures(s);
      const double value = fluctuation ? t.fluctuation[component] : t.second_moment[component];
      if (std::isnan(value)) continue;
      weight += w;
      weighted += w * value;
    }
    return weight > 0.0 ? weighted / weight : kNaN;
  };
  for (int ir = 0; ir < nr; ++ir) {
    std::vector<int> bins;
    for (int iz = 0; iz < nz; ++iz) {
      const double zc = grid.z_centre(iz);
      if (zc >= z_from && zc <= z_to) bins.push_back(grid.bin(ir, iz));
    }
    out[ir].value = band_temperature(acc.window_sums(), bins);
    Moments mom;
    for (const auto &block : acc.block_sums()) {
      const double t = band_temperature(block, bins);
      if (!std::isnan(t)) mom.add(t);
    }
    out[ir].error = mom.standard_error();
  }
  return out;
}

}    // namespace annulus
