// Time-averaged fields on the (r, z) grid (docs/physics.rst section 6): packing
// fraction, mean velocities, second-moment and fluctuation temperatures,
// number fluxes, block-averaged standard errors and the 1D profiles.
//
// Conventions of annulus_fields.h: T_k = (1/2) m <v_k^2> per component (the
// study's second moment, docs/physics.rst section 6), so a Maxwellian whose Cartesian
// components have variance s^2 has T_k = m s^2 / 2 in every component
// (section 7 writes T = m <c_x^2>, twice this). Reduced units: sigma = 1,
// grain radius a = 1/2, m = 1.
//
// Statistical tests use independent samples with fixed seeds; their
// tolerances are multiples of the measured block standard errors chosen so
// that a correct implementation fails with a probability below ~1e-3 for
// any seed (stated at each test), while the errors they guard against
// (centre-counting bias at walls, wrong weights or bin volumes, temperatures
// about the wrong mean, errors off by the block count) are many sigma.
#include "annulus_fields.h"
#include "annulus_quadrature.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <vector>

using annulus::BinField;
using annulus::BinStatistics;
using annulus::COMP_R;
using annulus::COMP_THETA;
using annulus::COMP_X;
using annulus::COMP_Z;
using annulus::CylindricalGrid;
using annulus::FieldAccumulator;
using annulus::Grain;
using annulus::GridSpec;
using annulus::SampleSums;

namespace {

constexpr double kPi = 3.14159265358979323846264338327950288;
constexpr double kA = 0.5;    // grain radius
constexpr double kMass = 1.0;
const double kGrainVolume = 4.0 / 3.0 * kPi * kA * kA * kA;

// Uniform position in the annular region [r1, r2] x [z1, z2] (area-uniform in r).
struct Region {
  double r1, r2, z1, z2;
  double volume() const { return kPi * (r2 * r2 - r1 * r1) * (z2 - z1); }
};

Grain random_grain(const Region &reg, std::mt19937_64 &rng)
{
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double r = std::sqrt(reg.r1 * reg.r1 + u(rng) * (reg.r2 * reg.r2 - reg.r1 * reg.r1));
  const double th = 2.0 * kPi * u(rng);
  Grain g{};
  g.x = r * std::cos(th);
  g.y = r * std::sin(th);
  g.z = reg.z1 + (reg.z2 - reg.z1) * u(rng);
  g.mass = kMass;
  g.radius = kA;
  return g;
}

std::vector<Grain> random_grains(const Region &reg, int n, std::mt19937_64 &rng)
{
  std::vector<Grain> out(n);
  for (auto &g : out) g = random_grain(reg, rng);
  return out;
}

void commit(FieldAccumulator &acc, const std::vector<Grain> &grains)
{
  SampleSums sums;
  acc.add_grains(grains, sums);
  acc.commit_sample(sums);
}

// Collects z-scores (value - expected) / error and checks their
// distribution. Every statistical test here uses 100 (or more) blocks of
// independent samples, so a z-score is a t statistic with >= 99 degrees of
// freedom: P(|t| > 3) = 0.0034, P(|t| > 5.5) = 3e-7, E t^2 = 1.02 and
// Var t^2 = 2.15. The checks, each failing a correct code with probability
// ~1e-5 or less:
// - every |z| < 5.5 (a union bound: holds however the values correlate);
// - at most k values beyond 3, k the larger of 5% of N and the count that
//   Binomial(N, 0.0034) exceeds with probability < 1e-5;
// - for N >= 30 independent values (bins of centre counting; overlap
//   weighting correlates neighbouring bins, several quantities of one bin
//   correlate too) the mean of z^2 within 1.02 -4 / +6 standard deviations
//   sqrt(2.15 / N) (wider above: the tail is heavy). Measured over 150 seeds
//   its spread matches sqrt(2.15 / N) for those sets, and is up to twice
//   that for the correlated ones.
struct ZScores {
  explicit ZScores(bool independent_values = false) : independent(independent_values) {}
  bool independent;
  std::vector<double> z;
  void add(double value, const BinField &f)
  {
    ASSERT_TRUE(std::isfinite(f.error) && f.error > 0.0) << "error " << f.error;
    z.push_back((f.value - value) / f.error);
  }
  static int allowed_beyond_3(int n)
  {
    const double p = 0.0034;
    double term = std::pow(1.0 - p, n), tail = 1.0;    // P(X = k), P(X > k - 1)
    int k = 0;
    for (; k < n; ++k) {
      tail -= term;    // now P(X > k)
      if (tail < 1e-5) break;
      term *= (n - k) * p / ((k + 1) * (1.0 - p));
    }
    return std::max(k, static_cast<int>(0.05 * n));
  }
  void check() const
  {
    ASSERT_FALSE(z.empty());
    const int n = static_cast<int>(z.size());
    int beyond = 0;
    double worst = 0.0, sum2 = 0.0;
    for (double v : z) {
      beyond += std::fabs(v) > 3.0;
      worst = std::max(worst, std::fabs(v));
      sum2 += v * v;
    }
    EXPECT_LT(worst, 5.5);
    EXPECT_LE(beyond, allowed_beyond_3(n)) << "of " << n;
    if (independent && n >= 30) {
      const double mean2 = sum2 / n, sd = std::sqrt(2.15 / n);
      EXPECT_GT(mean2, 1.02 - 4.0 * sd);
      EXPECT_LT(mean2, 1.02 + 6.0 * sd);
    }
  }
};

// Gauss-Legendre rule on [0, 1].
struct Gauss {
  std::vector<double> x, w;
  explicit Gauss(int n)
  {
    const annulus::GaussLegendre rule = annulus::gauss_legendre(n);
    x = rule.node;
    w = rule.weight;
  }
};

// The test's own centre-counting bin of a point (independent of locate()).
int own_bin(const CylindricalGrid &g, double x, double y, double z)
{
  const double r = std::sqrt(x * x + y * y);
  const int ir = static_cast<int>(std::floor((r - g.spec().r_lo) / g.dr()));
  const int iz = static_cast<int>(std::floor((z - g.spec().z_lo) / g.dz()));
  if (ir < 0 || ir >= g.nr() || iz < 0 || iz >= g.nz()) return -1;
  return g.bin(ir, iz);
}

}    // namespace

// ---------------------------------------------------------------------------
// Packing fraction of an ideal gas (uniform random centres, grains may
// overlap each other; no dynamics).

