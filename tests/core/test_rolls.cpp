// Stream function and roll classification (PHYSICS.md section 6; r to the
// right, z up; clockwise = up at the inner wall, down at the outer one).
//
// Exactness: with j_z the volume (r dr dz) average over a bin, the edge
// formula psi(r_{i+1}) = psi(r_i) + j_z (r_{i+1}^2 - r_i^2) / 2 is the
// fundamental theorem of calculus for r j_z = dpsi/dr, so the computed psi on
// the edges equals the exact psi averaged over the row height, to round-off.
// The test integrates j_z with 12-point Gauss-Legendre quadrature per bin
// (the integrand is analytic on scales >> dr, so the quadrature error is far
// below round-off) and compares to kRoundOff = 1e-13 of the amplitude (a sum
// of 22 terms of size ~A, each with a few ulp of error, is good to ~1e-14 A).
//
// Statistics: fields of B blocks with independent Gaussian noise of sigma per
// bin per block; psi on edge k then has standard error
// sigma sqrt(sum_{i<k} w_i^2) / sqrt(B), w_i = (r_{i+1}^2 - r_i^2) / 2.
// The tolerances are stated where they are used, as multiples of the
// standard deviation of the statistic checked.
#include "annulus_field_file.h"
#include "annulus_fields.h"
#include "annulus_quadrature.h"
#include "annulus_rolls.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <functional>
#include <random>
#include <stdexcept>
#include <vector>

using annulus::classify_rolls;
using annulus::CylindricalGrid;
using annulus::GridSpec;
using annulus::roll_class_name;
using annulus::RollClass;
using annulus::RollClassification;
using annulus::stream_function;
using annulus::StreamFunction;

