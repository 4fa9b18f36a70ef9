// Azimuthal Fourier modes of the density (FFTW r2c) and the noise floor of
// random grains.
//
// Sector counts of n(theta) = n0 (1 + a cos(m theta + phi)) over sectors of
// width D = 2 pi / ntheta starting at theta_k = k D are
//   N_k = n0 D [1 + a sinc(m D / 2) cos(m (theta_k + D / 2) + phi)],
// so the DFT gives |c_m| / c_0 = a sinc(m pi / ntheta) / 2 for
// 0 < m < ntheta / 2, and for the Nyquist mode m = ntheta / 2 the real
// c_m / c_0 = -a sinc(pi / 2) sin(phi). With exact sector integrals the
// corrected amplitude is a to round-off (kExact = 1e-12: a DFT of <= 64
// terms of O(1) is good to ~1e-15).
//
// Random grains: c_m / N is a sum of N independent unit phasors; for m not
// in the density its components are independent with variance 1 / (2N), so
// 2 |c_m| / N is Rayleigh with sigma^2 = 2 / N, mean sqrt(pi / N), relative
// standard deviation sqrt(4 / pi - 1) = 0.523. The imposed mode's in-phase
// component has variance (1/2 - (a s)^2 / 4) / N, s = sinc(m pi / ntheta).
// Tolerances are 4 standard deviations of the statistic checked.
#include "annulus_binning.h"
#include "annulus_field_file.h"
#include "annulus_modes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

using annulus::AzimuthalModes;
using annulus::random_mode_amplitude;

namespace {

constexpr double kPi = 3.14159265358979323846264338327950288;
constexpr double kExact = 1e-12;

double sinc(double x)
{
  return x == 0.0 ? 1.0 : std::sin(x) / x;
}

struct Mode {
  int m;
  double a, phi;
};

// Exact integrals of n0 (1 + sum a cos(m theta + phi)) over the sectors.
std::vector<double> sector_integrals(int ntheta, double n0, const std::vector<Mode> &modes)
{
  const double d = 2.0 * kPi / ntheta;
  std::vector<double> counts(ntheta);
  for (int k = 0; k < ntheta; ++k) {
    const double t1 = k * d, t2 = (k + 1) * d;
    double s = d;
    for (const Mode &md : modes)
      s += md.a * (std::sin(md.m * t2 + md.phi) - std::sin(md.m * t1 + md.phi)) / md.m;
    counts[k] = n0 * s;
  }
  return counts;
}

// N grains drawn from the density 1 + a cos(m theta + phi) (rejection), put
// into sectors by the grid's sector() (theta from +x, counterclockwise).
std::vector<double> random_grains(const annulus::CylindricalGrid &grid, int n, const Mode &md,
                                  std::mt19937_64 &rng)
{
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> counts(grid.ntheta(), 0.0);
  for (int placed = 0; placed < n;) {
    const double theta = 2.0 * kPi * u(rng);
    if (u(rng) * (1.0 + md.a) > 1.0 + md.a * std::cos(md.m * theta + md.phi)) continue;
    const double r = 5.0;
    counts[grid.sector(r * std::cos(theta), r * std::sin(theta))] += 1.0;
    ++placed;
  }
  return counts;
}

annulus::CylindricalGrid sector_grid(int ntheta)
{
  annulus::GridSpec spec;
  spec.r_lo = 3.5;
  spec.r_hi = 14.5;
  spec.ntheta = ntheta;
  return annulus::CylindricalGrid(spec);
}

}    // namespace

TEST(AzimuthalModes, Construction)
{
  EXPECT_THROW(AzimuthalModes(0), std::invalid_argument);
  EXPECT_THROW(AzimuthalModes(-3), std::invalid_argument);
  AzimuthalModes even(64), odd(63), one(1);
  EXPECT_EQ(even.ntheta(), 64);
  EXPECT_EQ(even.max_mode(), 32);
  EXPECT_EQ(odd.max_mode(), 31);
  EXPECT_EQ(one.max_mode(), 0);
  EXPECT_EQ(even.amplitudes(std::vector<double>(64, 2.0)).size(), 33u);
  const std::vector<double> a1 = one.amplitudes({5.0});
  ASSERT_EQ(a1.size(), 1u);
  EXPECT_EQ(a1[0], 1.0);
  EXPECT_THROW(even.amplitudes(std::vector<double>(63, 1.0)), std::invalid_argument);
}