TEST(Fields, UniformGasEveryBinMatchesTheGlobalPackingFraction)
{
  // Centres uniform over the whole grid volume: with centre counting every
  // bin's expected eta is the global N V_grain / V_grid exactly (the centre
  // density is uniform and V_bin is the exact annular volume). 400 samples
  // in 100 blocks, 110 bins (z-score checks: see ZScores).
  const Region reg{3.5, 14.5, 0.0, 10.0};
  const CylindricalGrid grid(GridSpec{3.5, 14.5, 11, 0.0, 10.0, 10});
  FieldAccumulator acc(grid, false, 4);
  std::mt19937_64 rng(101);
  const int n = 400;
  for (int s = 0; s < 400; ++s) commit(acc, random_grains(reg, n, rng));
  const double global = n * kGrainVolume / reg.volume();
  const auto st = acc.statistics();
  ZScores z(true);
  double volume_sum = 0.0;
  for (int b = 0; b < grid.nbins(); ++b) {
    z.add(global, st[b].eta);
    volume_sum += st[b].eta.value * grid.bin_volume(b);
  }
  z.check();
  // every centre is in some bin: the eta V_bin add up to N V_grain exactly
  EXPECT_NEAR(volume_sum, n * kGrainVolume, 1e-12 * n * kGrainVolume);
}

TEST(Fields, UniformGasWallBinsOverlapWeightingIsTheLocalVolumeFraction)
{
  // Centres uniform in the region accessible to them, r in [R_i + a, R_o - a]
  // and z in [a, H - a] (centre density n_c); the grid bins the whole annulus
  // [R_i, R_o] x [0, H] with bins a wide.
  //
  // What "agree" means: the true local volume fraction at a point x is
  // n_c |B_a(x) intersected with A| (A the accessible region): equal to the
  // bulk n_c V_grain farther than 2a from every wall, lower within 2a (the
  // depletion layer), and > 0 even in the layer [0, a] next to a wall where
  // no centre can be. With overlap weighting a bin's expected eta is that
  // local fraction averaged over the bin,
  //   E[eta_b] = (n_c / V_b) int_A |B_a(c) intersected with bin| d^3c,
  // computed here by Gauss-Legendre quadrature over the centre position
  // (r_c, z_c) with weight 2 pi r_c, split where the sphere touches a bin
  // edge (every a here); every bin, walls included, must agree with it.
  // Centre counting estimates n_c V_grain |A intersected with bin| / V_b
  // instead: 0 in the wall layer and the full bulk value in the next one,
  // where the true fraction is ~19% lower (the known wall bias).
  const double ri = 3.5, ro = 7.5, h = 4.0;
  const Region access{ri + kA, ro - kA, kA, h - kA};
  const CylindricalGrid grid(GridSpec{ri, ro, 8, 0.0, h, 8});
  const int n = 100, samples = 1000;
  const double nc = n / access.volume(), bulk = nc * kGrainVolume;

  std::vector<double> expected(grid.nbins(), 0.0);
  {
    const Gauss g(8);
    const double cell = kA;    // kinks of the overlap volumes are at multiples of a
    const int nrc = static_cast<int>(std::lround((access.r2 - access.r1) / cell));
    const int nzc = static_cast<int>(std::lround((access.z2 - access.z1) / cell));
    for (int i = 0; i < nrc; ++i)
      for (std::size_t p = 0; p < g.x.size(); ++p) {
        const double rc = access.r1 + (i + g.x[p]) * cell;
        for (int j = 0; j < nzc; ++j)
          for (std::size_t q = 0; q < g.x.size(); ++q) {
            const double zc = access.z1 + (j + g.x[q]) * cell;
            const double w = g.w[p] * g.w[q] * cell * cell * 2.0 * kPi * rc;
            grid.sphere_overlaps(rc, 0.0, zc, kA, [&](int b, double v) { expected[b] += w * v; });
          }
      }
    double check = 0.0;
    for (int b = 0; b < grid.nbins(); ++b) {
      check += expected[b];
      expected[b] *= nc / grid.bin_volume(b);
    }
    ASSERT_NEAR(check * nc, n * kGrainVolume, 1e-9 * n * kGrainVolume);
  }
  auto centre_expected = [&](int ir, int iz) {
    const double r1 = std::max(grid.r_edge(ir), access.r1),
                 r2 = std::min(grid.r_edge(ir + 1), access.r2);
    const double z1 = std::max(grid.z_edge(iz), access.z1),
                 z2 = std::min(grid.z_edge(iz + 1), access.z2);
    if (r2 <= r1 || z2 <= z1) return 0.0;
    return nc * kGrainVolume * kPi * (r2 * r2 - r1 * r1) * (z2 - z1) /
           grid.bin_volume(grid.bin(ir, iz));
  };

  FieldAccumulator overlap(grid, true, 10), centre(grid, false, 10);
  std::mt19937_64 rng(202);
  double total_volume = 0.0;
  for (int s = 0; s < samples; ++s) {
    const auto grains = random_grains(access, n, rng);
    SampleSums so, sc;
    overlap.add_grains(grains, so);
    centre.add_grains(grains, sc);
    overlap.commit_sample(so);
    centre.commit_sample(sc);
    for (int b = 0; b < grid.nbins(); ++b)
      total_volume += so.values[b * SampleSums::kPerBin + SampleSums::kVolume];
  }
  // every sphere lies inside the grid: its whole volume is shared out
  EXPECT_NEAR(total_volume, samples * n * kGrainVolume, 1e-10 * samples * n * kGrainVolume);

  const auto so = overlap.statistics(), sc = centre.statistics();
  ZScores z_overlap, z_centre(true);
  double layer1_excess = 0.0, layer1_var = 0.0;
  for (int ir = 0; ir < grid.nr(); ++ir)
    for (int iz = 0; iz < grid.nz(); ++iz) {
      const int b = grid.bin(ir, iz);
      const int layer = std::min({ir, grid.nr() - 1 - ir, iz, grid.nz() - 1 - iz});
      z_overlap.add(expected[b], so[b].eta);
      if (layer == 0) {
        // the wall layer holds no centres: centre counting sees nothing there
        EXPECT_EQ(sc[b].eta.value, 0.0);
        EXPECT_GT(expected[b], 0.02 * bulk);    // ~3.5% in the corners, ~19% along walls
        EXPECT_GT(so[b].eta.value, 10.0 * so[b].eta.error);
      } else {
        z_centre.add(centre_expected(ir, iz), sc[b].eta);
      }
      if (layer == 1) {
        // centre counting overestimates the depleted layer: by ~19% of the
        // bulk, ~6 of its errors per bin, and far more over the layer
        EXPECT_LT(expected[b], 0.9 * bulk);
        EXPECT_GT(sc[b].eta.value - expected[b], 2.0 * sc[b].eta.error)
            << "bin " << ir << ", " << iz;
        layer1_excess += (sc[b].eta.value - expected[b]) * grid.bin_volume(b);
        layer1_var += std::pow(sc[b].eta.error * grid.bin_volume(b), 2);
      }
      if (layer >= 2) {
        EXPECT_NEAR(expected[b], bulk, 1e-6 * bulk);    // away from walls
      }
    }
  // 100 blocks; 64 and 36 bins
  z_overlap.check();
  z_centre.check();
  EXPECT_GT(layer1_excess / std::sqrt(layer1_var), 15.0);
}