namespace {

constexpr double kPi = 3.14159265358979323846264338327950288;
// The reference cell in reduced units (R_i = 3.5 sigma, R_o = 14.5 sigma).
constexpr double kRi = 3.5;
constexpr double kRo = 14.5;
constexpr double kL = kRo - kRi;
constexpr double kH = 10.0;
constexpr double kRoundOff = 1e-13;

CylindricalGrid make_grid(int nr = 22, int nz = 20)
{
  GridSpec spec;
  spec.r_lo = kRi;
  spec.r_hi = kRo;
  spec.nr = nr;
  spec.z_lo = 0.0;
  spec.z_hi = kH;
  spec.nz = nz;
  return CylindricalGrid(spec);
}

// Gauss-Legendre nodes and weights on [-1, 1].
void gauss_legendre(int n, std::vector<double> &x, std::vector<double> &w)
{
  const annulus::GaussLegendre rule = annulus::gauss_legendre(n);
  x.resize(n);
  w.resize(n);
  for (int i = 0; i < n; ++i) {
    x[i] = 2.0 * rule.node[i] - 1.0;
    w[i] = 2.0 * rule.weight[i];
  }
}

// Integral of f over [a, b] with n-point Gauss-Legendre.
double quad(const std::function<double(double)> &f, double a, double b, int n = 12)
{
  std::vector<double> x, w;
  gauss_legendre(n, x, w);
  double s = 0.0;
  for (int i = 0; i < n; ++i) s += w[i] * f(0.5 * (a + b) + 0.5 * (b - a) * x[i]);
  return 0.5 * (b - a) * s;
}

// A separable flow psi = f(r) g(z), g = sin(pi z / H); j_z = f'(r) g(z) / r.
// Exact bin averages (with weight r dr dz) and the exact edge values of psi
// averaged over each row.
struct SeparableFlow {
  std::function<double(double)> f;
  double g_row(const CylindricalGrid &grid, int iz) const
  {
    const double z1 = grid.z_edge(iz), z2 = grid.z_edge(iz + 1);
    return (std::cos(kPi * z1 / kH) - std::cos(kPi * z2 / kH)) * kH / kPi / (z2 - z1);
  }
  std::vector<double> jz(const CylindricalGrid &grid) const
  {
    std::vector<double> out(grid.nbins());
    for (int iz = 0; iz < grid.nz(); ++iz)
      for (int ir = 0; ir < grid.nr(); ++ir) {
        const double r1 = grid.r_edge(ir), r2 = grid.r_edge(ir + 1);
        out[grid.bin(ir, iz)] = (f(r2) - f(r1)) / (0.5 * (r2 * r2 - r1 * r1)) * g_row(grid, iz);
      }
    return out;
  }
  double psi_edge(const CylindricalGrid &grid, int ir_edge, int iz) const
  {
    return f(grid.r_edge(ir_edge)) * g_row(grid, iz);
  }
  double psi_max(const CylindricalGrid &grid) const
  {
    double m = -HUGE_VAL;
    for (int iz = 0; iz < grid.nz(); ++iz)
      for (int ir = 1; ir < grid.nr(); ++ir) m = std::max(m, psi_edge(grid, ir, iz));
    return m;
  }
  double psi_min(const CylindricalGrid &grid) const
  {
    double m = HUGE_VAL;
    for (int iz = 0; iz < grid.nz(); ++iz)
      for (int ir = 1; ir < grid.nr(); ++ir) m = std::min(m, psi_edge(grid, ir, iz));
    return m;
  }
};

SeparableFlow single_roll(double amplitude)
{
  return {[amplitude](double r) { return amplitude * std::sin(kPi * (r - kRi) / kL); }};
}

// Down at both walls, up in the middle: psi < 0 (amplitude a_in) in the inner
// half, psi > 0 (amplitude a_out) in the outer half.
SeparableFlow double_roll(double a_in, double a_out)
{
  return {[a_in, a_out](double r) {
    const double x = r - kRi, s = std::sin(2.0 * kPi * x / kL);
    return x < 0.5 * kL ? -a_in * s : -a_out * s;
  }};
}

std::vector<std::vector<double>> noisy_blocks(const std::vector<double> &jz, int blocks,
                                              double sigma, std::mt19937_64 &rng)
{
  std::normal_distribution<double> noise(0.0, sigma);
  std::vector<std::vector<double>> out(blocks, jz);
  for (auto &b : out)
    for (double &v : b) v += noise(rng);
  return out;
}

std::vector<double> block_mean(const std::vector<std::vector<double>> &blocks)
{
  std::vector<double> m(blocks.front().size(), 0.0);
  for (const auto &b : blocks)
    for (std::size_t i = 0; i < m.size(); ++i) m[i] += b[i] / blocks.size();
  return m;
}

RollClassification classify_blocks(const CylindricalGrid &grid,
                                   const std::vector<std::vector<double>> &blocks,
                                   double significance = 5.0)
{
  return classify_rolls(grid, stream_function(grid, blocks), block_mean(blocks), significance);
}

// Expected standard error of psi on radial edge k of the block mean.
double psi_standard_error(const CylindricalGrid &grid, int k, double sigma, int blocks)
{
  double s = 0.0;
  for (int i = 0; i < k; ++i) {
    const double r1 = grid.r_edge(i), r2 = grid.r_edge(i + 1);
    const double w = 0.5 * (r2 * r2 - r1 * r1);
    s += w * w;
  }
  return sigma * std::sqrt(s / blocks);
}

// The column with the largest sum over z of j_z (brute force).
double upflow_of(const CylindricalGrid &grid, const std::vector<double> &jz)
{
  int best = 0;
  double best_sum = -HUGE_VAL;
  for (int ir = 0; ir < grid.nr(); ++ir) {
    double s = 0.0;
    for (int iz = 0; iz < grid.nz(); ++iz) s += jz[grid.bin(ir, iz)];
    if (s > best_sum) {
      best_sum = s;
      best = ir;
    }
  }
  return grid.r_centre(best);
}

constexpr int kBlocks = 30;
constexpr double kSigma = 1.0;

}    // namespace

// ---------------------------------------------------------------------------
// Stream function