TEST(AzimuthalModes, EmptyAndUniform)
{
  AzimuthalModes modes(16);
  for (double v : modes.amplitudes(std::vector<double>(16, 0.0))) EXPECT_EQ(v, 0.0);
  // Counts summing to <= 0 are not a density: all amplitudes 0.
  std::vector<double> odd(16, -1.0);
  odd[3] = 5.0;
  for (double v : modes.amplitudes(odd)) EXPECT_EQ(v, 0.0);
  const std::vector<double> a = modes.amplitudes(std::vector<double>(16, 3.0));
  EXPECT_EQ(a[0], 1.0);
  for (int m = 1; m <= 8; ++m) EXPECT_LT(a[m], kExact);
}

TEST(ModeAmplitude, ImposedM3ExactSectorIntegrals)
{
  for (int ntheta : {64, 63, 16, 9, 7}) {
    AzimuthalModes modes(ntheta);
    for (double phi : {0.0, 0.7, -2.1}) {
      const double a = 0.2;
      const std::vector<double> amp =
          modes.amplitudes(sector_integrals(ntheta, 37.0, {{3, a, phi}}));
      ASSERT_EQ(amp.size(), static_cast<std::size_t>(ntheta / 2 + 1));
      EXPECT_EQ(amp[0], 1.0);
      EXPECT_NEAR(amp[3], a, kExact) << "ntheta " << ntheta << " phi " << phi;
      for (int m = 1; m <= modes.max_mode(); ++m) {
        if (m != 3) {
          EXPECT_LT(amp[m], kExact) << "ntheta " << ntheta << " m " << m;
        }
      }
      // The sinc correction is applied: the raw ratio 2 |c_3| / c_0 is
      // a sinc(3 pi / ntheta), 7e-4 below a already for ntheta = 64.
      EXPECT_GT(std::fabs(amp[3] - a * sinc(3.0 * kPi / ntheta)), 4e-4);
    }
  }
}

TEST(ModeAmplitude, SeveralModesAtOnce)
{
  AzimuthalModes modes(16);
  const std::vector<Mode> imposed = {
      {1, 0.1, 0.3}, {3, 0.25, 1.2}, {5, 0.05, -0.4}, {7, 0.02, 2.5}};
  const std::vector<double> amp = modes.amplitudes(sector_integrals(16, 1.0, imposed));
  std::vector<double> expected(9, 0.0);
  expected[0] = 1.0;
  for (const Mode &md : imposed) expected[md.m] = md.a;
  for (int m = 0; m <= 8; ++m) EXPECT_NEAR(amp[m], expected[m], kExact) << "m " << m;
}

TEST(ModeAmplitude, NyquistModeSeesOnlyItsSineComponent)
{
  // m = ntheta / 2: the sector counts alternate by a sinc(pi/2) sin(phi).
  AzimuthalModes modes(8);
  const double a = 0.3;
  for (double phi : {-0.5 * kPi, 0.5 * kPi, 0.4, 2.0, 0.0}) {
    const std::vector<double> amp = modes.amplitudes(sector_integrals(8, 2.0, {{4, a, phi}}));
    EXPECT_NEAR(amp[4], a * std::fabs(std::sin(phi)), kExact) << "phi " << phi;
    for (int m = 1; m < 4; ++m) EXPECT_LT(amp[m], kExact);
  }
}