// ---------------------------------------------------------------------------
// Solid-body flows imposed on the velocities

namespace {

using Flow = std::function<void(Grain &)>;

FieldAccumulator run_flow(const CylindricalGrid &grid, bool overlap, const Flow &flow,
                          std::vector<std::vector<Grain>> *kept = nullptr)
{
  const Region access{grid.spec().r_lo + kA, grid.spec().r_hi - kA, kA, grid.spec().z_hi - kA};
  FieldAccumulator acc(grid, overlap, 2);
  std::mt19937_64 rng(303);
  for (int s = 0; s < 10; ++s) {
    auto grains = random_grains(access, 200, rng);
    for (auto &g : grains) flow(g);
    commit(acc, grains);
    if (kept) kept->push_back(grains);
  }
  return acc;
}

}    // namespace

TEST(Fields, SolidBodyVerticalFlowIsExact)
{
  // v = V z^: every weighting gives v_z = V, T2_z = m V^2 / 2 and zero
  // fluctuation in every component, to round-off (1e-12 relative).
  const CylindricalGrid grid(GridSpec{3.5, 7.5, 4, 0.0, 4.0, 4});
  const double V = 1.7, e = 0.5 * kMass * V * V;
  for (bool overlap : {false, true}) {
    const auto acc = run_flow(grid, overlap, [&](Grain &g) { g.vz = V; });
    const auto st = acc.statistics();
    for (int b = 0; b < grid.nbins(); ++b) {
      ASSERT_GT(st[b].weight_per_sample, 0.0);
      EXPECT_NEAR(st[b].velocity[COMP_Z].value, V, 1e-12 * V);
      EXPECT_NEAR(st[b].velocity[COMP_R].value, 0.0, 1e-15);
      EXPECT_NEAR(st[b].velocity[COMP_THETA].value, 0.0, 1e-15);
      EXPECT_NEAR(st[b].second_moment[COMP_Z].value, e, 1e-12 * e);
      EXPECT_NEAR(st[b].second_moment_iso.value, e, 1e-12 * e);
      for (int k = 0; k < annulus::NUM_COMPONENTS; ++k) {
        EXPECT_NEAR(st[b].fluctuation[k].value, 0.0, 1e-12 * e) << "component " << k;
        if (k != COMP_Z) {
          EXPECT_EQ(st[b].second_moment[k].value, 0.0);
        }
      }
      EXPECT_NEAR(st[b].fluctuation_iso.value, 0.0, 1e-12 * e);
      // j_z = n V with n the grains per sample per volume
      EXPECT_NEAR(st[b].number_flux[COMP_Z].value, st[b].weight_per_sample * V / grid.bin_volume(b),
                  1e-12 * V);
      // identical block values: zero error
      EXPECT_NEAR(st[b].velocity[COMP_Z].error, 0.0, 1e-12 * V);
      EXPECT_NEAR(st[b].fluctuation[COMP_Z].error, 0.0, 1e-12 * e);
    }
  }
}

TEST(Fields, SolidBodyRadialFlowOfUniformSpeedIsExact)
{
  // v = U r^ (uniform speed): v_r = U, T2_r = m U^2 / 2, Tf_r = 0 for any
  // weighting. The Cartesian T_x of the study sees the azimuthal variation of
  // the radial direction: T2_x = (m U^2 / 2) <cos^2 theta>, checked against
  // the test's own centre-counting sums, while the fluctuation about the
  // local mean flow, Tf_x = (Tf_r + Tf_theta) / 2, is 0.
  const CylindricalGrid grid(GridSpec{3.5, 7.5, 4, 0.0, 4.0, 4});
  const double U = -0.8, e = 0.5 * kMass * U * U;
  auto flow = [&](Grain &g) {
    const double r = std::hypot(g.x, g.y);
    g.vx = U * g.x / r;
    g.vy = U * g.y / r;
  };
  for (bool overlap : {false, true}) {
    std::vector<std::vector<Grain>> kept;
    const auto acc = run_flow(grid, overlap, flow, &kept);
    const auto st = acc.statistics();
    std::vector<double> w(grid.nbins(), 0.0), cos2(grid.nbins(), 0.0);
    for (const auto &sample : kept)
      for (const auto &g : sample) {
        const int b = own_bin(grid, g.x, g.y, g.z);
        w[b] += 1.0;
        cos2[b] += g.x * g.x / (g.x * g.x + g.y * g.y);
      }
    for (int b = 0; b < grid.nbins(); ++b) {
      EXPECT_NEAR(st[b].velocity[COMP_R].value, U, 1e-12);
      EXPECT_NEAR(st[b].velocity[COMP_THETA].value, 0.0, 1e-12);
      EXPECT_NEAR(st[b].second_moment[COMP_R].value, e, 1e-12 * e);
      EXPECT_NEAR(st[b].fluctuation[COMP_R].value, 0.0, 1e-12 * e);
      EXPECT_NEAR(st[b].second_moment[COMP_THETA].value, 0.0, 1e-12 * e);
      EXPECT_NEAR(st[b].fluctuation[COMP_THETA].value, 0.0, 1e-12 * e);
      EXPECT_NEAR(st[b].fluctuation[COMP_X].value, 0.0, 1e-12 * e);
      if (!overlap) {
        EXPECT_NEAR(st[b].second_moment[COMP_X].value, e * cos2[b] / w[b], 1e-12 * e);
      }
    }
  }
}