TEST(StreamFunction, ExactForAnalyticIncompressibleFlow)
{
  // psi = A sin(pi x / L) sin(pi z / H) (1 + c r z), x = r - R_i: not
  // separable, zero on both walls, so the net flux through r_hi vanishes.
  const double A = 7.3, c = 0.3 / (kRo * kH);
  auto psi_exact = [=](double r, double z) {
    return A * std::sin(kPi * (r - kRi) / kL) * std::sin(kPi * z / kH) * (1.0 + c * r * z);
  };
  // r j_z = d psi / dr, differentiated by hand.
  auto r_jz = [=](double r, double z) {
    const double x = r - kRi;
    return A * std::sin(kPi * z / kH) *
           (kPi / kL * std::cos(kPi * x / kL) * (1.0 + c * r * z) + std::sin(kPi * x / kL) * c * z);
  };
  const CylindricalGrid grid = make_grid(22, 15);
  std::vector<double> jz(grid.nbins());
  for (int iz = 0; iz < grid.nz(); ++iz)
    for (int ir = 0; ir < grid.nr(); ++ir) {
      const double r1 = grid.r_edge(ir), r2 = grid.r_edge(ir + 1);
      const double z1 = grid.z_edge(iz), z2 = grid.z_edge(iz + 1);
      const double flux = quad(
          [&](double z) { return quad([&](double r) { return r_jz(r, z); }, r1, r2); }, z1, z2);
      // Volume average with weight r: divide by (r2^2 - r1^2) / 2 dz.
      jz[grid.bin(ir, iz)] = flux / (0.5 * (r2 * r2 - r1 * r1) * (z2 - z1));
    }
  const StreamFunction sf = stream_function(grid, jz);
  ASSERT_EQ(sf.nr_edges, grid.nr() + 1);
  ASSERT_EQ(sf.nz, grid.nz());
  ASSERT_EQ(sf.psi.size(), static_cast<std::size_t>(sf.nr_edges * sf.nz));
  ASSERT_EQ(sf.error.size(), sf.psi.size());
  double worst = 0.0;
  for (int iz = 0; iz < grid.nz(); ++iz) {
    const double z1 = grid.z_edge(iz), z2 = grid.z_edge(iz + 1);
    for (int ir = 0; ir <= grid.nr(); ++ir) {
      const double r = grid.r_edge(ir);
      const double expected = quad([&](double z) { return psi_exact(r, z); }, z1, z2) / (z2 - z1);
      worst = std::max(worst, std::fabs(sf.at(ir, iz) - expected));
      EXPECT_EQ(sf.error_at(ir, iz), 0.0);
    }
    EXPECT_EQ(sf.at(0, iz), 0.0);
  }
  EXPECT_LT(worst, kRoundOff * A);
  // The check has teeth: psi at the row centre instead of the row average
  // differs by far more than round-off.
  const int iz = grid.nz() / 2, ir = grid.nr() / 2;
  EXPECT_GT(std::fabs(sf.at(ir, iz) - psi_exact(grid.r_edge(ir), grid.z_centre(iz))), 1e-4 * A);
}

TEST(StreamFunction, BlockMeanAndStandardError)
{
  // Many independent rows so that the statistics of the errors are sharp.
  const CylindricalGrid grid = make_grid(22, 2000);
  const int blocks = 20;
  const double sigma = 0.5;
  const SeparableFlow flow = single_roll(40.0);
  const std::vector<double> jz = flow.jz(grid);
  std::mt19937_64 rng(12345);
  const auto b = noisy_blocks(jz, blocks, sigma, rng);
  const StreamFunction sf = stream_function(grid, b);
  const StreamFunction of_mean = stream_function(grid, block_mean(b));

  // psi is linear in j_z: the mean of the blocks' psi is the psi of the mean.
  double worst = 0.0, z2 = 0.0, ratio2 = 0.0;
  int count = 0;
  for (int iz = 0; iz < grid.nz(); ++iz) {
    EXPECT_EQ(sf.at(0, iz), 0.0);
    EXPECT_EQ(sf.error_at(0, iz), 0.0);
    for (int ir = 1; ir <= grid.nr(); ++ir) {
      worst = std::max(worst, std::fabs(sf.at(ir, iz) - of_mean.at(ir, iz)));
      const double se = psi_standard_error(grid, ir, sigma, blocks);
      const double z = (sf.at(ir, iz) - flow.psi_edge(grid, ir, iz)) / se;
      z2 += z * z;
      ratio2 += std::pow(sf.error_at(ir, iz) / se, 2);
      ++count;
    }
  }
  EXPECT_LT(worst, kRoundOff * 40.0);
  // Each z is N(0, 1), so <z^2> = 1. The 22 edges of a row are correlated
  // (cumulative sums), the 2000 rows independent: the mean of z^2 over a row
  // has variance <= 2, over all rows <= 2 / 2000, sd <= 0.032; tolerance
  // 0.13 (4 sd).
  EXPECT_NEAR(z2 / count, 1.0, 0.13);
  // s^2 / sigma^2 over B blocks has mean 1 and variance 2 / (B - 1): over
  // 2000 independent rows the mean has sd <= sqrt(2 / 19 / 2000) = 0.0073;
  // tolerance 0.029 (4 sd). Using 1/B instead of 1/(B-1) would be off by 0.05.
  EXPECT_NEAR(ratio2 / count, 1.0, 0.029);
}