TEST(ModeAmplitude, ImposedM3RandomGrains)
{
  const int ntheta = 64, n = 40000, realisations = 100;
  const Mode md{3, 0.2, 0.9};
  const annulus::CylindricalGrid grid = sector_grid(ntheta);
  AzimuthalModes modes(ntheta);
  std::mt19937_64 rng(777);
  std::vector<double> sum(modes.max_mode() + 1, 0.0);
  double sum3 = 0.0, sum3_sq = 0.0;
  for (int t = 0; t < realisations; ++t) {
    const std::vector<double> amp = modes.amplitudes(random_grains(grid, n, md, rng));
    ASSERT_EQ(amp[0], 1.0);
    for (int m = 1; m <= modes.max_mode(); ++m) sum[m] += amp[m];
    sum3 += amp[3];
    sum3_sq += amp[3] * amp[3];
  }
  // The imposed mode: sd of one estimate sqrt((2 - (a s)^2) / N) / s.
  const double s = sinc(3.0 * kPi / ntheta);
  const double sd = std::sqrt((2.0 - md.a * md.a * s * s) / n) / s;
  const double mean3 = sum3 / realisations;
  const double var3 = (sum3_sq - realisations * mean3 * mean3) / (realisations - 1);
  EXPECT_NEAR(mean3, md.a, 4.0 * sd / std::sqrt(realisations));
  // The sample sd over 100 realisations scatters by 1/sqrt(2 * 99) = 7%.
  EXPECT_NEAR(std::sqrt(var3) / sd, 1.0, 4.0 * 0.071);
  // The signal stands far above the floor.
  EXPECT_GT(mean3, 20.0 * random_mode_amplitude(n));

  // The other modes sit at the noise floor: per mode the mean of 100
  // Rayleigh values has relative sd 0.052, pooled over 30 modes 0.0096.
  double pooled = 0.0;
  int pooled_count = 0;
  for (int m = 1; m < modes.max_mode(); ++m) {
    if (m == 3) continue;
    const double ratio = sum[m] / realisations / random_mode_amplitude(n, m, ntheta);
    EXPECT_NEAR(ratio, 1.0, 4.0 * 0.523 / std::sqrt(realisations)) << "m " << m;
    pooled += ratio;
    ++pooled_count;
  }
  EXPECT_NEAR(pooled / pooled_count, 1.0, 4.0 * 0.523 / std::sqrt(realisations * pooled_count));
  // Nyquist: a half-normal, relative sd sqrt(pi / 2 - 1) = 0.756.
  const int nyq = modes.max_mode();
  EXPECT_NEAR(sum[nyq] / realisations / random_mode_amplitude(n, nyq, ntheta), 1.0,
              4.0 * 0.756 / std::sqrt(realisations));
  // At low m the binned floor is the unbinned sqrt(pi / N) (sinc > 0.98).
  for (int m : {1, 2, 4, 5}) {
    EXPECT_NEAR(sum[m] / realisations / random_mode_amplitude(n), 1.0,
                4.0 * 0.523 / std::sqrt(realisations) + 0.02)
        << "m " << m;
  }
}

TEST(ModeAmplitude, RandomFloorMonteCarlo)
{
  // Uniform grains, the exact (unbinned) amplitudes 2 |sum exp(i m theta)| / N.
  const int n = 1000, realisations = 4000, mmax = 4;
  std::mt19937_64 rng(4242);
  std::uniform_real_distribution<double> u(0.0, 2.0 * kPi);
  double sum = 0.0, sum_sq = 0.0;
  const int ntheta = 16;
  const annulus::CylindricalGrid grid = sector_grid(ntheta);
  AzimuthalModes modes(ntheta);
  std::vector<double> binned(ntheta / 2 + 1, 0.0);
  for (int t = 0; t < realisations; ++t) {
    std::vector<double> re(mmax + 1, 0.0), im(mmax + 1, 0.0), counts(ntheta, 0.0);
    for (int j = 0; j < n; ++j) {
      const double theta = u(rng);
      for (int m = 1; m <= mmax; ++m) {
        re[m] += std::cos(m * theta);
        im[m] += std::sin(m * theta);
      }
      counts[grid.sector(std::cos(theta), std::sin(theta))] += 1.0;
    }
    for (int m = 1; m <= mmax; ++m) {
      const double a = 2.0 * std::hypot(re[m], im[m]) / n;
      sum += a;
      sum_sq += a * a;
    }
    const std::vector<double> amp = modes.amplitudes(counts);
    for (int m = 1; m <= ntheta / 2; ++m) binned[m] += amp[m];
  }
  const double samples = static_cast<double>(realisations) * mmax;
  // Mean: relative sd 0.523 / sqrt(16000) = 0.0041.
  EXPECT_NEAR(sum / samples / random_mode_amplitude(n), 1.0, 4.0 * 0.523 / std::sqrt(samples));
  // Mean square: exactly 4 / N (E|c_m|^2 = N); exponential, relative sd
  // 1 / sqrt(16000) = 0.0079.
  EXPECT_NEAR(sum_sq / samples / (4.0 / n), 1.0, 4.0 / std::sqrt(samples));
  // The binned, sinc-corrected amplitudes against their floor, mode by mode
  // (relative sd 0.523 / sqrt(4000) = 0.0083; Nyquist 0.756 / sqrt(4000)).
  for (int m = 1; m <= ntheta / 2; ++m) {
    const double rel_sd = (2 * m == ntheta ? 0.756 : 0.523) / std::sqrt(realisations);
    EXPECT_NEAR(binned[m] / realisations / random_mode_amplitude(n, m, ntheta), 1.0, 4.0 * rel_sd)
        << "m " << m;
  }
  EXPECT_EQ(random_mode_amplitude(0.0), 0.0);
  EXPECT_EQ(random_mode_amplitude(n, 0, ntheta), 0.0);
  EXPECT_EQ(random_mode_amplitude(n, ntheta / 2 + 1, ntheta), 0.0);
  EXPECT_DOUBLE_EQ(random_mode_amplitude(100.0), std::sqrt(kPi / 100.0));
}