TEST(Fields, SolidBodyRotation)
{
  // v = Omega z^ x r: v_r = 0 and v_theta = Omega r for every grain. A bin's
  // mean v_theta is Omega times the weighted mean radius of its grains, and
  // Tf_theta = (m Omega^2 / 2) Var_w(r), zero only up to the spread of r in
  // the bin, at most (m Omega^2 / 2)(dr / 2)^2: with centre counting both are
  // checked exactly against the test's own sums of the grains, together with
  // T2_theta = (m Omega^2 / 2) <r^2> and the Cartesian T2_x = (m Omega^2 / 2) <y^2>.
  // (Round-off: Tf_theta is a difference of terms ~(R_o / dr)^2 = 60 times
  // larger, so 1e-12 of T2_theta.) With overlap weighting the grains' weights
  // are fractional, so the mean radius is only bounded by the bin's reach
  // [r1 - a, r2 + a]; v_r, v_z and their fluctuations stay exactly zero.
  const CylindricalGrid grid(GridSpec{3.5, 7.5, 4, 0.0, 4.0, 4});
  const double omega = 0.37, e = 0.5 * kMass * omega * omega;
  auto flow = [&](Grain &g) {
    g.vx = -omega * g.y;
    g.vy = omega * g.x;
  };
  for (bool overlap : {false, true}) {
    std::vector<std::vector<Grain>> kept;
    const auto acc = run_flow(grid, overlap, flow, &kept);
    const auto st = acc.statistics();
    std::vector<double> w(grid.nbins(), 0.0), sr(grid.nbins(), 0.0), sr2(grid.nbins(), 0.0),
        sy2(grid.nbins(), 0.0);
    for (const auto &sample : kept)
      for (const auto &g : sample) {
        const int b = own_bin(grid, g.x, g.y, g.z);
        const double r = std::hypot(g.x, g.y);
        w[b] += 1.0;
        sr[b] += r;
        sr2[b] += r * r;
        sy2[b] += g.y * g.y;
      }
    for (int ir = 0; ir < grid.nr(); ++ir)
      for (int iz = 0; iz < grid.nz(); ++iz) {
        const int b = grid.bin(ir, iz);
        const BinStatistics &s = st[b];
        const double scale = e * sr2[b] / w[b];
        EXPECT_NEAR(s.velocity[COMP_R].value, 0.0, 1e-13);
        EXPECT_NEAR(s.velocity[COMP_Z].value, 0.0, 1e-15);
        EXPECT_NEAR(s.fluctuation[COMP_R].value, 0.0, 1e-12 * scale);
        EXPECT_NEAR(s.fluctuation[COMP_Z].value, 0.0, 1e-12 * scale);
        const double mean_r = s.velocity[COMP_THETA].value / omega;
        if (!overlap) {
          const double var_r = sr2[b] / w[b] - (sr[b] / w[b]) * (sr[b] / w[b]);
          EXPECT_NEAR(mean_r, sr[b] / w[b], 1e-13 * grid.r_centre(ir));
          EXPECT_NEAR(s.second_moment[COMP_THETA].value, scale, 1e-12 * scale);
          EXPECT_NEAR(s.fluctuation[COMP_THETA].value, e * var_r, 1e-12 * scale);
          EXPECT_NEAR(s.fluctuation[COMP_X].value, 0.5 * e * var_r, 1e-12 * scale);
          EXPECT_LE(s.fluctuation[COMP_THETA].value, e * 0.25 * grid.dr() * grid.dr());
          EXPECT_NEAR(s.second_moment[COMP_X].value, e * sy2[b] / w[b], 1e-12 * scale);
        } else {
          EXPECT_GT(mean_r, grid.r_edge(ir) - kA);
          EXPECT_LT(mean_r, grid.r_edge(ir + 1) + kA);
          EXPECT_GE(s.fluctuation[COMP_THETA].value, -1e-12 * scale);
          EXPECT_LE(s.fluctuation[COMP_THETA].value, e * std::pow(0.5 * grid.dr() + kA, 2));
        }
      }
  }
}

TEST(Fields, GrainOnTheAxis)
{
  // At r = 0 the radial and azimuthal directions are those of x and y.
  const CylindricalGrid grid(GridSpec{0.0, 2.0, 2, 0.0, 2.0, 1});
  FieldAccumulator acc(grid, false, 1);
  Grain g{0.0, 0.0, 1.0, 0.3, -0.4, 0.5, kMass, kA};
  SampleSums sums = acc.empty_sums();
  acc.add_grain(g, sums);
  acc.commit_sample(sums);
  const auto st = acc.statistics(0.0);
  EXPECT_DOUBLE_EQ(st[0].velocity[COMP_R].value, 0.3);
  EXPECT_DOUBLE_EQ(st[0].velocity[COMP_THETA].value, -0.4);
  EXPECT_DOUBLE_EQ(st[0].velocity[COMP_Z].value, 0.5);
  EXPECT_DOUBLE_EQ(st[0].second_moment[COMP_X].value, 0.5 * 0.09);
}

// ---------------------------------------------------------------------------
// Maxwellian velocities at a known temperature with a superimposed mean flow

namespace {

struct MaxwellCase {
  double T;                 // imposed T_k = m s^2 / 2
  double ur, utheta, uz;    // mean flow in cylindrical components
};

FieldAccumulator run_maxwell(const CylindricalGrid &grid, bool overlap, const MaxwellCase &c,
                             int samples, unsigned seed)
{
  const Region access{grid.spec().r_lo + kA, grid.spec().r_hi - kA, kA, grid.spec().z_hi - kA};
  FieldAccumulator acc(grid, overlap, 2);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, std::sqrt(2.0 * c.T / kMass));
  for (int s = 0; s < samples; ++s) {
    auto grains = random_grains(access, 300, rng);
    for (auto &g : grains) {
      const double r = std::hypot(g.x, g.y), cs = g.x / r, sn = g.y / r;
      g.vx = c.ur * cs - c.utheta * sn + normal(rng);
      g.vy = c.ur * sn + c.utheta * cs + normal(rng);
      g.vz = c.uz + normal(rng);
    }
    commit(acc, grains);
  }
  return acc;
}

}    // namespace

TEST(Fields, MaxwellianWithVerticalMeanFlow)
{
  // Isotropic Maxwellian (T in every Cartesian component, so in r and theta
  // too) plus a uniform mean flow U_z: Tf_k = T for k = r, theta, z, x and
  // T2_z = T + m U_z^2 / 2, the other T2_k = T; T_iso = 2 T_x + T_z gives 3T
  // and 3T + m U_z^2 / 2. 200 samples in 100 blocks, ~25 grains per bin and
  // sample; z-scores of Tf_k, T2_z and v_k over 12 bins (see ZScores), the
  // other second moments and T_iso (nearly copies of those) each within 5.5
  // errors. The block errors of Tf_z are also checked against the Gaussian
  // theory, T sqrt(2 / n) for n grain samples in the bin: the squared ratio
  // is ~chi^2_99 / 99, so each ratio lies in [0.6, 1.4] (P < 1e-8 outside)
  // and their mean square over the 12 bins in 1 +- 0.2 (5 sigma of
  // sqrt(2 / 99 / 12)).
  const CylindricalGrid grid(GridSpec{3.5, 7.5, 4, 0.0, 4.0, 3});
  const MaxwellCase c{0.7, 0.0, 0.0, 1.3};
  const double T = c.T, ez = 0.5 * kMass * c.uz * c.uz;
  for (bool overlap : {false, true}) {
    const auto acc = run_maxwell(grid, overlap, c, 200, overlap ? 11 : 12);
    const auto st = acc.statistics();
    ZScores z;
    double mean_ratio2 = 0.0;
    for (int b = 0; b < grid.nbins(); ++b) {
      const BinStatistics &s = st[b];
      ASSERT_TRUE(s.reliable);
      for (int k = 0; k < annulus::NUM_COMPONENTS; ++k) {
        z.add(T, s.fluctuation[k]);
        const double t2 = k == COMP_Z ? T + ez : T;
        if (k == COMP_Z)
          z.add(t2, s.second_moment[k]);
        else
          EXPECT_NEAR(s.second_moment[k].value, t2, 5.5 * s.second_moment[k].error);
      }
      EXPECT_NEAR(s.fluctuation_iso.value, 3.0 * T, 5.5 * s.fluctuation_iso.error);
      EXPECT_NEAR(s.second_moment_iso.value, 3.0 * T + ez, 5.5 * s.second_moment_iso.error);
      z.add(0.0, s.velocity[COMP_R]);
      z.add(0.0, s.velocity[COMP_THETA]);
      z.add(c.uz, s.velocity[COMP_Z]);
      const BinField &jz = s.number_flux[COMP_Z];
      EXPECT_NEAR(jz.value, c.uz * s.weight_per_sample / grid.bin_volume(b), 5.5 * jz.error);
      if (!overlap) {
        const double n = s.weight_per_sample * acc.samples();
        const double ratio = s.fluctuation[COMP_Z].error / (T * std::sqrt(2.0 / n));
        EXPECT_GT(ratio, 0.6);
        EXPECT_LT(ratio, 1.4);
        mean_ratio2 += ratio * ratio / grid.nbins();
      }
    }
    if (!overlap) {
      EXPECT_NEAR(mean_ratio2, 1.0, 0.2);
    }
    z.check();
  }
}