TEST(StreamFunction, OneBlockHasUnknownErrors)
{
  const CylindricalGrid grid = make_grid();
  const std::vector<std::vector<double>> one(1, single_roll(10.0).jz(grid));
  const StreamFunction sf = stream_function(grid, one);
  const StreamFunction direct = stream_function(grid, one.front());
  for (std::size_t i = 0; i < sf.psi.size(); ++i) {
    EXPECT_DOUBLE_EQ(sf.psi[i], direct.psi[i]);
    EXPECT_TRUE(std::isnan(sf.error[i]));
  }
  EXPECT_EQ(classify_rolls(grid, sf, one.front()).roll_class, RollClass::Unclear);
}

TEST(StreamFunction, RejectsMismatchedFields)
{
  const CylindricalGrid grid = make_grid();
  EXPECT_THROW(stream_function(grid, std::vector<double>(grid.nbins() - 1)), std::invalid_argument);
  EXPECT_THROW(stream_function(grid, std::vector<std::vector<double>>{}), std::invalid_argument);
  std::vector<std::vector<double>> b(3, std::vector<double>(grid.nbins()));
  b[1].pop_back();
  EXPECT_THROW(stream_function(grid, b), std::invalid_argument);
  const StreamFunction other = stream_function(make_grid(21, 20), std::vector<double>(21 * 20));
  EXPECT_THROW(classify_rolls(grid, other, std::vector<double>(grid.nbins())),
               std::invalid_argument);
  const StreamFunction sf = stream_function(grid, std::vector<double>(grid.nbins()));
  EXPECT_THROW(classify_rolls(grid, sf, std::vector<double>(3)), std::invalid_argument);
}

// ---------------------------------------------------------------------------
// Classification
//
// Grid 22 x 20 (dr = dz = 0.5), B = 30 blocks, noise sigma = 1 per bin and
// block: the standard error of psi at mid-radius is ~2, at r_hi ~5, so a
// roll of amplitude 100 stands 20-50 errors clear of the threshold of 5.

TEST(Rolls, ClassNames)
{
  EXPECT_STREQ(roll_class_name(RollClass::Unclear), "unclear");
  EXPECT_STREQ(roll_class_name(RollClass::Clockwise), "clockwise");
  EXPECT_STREQ(roll_class_name(RollClass::Counterclockwise), "counterclockwise");
  EXPECT_STREQ(roll_class_name(RollClass::Double), "double");
  EXPECT_STREQ(roll_class_name(static_cast<RollClass>(17)), "unclear");
}

TEST(Rolls, CellsSitOnEdgesAndRowCentres)
{
  // Noise-free fields with unit errors put in by hand: the extrema are
  // unique, on radial edges (r) and at row centres (z). nz = 21 puts a row
  // centre at H/2; the edge 11 of 22 is at R_i + L/2.
  const CylindricalGrid grid = make_grid(22, 21);
  for (double amplitude : {100.0, -100.0}) {
    const std::vector<double> jz = single_roll(amplitude).jz(grid);
    StreamFunction sf = stream_function(grid, jz);
    sf.error.assign(sf.psi.size(), 1.0);
    const RollClassification c = classify_rolls(grid, sf, jz);
    const annulus::RollCell &cell = amplitude > 0 ? c.positive : c.negative;
    EXPECT_EQ(c.roll_class, amplitude > 0 ? RollClass::Clockwise : RollClass::Counterclockwise);
    EXPECT_NEAR(cell.r, kRi + 0.5 * kL, 1e-12);
    EXPECT_NEAR(cell.z, 0.5 * kH, 1e-12);
    EXPECT_DOUBLE_EQ(cell.psi, sf.at(11, 10));
    EXPECT_EQ(cell.error, 1.0);
    EXPECT_DOUBLE_EQ(c.strength, sf.at(11, 10));
  }
  // Double roll: the extrema of sin(2 pi x / L) at x = L/4, 3L/4 fall
  // between edges; with nr = 44 (dr = 0.25) they are the edges 11 and 33.
  const CylindricalGrid fine = make_grid(44, 21);
  const std::vector<double> jz = double_roll(60.0, 100.0).jz(fine);
  StreamFunction sf = stream_function(fine, jz);
  sf.error.assign(sf.psi.size(), 1.0);
  const RollClassification c = classify_rolls(fine, sf, jz);
  EXPECT_EQ(c.roll_class, RollClass::Double);
  EXPECT_NEAR(c.negative.r, kRi + 0.25 * kL, 1e-12);
  EXPECT_NEAR(c.positive.r, kRi + 0.75 * kL, 1e-12);
  EXPECT_NEAR(c.negative.z, 0.5 * kH, 1e-12);
  EXPECT_DOUBLE_EQ(c.negative.psi, sf.at(11, 10));
  EXPECT_DOUBLE_EQ(c.positive.psi, sf.at(33, 10));
  EXPECT_DOUBLE_EQ(c.strength, -sf.at(11, 10));
}