TEST(ModeAmplitude, FieldFileFloorsBracketCorrelatedSamples)
{
  // analyse_fields() reports per mode the random-placement floor of all
  // samples' grains (independent samples) and of one sample's grains. S = 20
  // samples of N = 500 uniform grains: when every sample holds fresh
  // positions the amplitudes sit at the first floor; when the grains are
  // frozen (the same positions in every sample) at the second, sqrt(S) = 4.5
  // times higher. Pooled over modes 1..7 and 50 trials, the mean ratio of a
  // Rayleigh amplitude to its floor has sd 0.523 / sqrt(350) = 0.028: 5 sd.
  const int ntheta = 16, n = 500, samples = 20, trials = 50;
  const annulus::CylindricalGrid grid = sector_grid(ntheta);
  annulus::FieldAccumulator acc(grid, false, 5);
  for (int s = 0; s < samples; ++s) acc.commit_sample(acc.empty_sums());
  const annulus::FieldFileSettings settings;
  std::mt19937_64 rng(9090);
  double fresh = 0.0, frozen = 0.0;
  int pooled = 0;
  for (int t = 0; t < trials; ++t) {
    std::vector<double> fresh_counts(ntheta, 0.0);
    for (int s = 0; s < samples; ++s) {
      const std::vector<double> c = random_grains(grid, n, Mode{1, 0.0, 0.0}, rng);
      for (int k = 0; k < ntheta; ++k) fresh_counts[k] += c[k];
    }
    std::vector<double> frozen_counts = random_grains(grid, n, Mode{1, 0.0, 0.0}, rng);
    for (double &c : frozen_counts) c *= samples;
    const auto a = annulus::analyse_fields(acc, settings, fresh_counts);
    const auto b = annulus::analyse_fields(acc, settings, frozen_counts);
    ASSERT_EQ(a.mode_floor_independent.size(), static_cast<std::size_t>(ntheta / 2 + 1));
    EXPECT_EQ(a.mode_floor_independent[0], 0.0);
    for (int m = 1; m < ntheta / 2; ++m) {
      EXPECT_NEAR(a.mode_floor_independent[m], random_mode_amplitude(n * samples, m, ntheta),
                  1e-12);
      EXPECT_NEAR(b.mode_floor_one_sample[m], random_mode_amplitude(n, m, ntheta), 1e-12);
      fresh += a.mode_amplitudes[m] / a.mode_floor_independent[m];
      frozen += b.mode_amplitudes[m] / b.mode_floor_one_sample[m];
      ++pooled;
    }
  }
  EXPECT_NEAR(fresh / pooled, 1.0, 5.0 * 0.523 / std::sqrt(pooled));
  EXPECT_NEAR(frozen / pooled, 1.0, 5.0 * 0.523 / std::sqrt(pooled));
}