TEST(Fields, MaxwellianWithCylindricalMeanFlow)
{
  // Mean flow uniform in cylindrical components (U_r, U_theta, U_z): the
  // fluctuation temperatures in r, theta, z are T and the second moments
  // T + m U_k^2 / 2. The Cartesian x component sees the mean flow's
  // direction turn around the azimuth: v_x = U_r cos(theta) - U_theta
  // sin(theta) + c_x averages to 0 over a bin and its second moment is
  // T2_x = T + m (U_r^2 + U_theta^2) / 4 (the study's T_x of an azimuthally
  // averaged bin includes that, and so does T2_iso = 2 T2_x + T2_z), while the
  // fluctuation about the local mean flow is Tf_x = (Tf_r + Tf_theta) / 2 = T.
  // Statistics as above: z-scores of v_k and Tf_k, the rest within 5.5 errors.
  const CylindricalGrid grid(GridSpec{3.5, 7.5, 4, 0.0, 4.0, 3});
  const MaxwellCase c{0.7, 0.4, -0.9, 1.3};
  const double T = c.T, m = kMass;
  const double ex = 0.25 * m * (c.ur * c.ur + c.utheta * c.utheta);
  const double u[3] = {c.ur, c.utheta, c.uz};
  const auto acc = run_maxwell(grid, false, c, 200, 13);
  const auto st = acc.statistics();
  ZScores z;
  for (int b = 0; b < grid.nbins(); ++b) {
    const BinStatistics &s = st[b];
    for (int k = 0; k < 3; ++k) {
      z.add(u[k], s.velocity[k]);
      z.add(T, s.fluctuation[k]);
      const double t2 = T + 0.5 * m * u[k] * u[k];
      EXPECT_NEAR(s.second_moment[k].value, t2, 5.5 * s.second_moment[k].error);
    }
    z.add(T, s.fluctuation[COMP_X]);
    EXPECT_NEAR(s.second_moment[COMP_X].value, T + ex, 5.5 * s.second_moment[COMP_X].error);
    EXPECT_NEAR(s.fluctuation_iso.value, 3.0 * T, 5.5 * s.fluctuation_iso.error);
    const double t2_iso = 3.0 * T + 2.0 * ex + 0.5 * m * c.uz * c.uz;
    EXPECT_NEAR(s.second_moment_iso.value, t2_iso, 5.5 * s.second_moment_iso.error);
  }
  z.check();
}

// ---------------------------------------------------------------------------
// Time averaging over the whole window

TEST(Fields, AlternatingMeanVelocityEntersTheWindowTemperature)
{
  // One bin, the same 10 grains in every snapshot, v_z = +U in even and -U in
  // odd snapshots, no thermal motion. Each snapshot alone has no fluctuation
  // (Tf_z = 0, so the average of per-snapshot temperatures is 0), but over
  // the window the mean velocity is 0 and the fluctuation about it is the
  // whole m U^2 / 2: the window definition counts the alternation as
  // temperature. Blocks of two snapshots see the same, so their error is 0;
  // blocks of one snapshot each have Tf_z = 0, so their errors are 0 too
  // although the window value is m U^2 / 2: block errors only see variations
  // slower than a block.
  const CylindricalGrid grid(GridSpec{3.5, 7.5, 1, 0.0, 4.0, 1});
  const Region access{4.0, 7.0, 0.5, 3.5};
  std::mt19937_64 rng(404);
  auto grains = random_grains(access, 10, rng);
  const double U = 0.9, e = 0.5 * kMass * U * U;
  FieldAccumulator window(grid, false, 2), single(grid, false, 1);
  double per_snapshot_sum = 0.0;
  const int samples = 20;
  for (int s = 0; s < samples; ++s) {
    for (auto &g : grains) g.vz = s % 2 == 0 ? U : -U;
    commit(window, grains);
    commit(single, grains);
    FieldAccumulator snapshot(grid, false, 1);
    commit(snapshot, grains);
    per_snapshot_sum += snapshot.statistics()[0].fluctuation[COMP_Z].value;
  }
  const auto w = window.statistics()[0];
  EXPECT_NEAR(w.velocity[COMP_Z].value, 0.0, 1e-15);
  EXPECT_NEAR(w.fluctuation[COMP_Z].value, e, 1e-12 * e);
  EXPECT_NEAR(w.second_moment[COMP_Z].value, e, 1e-12 * e);
  EXPECT_NEAR(per_snapshot_sum / samples, 0.0, 1e-12 * e);
  EXPECT_NEAR(w.fluctuation[COMP_Z].error, 0.0, 1e-12 * e);
  const auto s1 = single.statistics()[0];
  EXPECT_NEAR(s1.fluctuation[COMP_Z].value, e, 1e-12 * e);
  EXPECT_NEAR(s1.fluctuation[COMP_Z].error, 0.0, 1e-12 * e);
}