TEST(Rolls, CellMustHaveItsSign)
{
  // A uniform up-flux (not mass conserving; a check of the rule only): psi
  // grows from r_lo, so the smallest interior psi is positive and must not
  // count as a negative cell, which would make this a "double" roll.
  const CylindricalGrid grid = make_grid();
  const std::vector<double> up(grid.nbins(), 1.0);
  StreamFunction sf = stream_function(grid, up);
  sf.error.assign(sf.psi.size(), 0.01);
  const RollClassification c = classify_rolls(grid, sf, up);
  EXPECT_GT(c.negative.psi, 0.0);
  EXPECT_FALSE(c.negative.significant);
  EXPECT_EQ(c.roll_class, RollClass::Clockwise);
  // And the same with the flux reversed.
  const std::vector<double> down(grid.nbins(), -1.0);
  sf = stream_function(grid, down);
  sf.error.assign(sf.psi.size(), 0.01);
  const RollClassification d = classify_rolls(grid, sf, down);
  EXPECT_LT(d.positive.psi, 0.0);
  EXPECT_FALSE(d.positive.significant);
  EXPECT_EQ(d.roll_class, RollClass::Counterclockwise);
}

TEST(Rolls, NoisyClockwiseRoll)
{
  const CylindricalGrid grid = make_grid();
  const SeparableFlow flow = single_roll(100.0);
  const std::vector<double> jz = flow.jz(grid);
  std::mt19937_64 rng(1);
  const RollClassification c = classify_blocks(grid, noisy_blocks(jz, kBlocks, kSigma, rng));
  EXPECT_EQ(c.roll_class, RollClass::Clockwise);
  EXPECT_DOUBLE_EQ(c.significance, 5.0);
  EXPECT_TRUE(c.positive.significant);
  EXPECT_FALSE(c.negative.significant);
  // Strength = the positive cell's psi: the exact maximum up to noise. The
  // noisy maximum is biased up by at most the largest noise among the
  // near-maximal edges, well inside 5 errors.
  EXPECT_GT(c.strength, 0.0);
  EXPECT_DOUBLE_EQ(c.strength, c.positive.psi);
  EXPECT_DOUBLE_EQ(c.strength_error, c.positive.error);
  EXPECT_NEAR(c.strength, flow.psi_max(grid), 5.0 * c.strength_error);
  // The error is the expected standard error at that edge within the
  // scatter of a 30-block estimate (relative sd 1/sqrt(58) = 0.13; 4 sd).
  const int k = static_cast<int>(std::lround((c.positive.r - kRi) / grid.dr()));
  EXPECT_NEAR(c.strength_error / psi_standard_error(grid, k, kSigma, kBlocks), 1.0, 0.52);
  // The cell centre: psi is flat at its maximum (it drops by 4% of A two bins
  // away, 2 errors), so the noisy extremum lies within 2 bins of (R_i + L/2,
  // H/2).
  EXPECT_NEAR(c.positive.r, kRi + 0.5 * kL, 2.0 * grid.dr() + 1e-12);
  EXPECT_NEAR(c.positive.z, 0.5 * kH, 2.0 * grid.dz() + 1e-12);
  // Up-flow at the inner wall: the column flux, prop. to cos(pi x / L) / r,
  // falls steeply outwards (48.3 for the innermost column, 41.8 for the
  // next), against a column noise of 0.41.
  EXPECT_DOUBLE_EQ(upflow_of(grid, jz), grid.r_centre(0));
  EXPECT_DOUBLE_EQ(c.upflow_radius, grid.r_centre(0));
}

TEST(Rolls, NoisyCounterclockwiseRoll)
{
  const CylindricalGrid grid = make_grid();
  const SeparableFlow flow = single_roll(-100.0);
  const std::vector<double> jz = flow.jz(grid);
  std::mt19937_64 rng(2);
  const RollClassification c = classify_blocks(grid, noisy_blocks(jz, kBlocks, kSigma, rng));
  EXPECT_EQ(c.roll_class, RollClass::Counterclockwise);
  EXPECT_FALSE(c.positive.significant);
  EXPECT_TRUE(c.negative.significant);
  EXPECT_LT(c.strength, 0.0);
  EXPECT_DOUBLE_EQ(c.strength, c.negative.psi);
  EXPECT_DOUBLE_EQ(c.strength_error, c.negative.error);
  EXPECT_NEAR(c.strength, flow.psi_min(grid), 5.0 * c.strength_error);
  EXPECT_NEAR(c.negative.r, kRi + 0.5 * kL, 2.0 * grid.dr() + 1e-12);
  EXPECT_NEAR(c.negative.z, 0.5 * kH, 2.0 * grid.dz() + 1e-12);
  // Up-flow near the outer wall. The column flux, prop. to
  // -cos(pi x / L) / r, peaks at r = 13.75 (12.91) but is flat there: 12.85,
  // 12.72 and 12.51 at 13.25, 14.25 and 12.75, 11.87 at 12.25, 10.93 at
  // 11.75; the column noise is 0.41. The noisy maximum is among the outer
  // five columns (the sixth is 4.8 noise sd below the peak).
  EXPECT_DOUBLE_EQ(upflow_of(grid, jz), grid.r_centre(grid.nr() - 2));
  EXPECT_GE(c.upflow_radius, grid.r_centre(grid.nr() - 5));
}

TEST(Rolls, NoisyDoubleRoll)
{
  const CylindricalGrid grid = make_grid();
  // Inner (negative) cell weaker than the outer (positive) one.
  const SeparableFlow flow = double_roll(60.0, 100.0);
  const std::vector<double> jz = flow.jz(grid);
  std::mt19937_64 rng(3);
  const RollClassification c = classify_blocks(grid, noisy_blocks(jz, kBlocks, kSigma, rng));
  EXPECT_EQ(c.roll_class, RollClass::Double);
  EXPECT_TRUE(c.positive.significant);
  EXPECT_TRUE(c.negative.significant);
  // Cells at R_i + L/4 (negative) and R_i + 3L/4 (positive), within 2 bins
  // (psi drops by 8% two bins from the maximum of sin(2 pi x / L)).
  EXPECT_NEAR(c.negative.r, kRi + 0.25 * kL, 2.0 * grid.dr() + 1e-12);
  EXPECT_NEAR(c.positive.r, kRi + 0.75 * kL, 2.0 * grid.dr() + 1e-12);
  EXPECT_NEAR(c.negative.z, 0.5 * kH, 2.0 * grid.dz() + 1e-12);
  EXPECT_NEAR(c.positive.z, 0.5 * kH, 2.0 * grid.dz() + 1e-12);
  // Strength: the weaker (inner) cell's magnitude, > 0.
  EXPECT_GT(c.strength, 0.0);
  EXPECT_DOUBLE_EQ(c.strength, -c.negative.psi);
  EXPECT_DOUBLE_EQ(c.strength_error, c.negative.error);
  EXPECT_NEAR(c.strength, -flow.psi_min(grid), 5.0 * c.strength_error);
  // Up-flow in between: the column just outside mid-radius (r = 9.25)
  // carries 38.8 against 33.8 for the next one and 24.6 for the one inside,
  // with a column noise of 0.41.
  EXPECT_DOUBLE_EQ(upflow_of(grid, jz), kRi + 0.5 * kL + 0.5 * grid.dr());
  EXPECT_DOUBLE_EQ(c.upflow_radius, kRi + 0.5 * kL + 0.5 * grid.dr());
}

TEST(Rolls, InvertedDoubleRollIsUnclear)
{
  // Up at both walls, down in between: both cells significant but the
  // positive one inside; not a roll pattern of the convention.
  const CylindricalGrid grid = make_grid();
  const SeparableFlow flow = double_roll(-100.0, -100.0);
  std::mt19937_64 rng(4);
  const RollClassification c =
      classify_blocks(grid, noisy_blocks(flow.jz(grid), kBlocks, kSigma, rng));
  EXPECT_TRUE(c.positive.significant);
  EXPECT_TRUE(c.negative.significant);
  EXPECT_LT(c.positive.r, c.negative.r);
  EXPECT_EQ(c.roll_class, RollClass::Unclear);
  EXPECT_EQ(c.strength, 0.0);
  EXPECT_EQ(c.strength_error, 0.0);
}