TEST(Fields, AlternatingMeanVelocityWithThermalMotion)
{
  // The same with a Maxwellian on top (T per component, 200 grains per
  // snapshot): the window's Tf_z is T + m U^2 / 2 while the mean of the
  // per-snapshot Tf_z is T (1 - 1/N) (the snapshot mean velocity absorbs one
  // degree of freedom of N). Both checked within 5 standard errors (blocks
  // of 2 snapshots for the window; the snapshot values' own scatter for the
  // mean); the two differ by m U^2 / 2, over 100 of those errors.
  const CylindricalGrid grid(GridSpec{3.5, 7.5, 1, 0.0, 4.0, 1});
  const Region access{4.0, 7.0, 0.5, 3.5};
  std::mt19937_64 rng(505);
  const double T = 0.4, U = 0.9, e = 0.5 * kMass * U * U;
  std::normal_distribution<double> normal(0.0, std::sqrt(2.0 * T / kMass));
  const int n = 200, samples = 200;
  FieldAccumulator window(grid, false, 2);
  std::vector<double> per_snapshot;
  for (int s = 0; s < samples; ++s) {
    auto grains = random_grains(access, n, rng);
    for (auto &g : grains) {
      g.vx = normal(rng);
      g.vy = normal(rng);
      g.vz = (s % 2 == 0 ? U : -U) + normal(rng);
    }
    commit(window, grains);
    FieldAccumulator snapshot(grid, false, 1);
    commit(snapshot, grains);
    per_snapshot.push_back(snapshot.statistics()[0].fluctuation[COMP_Z].value);
  }
  const auto w = window.statistics()[0];
  EXPECT_NEAR(w.fluctuation[COMP_Z].value, T + e, 5.0 * w.fluctuation[COMP_Z].error);
  double mean = 0.0, var = 0.0;
  for (double v : per_snapshot) mean += v / samples;
  for (double v : per_snapshot) var += (v - mean) * (v - mean) / (samples - 1);
  EXPECT_NEAR(mean, T * (1.0 - 1.0 / n), 5.0 * std::sqrt(var / samples));
  EXPECT_GT(w.fluctuation[COMP_Z].value - mean, 0.8 * e);
}

// ---------------------------------------------------------------------------
// Block errors

TEST(Fields, BlockErrorsExactSmallCase)
{
  // Blocks of one sample holding 1, 0 and 3 grains of one bin, plus two
  // samples of an incomplete block (not in the errors). eta per block:
  // c {1, 0, 3}, c = V_grain / V_bin: sample standard deviation sqrt(7/3) c,
  // standard error sqrt(7/3) c / sqrt(3) = sqrt(7) c / 3. v_z from the two
  // blocks with grains only: {0.2, (3 * 0.6) / 3} -> error |0.2 - 0.6| / 2.
  const CylindricalGrid grid(GridSpec{1.0, 2.0, 1, 0.0, 1.0, 1});
  FieldAccumulator acc(grid, false, 1);
  auto grain = [](double vz) { return Grain{1.5, 0.0, 0.5, 0.0, 0.0, vz, kMass, kA}; };
  commit(acc, {grain(0.2)});
  auto st = acc.statistics(0.0);
  EXPECT_TRUE(std::isnan(st[0].eta.error));    // one block
  EXPECT_FALSE(st[0].reliable);
  commit(acc, {});
  st = acc.statistics(0.0);
  EXPECT_FALSE(std::isnan(st[0].eta.error));                // two blocks
  EXPECT_TRUE(std::isnan(st[0].velocity[COMP_Z].error));    // only one with grains
  EXPECT_FALSE(st[0].reliable);
  commit(acc, {grain(0.6), grain(0.6), grain(0.6)});
  const double c = kGrainVolume / grid.bin_volume(0);
  st = acc.statistics(0.0);
  EXPECT_EQ(acc.complete_blocks(), 3);
  EXPECT_NEAR(st[0].eta.value, 4.0 / 3.0 * c, 1e-15);
  EXPECT_NEAR(st[0].eta.error, std::sqrt(7.0) / 3.0 * c, 1e-15);
  EXPECT_NEAR(st[0].velocity[COMP_Z].value, (0.2 + 1.8) / 4.0, 1e-15);
  EXPECT_NEAR(st[0].velocity[COMP_Z].error, 0.2, 1e-15);
  EXPECT_TRUE(st[0].reliable);
  EXPECT_FALSE(acc.statistics(4.5)[0].reliable);    // 4 grains < min_weight
  EXPECT_NEAR(st[0].weight_per_sample, 4.0 / 3.0, 1e-15);

  FieldAccumulator blocks_of_two(grid, false, 2);
  for (int s = 0; s < 5; ++s) commit(blocks_of_two, {grain(0.1 * s)});
  EXPECT_EQ(blocks_of_two.samples(), 5);
  EXPECT_EQ(blocks_of_two.complete_blocks(), 2);
  // window over all five samples, error from the two complete blocks
  const auto b2 = blocks_of_two.statistics(0.0)[0];
  EXPECT_NEAR(b2.velocity[COMP_Z].value, 0.2, 1e-15);
  EXPECT_NEAR(b2.velocity[COMP_Z].error, 0.1, 1e-15);    // blocks 0.05 and 0.25

  // an empty bin: velocities and temperatures undefined, eta 0
  const CylindricalGrid two(GridSpec{1.0, 3.0, 2, 0.0, 1.0, 1});
  FieldAccumulator empty(two, false, 1);
  for (int s = 0; s < 3; ++s) commit(empty, {grain(0.1)});
  const auto e = empty.statistics(0.0)[1];
  EXPECT_EQ(e.eta.value, 0.0);
  EXPECT_EQ(e.eta.error, 0.0);
  EXPECT_TRUE(std::isnan(e.velocity[COMP_Z].value));
  EXPECT_TRUE(std::isnan(e.fluctuation[COMP_Z].value));
  EXPECT_TRUE(std::isnan(e.fluctuation[COMP_Z].error));
  EXPECT_FALSE(e.reliable);
}

TEST(Fields, BlockErrorsMatchTheKnownStandardDeviationOfTheMean)
{
  // Independent samples of N centres uniform in the grid: a bin's count is
  // Binomial(N, p), p = V_bin / V_grid, so the standard deviation of the
  // mean eta over S samples is sqrt(N p (1 - p) / S) V_grain / V_bin. With
  // B = 200 blocks a block error estimates it with relative uncertainty
  // 1/sqrt(2 (B - 1)) = 5%: each of the 30 bins within 25% (5 sigma) and
  // the mean of the squared ratios within 1 +- 0.075 (4 sigma of
  // sqrt(2/(B-1)) / sqrt(30) = 1.8%). The mean v_z (Maxwellian, s = 1) has
  // standard error ~ s / sqrt(n_total): squared ratios averaged likewise.
  // Blocks 5 times too short or long, or a missing sqrt(B), fail by far.
  const Region reg{2.0, 5.0, 0.0, 3.0};
  const CylindricalGrid grid(GridSpec{2.0, 5.0, 6, 0.0, 3.0, 5});
  const int n = 200, samples = 2000, spb = 10;
  FieldAccumulator acc(grid, false, spb);
  std::mt19937_64 rng(606);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int s = 0; s < samples; ++s) {
    auto grains = random_grains(reg, n, rng);
    for (auto &g : grains) g.vz = normal(rng);
    commit(acc, grains);
  }
  ASSERT_EQ(acc.complete_blocks(), samples / spb);
  const auto st = acc.statistics();
  double mean_ratio2 = 0.0, mean_ratio2_v = 0.0;
  for (int b = 0; b < grid.nbins(); ++b) {
    const double p = grid.bin_volume(b) / reg.volume();
    const double sd = std::sqrt(n * p * (1.0 - p) / samples) * kGrainVolume / grid.bin_volume(b);
    const double ratio = st[b].eta.error / sd;
    EXPECT_NEAR(ratio, 1.0, 0.25) << "bin " << b;
    mean_ratio2 += ratio * ratio / grid.nbins();
    const double sd_v = 1.0 / std::sqrt(st[b].weight_per_sample * samples);
    mean_ratio2_v += std::pow(st[b].velocity[COMP_Z].error / sd_v, 2) / grid.nbins();
  }
  EXPECT_NEAR(mean_ratio2, 1.0, 0.075);
  EXPECT_NEAR(mean_ratio2_v, 1.0, 0.075);
}