TEST(Rolls, WeakRollBelowThresholdIsUnclear)
{
  // Amplitude 3 with errors ~2 at mid-radius: psi / error ~ 1.5 < 5. The
  // extremum still picks up noise (the noise-only maximum is ~3 errors), so
  // such a roll is occasionally called: measured 1.1% of 10000 seeds.
  // Allow 3% of 1000 (expected 11, Poisson P(>= 30) ~ 1e-6).
  const CylindricalGrid grid = make_grid();
  const SeparableFlow flow = single_roll(3.0);
  const std::vector<double> jz = flow.jz(grid);
  std::mt19937_64 rng(5);
  const int trials = 1000;
  int called = 0, positive_psi = 0;
  for (int t = 0; t < trials; ++t) {
    const RollClassification weak = classify_blocks(grid, noisy_blocks(jz, kBlocks, kSigma, rng));
    if (weak.roll_class != RollClass::Unclear) {
      ++called;
    } else {
      EXPECT_EQ(weak.strength, 0.0);
      EXPECT_EQ(weak.strength_error, 0.0);
    }
    if (weak.positive.psi > 0.0) ++positive_psi;
  }
  std::printf("weak roll (psi / error ~ 1.5), %d trials: called %d\n", trials, called);
  EXPECT_LE(called, trials * 3 / 100);
  EXPECT_EQ(positive_psi, trials);
  // The same roll with ten times less noise (psi / error ~ 15) is always
  // found: missing it needs a 10-sd fluctuation.
  for (int t = 0; t < 100; ++t) {
    const RollClassification clear =
        classify_blocks(grid, noisy_blocks(jz, kBlocks, 0.1 * kSigma, rng));
    EXPECT_EQ(clear.roll_class, RollClass::Clockwise);
    EXPECT_NEAR(clear.strength, flow.psi_max(grid), 5.0 * clear.strength_error);
  }
}

TEST(Rolls, NeedsBlockErrors)
{
  // A strong roll from a single field (errors 0) cannot be judged.
  const CylindricalGrid grid = make_grid();
  const std::vector<double> jz = single_roll(100.0).jz(grid);
  const RollClassification c = classify_rolls(grid, stream_function(grid, jz), jz);
  EXPECT_EQ(c.roll_class, RollClass::Unclear);
  EXPECT_FALSE(c.positive.significant);
  EXPECT_GT(c.positive.psi, 90.0);
  EXPECT_EQ(c.strength, 0.0);
  // The up-flow radius is still reported.
  EXPECT_DOUBLE_EQ(c.upflow_radius, grid.r_centre(0));
}

TEST(Rolls, SingleRadialBinIsUnclear)
{
  // nr = 1 has no interior edge.
  const CylindricalGrid grid = make_grid(1, 20);
  std::mt19937_64 rng(6);
  const auto b = noisy_blocks(std::vector<double>(grid.nbins(), 50.0), kBlocks, kSigma, rng);
  const RollClassification c = classify_blocks(grid, b);
  EXPECT_EQ(c.roll_class, RollClass::Unclear);
  EXPECT_DOUBLE_EQ(c.upflow_radius, grid.r_centre(0));
}

TEST(Rolls, NoiseOnlyFalsePositiveRate)
{
  // Pure noise over many seeds. At the default significance of 5 false
  // classifications must be rare; at 2 they must be common (the test would
  // notice a classifier that never fires).
  const CylindricalGrid grid = make_grid();
  const std::vector<double> zero(grid.nbins(), 0.0);
  const int trials = 4000;
  int false_at_5 = 0, false_at_3 = 0, false_at_2 = 0;
  std::mt19937_64 rng(20240601);
  for (int t = 0; t < trials; ++t) {
    const auto b = noisy_blocks(zero, kBlocks, kSigma, rng);
    const StreamFunction sf = stream_function(grid, b);
    const std::vector<double> mean = block_mean(b);
    if (classify_rolls(grid, sf, mean, 5.0).roll_class != RollClass::Unclear) ++false_at_5;
    if (classify_rolls(grid, sf, mean, 3.0).roll_class != RollClass::Unclear) ++false_at_3;
    if (classify_rolls(grid, sf, mean, 2.0).roll_class != RollClass::Unclear) ++false_at_2;
  }
  RecordProperty("false_positives_at_5", false_at_5);
  RecordProperty("false_positives_at_3", false_at_3);
  RecordProperty("false_positives_at_2", false_at_2);
  std::printf("noise only, %d trials: not unclear %d at 5 sigma, %d at 3, %d at 2\n", trials,
              false_at_5, false_at_3, false_at_2);
  // The extremum of psi is typically ~3 of its errors, and psi / error is a
  // Student t on 29 degrees of freedom, whose tail at 5 is ~40 times the
  // Gaussian one. Measured on this grid with 240000 seeds: 0.146% +- 0.008%
  // (0.48% with 20 blocks, 0.06% with 50). Allow 0.5%: 20 in 4000 (the
  // expected count is 6, Poisson P(>= 20) ~ 1e-5).
  EXPECT_LE(false_at_5, trials / 200);
  EXPECT_GT(false_at_2, trials / 5);
}