// ---------------------------------------------------------------------------
// Profiles

TEST(Fields, PackingFractionProfileOfTheIdealGas)
{
  // Centres uniform in the accessible region, overlap weighting, slabs of
  // a/2 over the whole cross-section. For a centre at height z_c the sphere
  // lies radially inside the cross-section, so its volume in the slab
  // [z1, z2] is Q(z_c) = pi int (a^2 - (z' - z_c)^2) dz' over
  // [z1, z2] and [z_c - a, z_c + a]: the expected eta(z) is
  //   n_c A_access int_a^{H-a} Q(z_c) dz_c / (A_annulus dz),
  // a piecewise polynomial integrated exactly by Gauss-Legendre between its
  // breakpoints z1 +- a, z2 +- a. Independent of sphere_overlaps. 100 blocks,
  // 16 slabs. The profile must also be the volume-weighted mean of the bins'
  // eta, and equal (values and errors) to the eta of a grid with one radial
  // bin fed the same grains.
  const double ri = 3.5, ro = 6.5, h = 4.0;
  const Region access{ri + kA, ro - kA, kA, h - kA};
  const CylindricalGrid grid(GridSpec{ri, ro, 3, 0.0, h, 16}), one(GridSpec{ri, ro, 1, 0.0, h, 16});
  const int n = 60, samples = 1000;
  FieldAccumulator acc(grid, true, 10), acc_one(one, true, 10), centre(grid, false, 10);
  std::mt19937_64 rng(707);
  for (int s = 0; s < samples; ++s) {
    const auto grains = random_grains(access, n, rng);
    commit(acc, grains);
    commit(acc_one, grains);
    commit(centre, grains);
  }
  const auto profile = annulus::packing_fraction_profile(acc);
  const auto profile_cc = annulus::packing_fraction_profile(centre);
  ASSERT_EQ(profile.size(), 16u);
  const double nc = n / access.volume();
  const double area_access = kPi * (access.r2 * access.r2 - access.r1 * access.r1);
  const double area = kPi * (ro * ro - ri * ri);
  const Gauss g(6);
  const auto st = acc.statistics(), st_one = acc_one.statistics();
  ZScores z, z_cc(true);
  for (int iz = 0; iz < grid.nz(); ++iz) {
    const double z1 = grid.z_edge(iz), z2 = grid.z_edge(iz + 1);
    auto q = [&](double zc) {
      const double lo = std::max(z1, zc - kA) - zc, hi = std::min(z2, zc + kA) - zc;
      return hi > lo ? kPi * (kA * kA * (hi - lo) - (hi * hi * hi - lo * lo * lo) / 3.0) : 0.0;
    };
    std::vector<double> br = {access.z1, access.z2, z1 - kA, z1 + kA, z2 - kA, z2 + kA};
    for (double &b : br) b = std::clamp(b, access.z1, access.z2);
    std::sort(br.begin(), br.end());
    double integral = 0.0;
    for (std::size_t i = 0; i + 1 < br.size(); ++i)
      for (std::size_t p = 0; p < g.x.size(); ++p)
        integral += g.w[p] * (br[i + 1] - br[i]) * q(br[i] + (br[i + 1] - br[i]) * g.x[p]);
    const double expected = nc * area_access * integral / (area * grid.dz());
    z.add(expected, profile[iz]);
    // centre counting: the centre density times V_grain where centres can be
    const double cover = std::max(0.0, std::min(z2, access.z2) - std::max(z1, access.z1));
    const double expected_cc = nc * area_access * cover * kGrainVolume / (area * grid.dz());
    if (cover > 0.0)
      z_cc.add(expected_cc, profile_cc[iz]);
    else
      EXPECT_EQ(profile_cc[iz].value, 0.0);

    double weighted = 0.0, volume = 0.0;
    for (int ir = 0; ir < grid.nr(); ++ir) {
      const int b = grid.bin(ir, iz);
      weighted += st[b].eta.value * grid.bin_volume(b);
      volume += grid.bin_volume(b);
    }
    EXPECT_NEAR(profile[iz].value, weighted / volume, 1e-12 * profile[iz].value);
    EXPECT_NEAR(profile[iz].value, st_one[iz].eta.value, 1e-9 * profile[iz].value);
    EXPECT_NEAR(profile[iz].error, st_one[iz].eta.error, 1e-6 * profile[iz].error);
  }
  z.check();
  z_cc.check();
}