TEST(Rolls, UnreliableBinsNeitherMakeNorHideACell)
{
  // A clear clockwise roll plus, in three bins of the top row near the inner
  // wall, a strong steady down- and up-flow such as a handful of grains can
  // leave in sparse bins (constant over the blocks, so its block error is
  // small). Seen everywhere it makes a significant negative cell nearer the
  // inner wall than the positive one: a false double roll. With those bins
  // marked unusable (fix annulus/ave passes the bins' reliability) the roll
  // is clockwise again, with the strength of the roll alone.
  const CylindricalGrid grid = make_grid();
  const SeparableFlow flow = single_roll(100.0);
  std::vector<double> jz = flow.jz(grid);
  const int top = grid.nz() - 1;
  std::vector<bool> usable(grid.nbins(), true);
  const double r3 = grid.r_centre(3), r5 = grid.r_centre(5);
  jz[grid.bin(3, top)] -= 400.0;
  jz[grid.bin(5, top)] += 400.0 * r3 / r5;    // the same flux back up
  for (int ir = 3; ir <= 5; ++ir) usable[grid.bin(ir, top)] = false;
  std::mt19937_64 rng(31);
  const auto blocks = noisy_blocks(jz, kBlocks, 0.1 * kSigma, rng);
  const StreamFunction sf = stream_function(grid, blocks);
  const std::vector<double> mean = block_mean(blocks);
  const RollClassification all = classify_rolls(grid, sf, mean);
  EXPECT_EQ(all.roll_class, RollClass::Double);
  EXPECT_DOUBLE_EQ(all.negative.z, grid.z_centre(top));
  const RollClassification masked = classify_rolls(grid, sf, mean, 5.0, usable);
  EXPECT_EQ(masked.roll_class, RollClass::Clockwise);
  EXPECT_NEAR(masked.strength, flow.psi_max(grid), 5.0 * masked.strength_error);
  EXPECT_THROW(classify_rolls(grid, sf, mean, 5.0, std::vector<bool>(3, true)),
               std::invalid_argument);
}

TEST(Rolls, RowsOfTheBaseStrokeDoNotCount)
{
  // analyse_fields() leaves out of the classification the rows whose centre
  // lies below FieldFileSettings::roll_z_min (the base's stroke): a clear
  // clockwise roll in the bulk plus a strong counter-rotating eddy near the
  // inner wall confined to the two bottom rows reads as double with every
  // row, clockwise
  // without the bottom ones. Block samples of a steady field with noise are
  // fed to the accumulator as j_z = sum w v_z / (samples V_bin) by one grain
  // per bin of weight 1 and the wanted v_z.
  const CylindricalGrid grid = make_grid();
  std::vector<double> jz = single_roll(100.0).jz(grid);
  for (int iz = 0; iz < 2; ++iz) {
    jz[grid.bin(2, iz)] -= 300.0;
    jz[grid.bin(4, iz)] += 300.0 * grid.r_centre(2) / grid.r_centre(4);
  }
  annulus::FieldAccumulator acc(grid, false, 1);
  std::mt19937_64 rng(77);
  std::normal_distribution<double> noise(0.0, 0.1);
  for (int block = 0; block < 30; ++block) {
    annulus::SampleSums sums = acc.empty_sums();
    for (int b = 0; b < grid.nbins(); ++b) {
      const int ir = b % grid.nr(), iz = b / grid.nr();
      const double v = (jz[b] + noise(rng)) * grid.bin_volume(b);
      // 20 grains of weight 1 per bin and sample: reliable bins
      for (int k = 0; k < 20; ++k) {
        annulus::Grain g{grid.r_centre(ir), 0.0, grid.z_centre(iz), 0.0, 0.0, v / 20.0, 1.0, 0.0};
        acc.add_grain(g, sums);
      }
    }
    acc.commit_sample(sums);
  }
  annulus::FieldFileSettings settings;
  const auto every_row = annulus::analyse_fields(acc, settings, {});
  EXPECT_EQ(every_row.rolls.roll_class, RollClass::Double);
  settings.roll_z_min = grid.z_edge(2);
  const auto bulk = annulus::analyse_fields(acc, settings, {});
  EXPECT_EQ(bulk.rolls.roll_class, RollClass::Clockwise);
  EXPECT_GE(bulk.rolls.negative.z, grid.z_edge(2));
}