TEST(Fields, TemperatureProfileOverAHeightBand)
{
  // Grid 4 x 6 over z in [0, 6]; band [2, 4] holds the bins with centres 2.5
  // and 3.5. Grains in the band: Maxwellian with T(ir) = 0.2 (1 + ir) and a
  // mean v_z of +0.5 in the lower and -0.5 in the upper band bin; outside it
  // T = 5, so a wrong band selection fails by far. The profile is the mean of
  // the band bins' own temperatures weighted by their grain weights W_b,
  //   T_k = sum_b W_b T_k,b / sum_b W_b,
  // checked exactly against statistics() for T2_z and Tf_z; statistically
  // Tf_x = Tf_z = T(ir) (each bin's fluctuation is about its own mean, so the
  // opposite means of the two bins are not temperature) and
  // T2_z = T(ir) + m 0.5^2 / 2, within 5 block errors. A band without bins
  // is NaN.
  const CylindricalGrid grid(GridSpec{3.5, 7.5, 4, 0.0, 6.0, 6});
  const Region access{4.0, 7.0, 0.5, 5.5};
  FieldAccumulator acc(grid, false, 3);
  std::mt19937_64 rng(808);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int s = 0; s < 300; ++s) {
    auto grains = random_grains(access, 200, rng);
    for (auto &g : grains) {
      const int b = own_bin(grid, g.x, g.y, g.z), ir = b % grid.nr(), iz = b / grid.nr();
      const bool band = iz == 2 || iz == 3;
      const double t = band ? 0.2 * (1 + ir) : 5.0, sd = std::sqrt(2.0 * t / kMass);
      g.vx = sd * normal(rng);
      g.vy = sd * normal(rng);
      g.vz = sd * normal(rng) + (band ? (iz == 2 ? 0.5 : -0.5) : 0.0);
    }
    commit(acc, grains);
  }
  const auto st = acc.statistics();
  const auto t2z = annulus::temperature_profile(acc, COMP_Z, false, 2.0, 4.0);
  const auto tfz = annulus::temperature_profile(acc, COMP_Z, true, 2.0, 4.0);
  const auto tfx = annulus::temperature_profile(acc, COMP_X, true, 2.0, 4.0);
  ASSERT_EQ(t2z.size(), 4u);
  for (int ir = 0; ir < grid.nr(); ++ir) {
    double w = 0.0, wt2 = 0.0, wtf = 0.0;
    for (int iz : {2, 3}) {
      const BinStatistics &s = st[grid.bin(ir, iz)];
      w += s.weight_per_sample;
      wt2 += s.weight_per_sample * s.second_moment[COMP_Z].value;
      wtf += s.weight_per_sample * s.fluctuation[COMP_Z].value;
    }
    EXPECT_NEAR(t2z[ir].value, wt2 / w, 1e-12 * t2z[ir].value);
    EXPECT_NEAR(tfz[ir].value, wtf / w, 1e-12 * tfz[ir].value);
    const double t = 0.2 * (1 + ir), ez = 0.5 * kMass * 0.25;
    EXPECT_NEAR(tfx[ir].value, t, 5.0 * tfx[ir].error);
    EXPECT_NEAR(tfz[ir].value, t, 5.0 * tfz[ir].error);
    EXPECT_NEAR(t2z[ir].value, t + ez, 5.0 * t2z[ir].error);
    // and not the fluctuation about the band's mean, which holds ez more
    EXPECT_GT(t2z[ir].value - tfz[ir].value, 0.5 * ez);
  }
  for (const auto &f : annulus::temperature_profile(acc, COMP_Z, true, 2.6, 3.4)) {
    EXPECT_TRUE(std::isnan(f.value));
    EXPECT_TRUE(std::isnan(f.error));
  }
}

// ---------------------------------------------------------------------------
// The adapter's contract: sums, reduction, flux blocks

TEST(Fields, SplitSumsAddUpLikeAnMpiReduction)
{
  // Two "ranks" each add half of the grains; the element-wise sum of their
  // SampleSums (what MPI_Allreduce with MPI_SUM does) committed once gives
  // the same statistics as all grains on one rank (to summation order).
  const CylindricalGrid grid(GridSpec{3.5, 7.5, 4, 0.0, 4.0, 4});
  const Region access{4.0, 7.0, 0.5, 3.5};
  std::mt19937_64 rng(909);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (bool overlap : {false, true}) {
    FieldAccumulator one(grid, overlap, 2), two(grid, overlap, 2);
    for (int s = 0; s < 6; ++s) {
      auto grains = random_grains(access, 100, rng);
      for (auto &g : grains) {
        g.vx = normal(rng);
        g.vy = normal(rng);
        g.vz = normal(rng);
      }
      commit(one, grains);
      const std::vector<Grain> a(grains.begin(), grains.begin() + 50),
          b(grains.begin() + 50, grains.end());
      SampleSums sa = two.empty_sums(), sb;
      sa.values[0] = 123.0;    // add_grains zeroes the sums first
      two.add_grains(a, sa);
      two.add_grains(b, sb);
      for (std::size_t i = 0; i < sa.values.size(); ++i) sa.values[i] += sb.values[i];
      two.commit_sample(sa);
    }
    const auto s1 = one.statistics(), s2 = two.statistics();
    for (int b = 0; b < grid.nbins(); ++b) {
      EXPECT_NEAR(s2[b].eta.value, s1[b].eta.value, 1e-13);
      EXPECT_NEAR(s2[b].fluctuation[COMP_Z].value, s1[b].fluctuation[COMP_Z].value, 1e-12);
      EXPECT_NEAR(s2[b].fluctuation[COMP_X].error, s1[b].fluctuation[COMP_X].error, 1e-12);
      EXPECT_NEAR(s2[b].velocity[COMP_THETA].value, s1[b].velocity[COMP_THETA].value, 1e-13);
    }
  }
}

TEST(Fields, BlockNumberFlux)
{
  // Per complete block, j_k of every bin; their mean over blocks is the
  // window's j_k when the window is whole blocks. A uniform vertical flow U
  // gives j_z = n U per block, and j_r = j_theta = 0.
  const CylindricalGrid grid(GridSpec{3.5, 7.5, 4, 0.0, 4.0, 4});
  const double U = 0.6;
  FieldAccumulator acc(grid, true, 3);
  std::mt19937_64 rng(111);
  const Region access{4.0, 7.0, 0.5, 3.5};
  for (int s = 0; s < 12; ++s) {
    auto grains = random_grains(access, 80, rng);
    for (auto &g : grains) g.vz = U;
    commit(acc, grains);
  }
  const auto jz = acc.block_number_flux(COMP_Z), jr = acc.block_number_flux(COMP_R);
  ASSERT_EQ(jz.size(), 4u);
  const auto st = acc.statistics();
  for (int b = 0; b < grid.nbins(); ++b) {
    double mean = 0.0;
    for (std::size_t k = 0; k < jz.size(); ++k) {
      ASSERT_EQ(jz[k].size(), static_cast<std::size_t>(grid.nbins()));
      const double w = acc.block_sums()[k][b * SampleSums::kPerBin + SampleSums::kWeight];
      EXPECT_NEAR(jz[k][b], w / 3.0 * U / grid.bin_volume(b), 1e-14);
      EXPECT_NEAR(jr[k][b], 0.0, 1e-15);
      mean += jz[k][b] / jz.size();
    }
    EXPECT_NEAR(mean, st[b].number_flux[COMP_Z].value, 1e-14);
  }
  EXPECT_THROW(acc.block_number_flux(COMP_X), std::invalid_argument);
}

TEST(Fields, InvalidUse)
{
  const CylindricalGrid grid(GridSpec{3.5, 7.5, 4, 0.0, 4.0, 4});
  EXPECT_THROW(FieldAccumulator(grid, false, 0), std::invalid_argument);
  FieldAccumulator acc(grid, false, 1);
  SampleSums wrong;
  Grain g{5.0, 0.0, 1.0, 0.0, 0.0, 0.0, kMass, kA};
  EXPECT_THROW(acc.add_grain(g, wrong), std::invalid_argument);
  EXPECT_THROW(acc.commit_sample(wrong), std::invalid_argument);
  // before any sample: everything NaN; reset() forgets the samples
  EXPECT_TRUE(std::isnan(acc.statistics()[0].eta.value));
  commit(acc, {g});
  EXPECT_EQ(acc.samples(), 1);
  acc.reset();
  EXPECT_EQ(acc.samples(), 0);
  EXPECT_EQ(acc.complete_blocks(), 0);
  EXPECT_TRUE(std::isnan(acc.statistics()[0].eta.value));
}
