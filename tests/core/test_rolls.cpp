// Stream function and roll analysis (docs/fix_annulus_ave.rst, "Convection
// rolls"; r to the right, z up; clockwise = up at the inner wall, down at
// the outer one).
//
// Exactness: with j_z the volume (r dr dz) average over a bin, the edge
// formula P(r_{i+1}) = P(r_i) + j_z (r_{i+1}^2 - r_i^2) / 2 is the
// fundamental theorem of calculus for r j_z = dpsi/dr, so the computed psi on
// the edges equals the exact psi averaged over the row height, to round-off.
// The synthetic flows below are given by psi(r, z), zero on both walls; their
// bin averages of j_z follow exactly from the row averages of psi on the
// radial edges (12-point Gauss-Legendre in z).
//
// Statistics: fields of B blocks with independent Gaussian noise of sigma per
// bin per block. The tolerances are stated where they are used, as
// multiples of the standard deviation of the statistic checked, or as rates
// measured over many seeds.
#include "annulus_field_file.h"
#include "annulus_fields.h"
#include "annulus_quadrature.h"
#include "annulus_rolls.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <stdexcept>
#include <string>
#include <sys/stat.h>
#include <thread>
#include <vector>

using annulus::analyse_rolls;
using annulus::CellKind;
using annulus::CylindricalGrid;
using annulus::GridSpec;
using annulus::roll_class_name;
using annulus::RollAnalysis;
using annulus::RollCell;
using annulus::RollClass;
using annulus::RollCriterion;
using annulus::RollInput;
using annulus::stream_function;
using annulus::StreamFunction;
using annulus::WallVerdict;

namespace {

constexpr double kPi = 3.14159265358979323846264338327950288;
// The reference cell in reduced units (R_i = 3.5 sigma, R_o = 14.5 sigma),
// grains of diameter 1.
constexpr double kRi = 3.5;
constexpr double kRo = 14.5;
constexpr double kL = kRo - kRi;
constexpr double kH = 10.0;
constexpr double kRoundOff = 1e-12;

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

// Integral of f over [a, b] with n-point Gauss-Legendre.
double quad(const std::function<double(double)> &f, double a, double b)
{
  constexpr int n = 12;
  static const annulus::GaussLegendre rule = annulus::gauss_legendre(n);
  double s = 0.0;
  for (int i = 0; i < n; ++i) s += rule.weight[i] * f(a + (b - a) * rule.node[i]);
  return (b - a) * s;
}

using Psi = std::function<double(double r, double z)>;

double row_average(const CylindricalGrid &grid, const Psi &psi, double r, int iz)
{
  const double z1 = grid.z_edge(iz), z2 = grid.z_edge(iz + 1);
  return quad([&](double z) { return psi(r, z); }, z1, z2) / (z2 - z1);
}

// The exact bin averages of j_z of the flow psi.
std::vector<double> jz_of(const CylindricalGrid &grid, const Psi &psi)
{
  std::vector<double> out(grid.nbins());
  for (int iz = 0; iz < grid.nz(); ++iz)
    for (int ir = 0; ir < grid.nr(); ++ir) {
      const double r1 = grid.r_edge(ir), r2 = grid.r_edge(ir + 1);
      out[grid.bin(ir, iz)] = (row_average(grid, psi, r2, iz) - row_average(grid, psi, r1, iz)) /
                              (0.5 * (r2 * r2 - r1 * r1));
    }
  return out;
}

// One roll filling the annulus: clockwise for a > 0.
Psi single_roll(double a)
{
  return [a](double r, double z) {
    return a * std::sin(kPi * (r - kRi) / kL) * std::sin(kPi * z / kH);
  };
}

// Down at both walls, up in the middle: psi < 0 (amplitude a_in) in the inner
// half, psi > 0 (amplitude a_out) in the outer half.
Psi double_roll(double a_in, double a_out)
{
  return [a_in, a_out](double r, double z) {
    const double x = r - kRi, s = std::sin(2.0 * kPi * x / kL) * std::sin(kPi * z / kH);
    return x < 0.5 * kL ? -a_in * s : -a_out * s;
  };
}

enum class Corner { InnerBase, OuterBase, InnerTop, OuterTop };
const Corner kCorners[] = {Corner::InnerBase, Corner::OuterBase, Corner::InnerTop,
                           Corner::OuterTop};
const char *corner_name(Corner c)
{
  switch (c) {
  case Corner::InnerBase:
    return "inner-base";
  case Corner::OuterBase:
    return "outer-base";
  case Corner::InnerTop:
    return "inner-top";
  case Corner::OuterTop:
    break;
  }
  return "outer-top";
}

// A compact cell of amplitude e in a corner, w wide and h high:
// e sin(pi x' / w) sin(pi z' / h), x' the distance from the wall, z' from the
// base or the top of the grid.
Psi corner_cell(Corner corner, double e, double w = 2.5, double h = 3.0)
{
  return [=](double r, double z) {
    const bool inner = corner == Corner::InnerBase || corner == Corner::InnerTop;
    const bool base = corner == Corner::InnerBase || corner == Corner::OuterBase;
    const double x = inner ? r - kRi : kRo - r, y = base ? z : kH - z;
    if (x < 0.0 || x > w || y < 0.0 || y > h) return 0.0;
    return e * std::sin(kPi * x / w) * std::sin(kPi * y / h);
  };
}

Psi sum(const Psi &a, const Psi &b)
{
  return [a, b](double r, double z) { return a(r, z) + b(r, z); };
}

// psi mirrored about mid-gap (the inner wall becomes the outer one): a
// clockwise roll becomes a counterclockwise one.
Psi mirrored(const Psi &p)
{
  return [p](double r, double z) { return -p(kRi + kRo - r, z); };
}

struct Blocks {
  std::vector<std::vector<double>> jz;
};

Blocks noisy_blocks(const std::vector<double> &jz, int blocks, double sigma, std::mt19937_64 &rng)
{
  std::normal_distribution<double> noise(0.0, sigma);
  Blocks out;
  out.jz.assign(blocks, jz);
  for (auto &b : out.jz)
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

// The analysis input of blocks on a grid with every bin reliable and the
// grains spread evenly over the heights (so the bulk top is 0.9 H).
RollInput input_of(const CylindricalGrid &grid, const Blocks &b,
                   double z_min = -std::numeric_limits<double>::infinity())
{
  RollInput in;
  in.jz = block_mean(b.jz);
  in.block_jz = b.jz;
  in.reliable.assign(grid.nbins(), true);
  in.count.assign(grid.nbins(), 20.0);
  in.diameter = 1.0;
  in.z_min = z_min;
  return in;
}

RollAnalysis analyse(const CylindricalGrid &grid, const Psi &flow, int blocks, double sigma,
                     std::mt19937_64 &rng, const RollCriterion &criterion = {})
{
  return analyse_rolls(grid, input_of(grid, noisy_blocks(jz_of(grid, flow), blocks, sigma, rng)),
                       criterion);
}

// The blocks of the mirrored fields, edge for edge: each block's psi (net
// flux removed) mirrored, turned back into j_z.
Blocks mirror_blocks(const CylindricalGrid &grid, const Blocks &b)
{
  const int nr = grid.nr();
  Blocks out;
  for (const auto &jz : b.jz) {
    const StreamFunction sf = stream_function(grid, jz);
    std::vector<double> m(grid.nbins());
    for (int iz = 0; iz < grid.nz(); ++iz)
      for (int ir = 0; ir < nr; ++ir) {
        const double r1 = grid.r_edge(ir), r2 = grid.r_edge(ir + 1);
        const double p1 = -sf.at(nr - ir, iz), p2 = -sf.at(nr - ir - 1, iz);
        m[grid.bin(ir, iz)] = (p2 - p1) / (0.5 * (r2 * r2 - r1 * r1));
      }
    out.jz.push_back(std::move(m));
  }
  return out;
}

RollClass mirror_class(RollClass c)
{
  if (c == RollClass::Clockwise) return RollClass::Counterclockwise;
  if (c == RollClass::Counterclockwise) return RollClass::Clockwise;
  return c;
}

// The largest (sign +1) or smallest (-1) exact psi over the interior edges.
double extreme_of(const CylindricalGrid &grid, const Psi &psi, int sign)
{
  double best = 0.0;
  for (int iz = 0; iz < grid.nz(); ++iz)
    for (int k = 1; k < grid.nr(); ++k) {
      const double p = row_average(grid, psi, grid.r_edge(k), iz);
      if (sign * p > sign * best) best = p;
    }
  return best;
}

int count_kind(const RollAnalysis &a, CellKind kind)
{
  return static_cast<int>(std::count_if(a.cells.begin(), a.cells.end(),
                                        [kind](const RollCell &c) { return c.kind == kind; }));
}

// Grid 22 x 20 (dr = dz = 0.5), B = 30 blocks, noise sigma = 1 per bin and
// block: the standard error of psi is ~2 at mid-radius, so a roll of
// amplitude 100 stands 20-50 errors clear, as the showcase rolls do
// (30-50 errors in 50 s of averaging).
constexpr int kBlocks = 30;
constexpr double kSigma = 1.0;
constexpr double kA = 100.0;
// Corner eddies of 0.35 A make counter-rotating cells of about 0.2 A,
// confined to a quarter of the bulk's height: the eddies the showcases show.
constexpr double kEddy = 0.35 * kA;

}    // namespace

// ---------------------------------------------------------------------------
// Stream function

TEST(StreamFunction, ExactForAnalyticIncompressibleFlow)
{
  // psi = A sin(pi x / L) sin(pi z / H) (1 + c r z): not separable, zero on
  // both walls, so the net flux of every row vanishes and psi is exact.
  const double A = 7.3, c = 0.3 / (kRo * kH);
  const Psi exact = [=](double r, double z) {
    return A * std::sin(kPi * (r - kRi) / kL) * std::sin(kPi * z / kH) * (1.0 + c * r * z);
  };
  const CylindricalGrid grid = make_grid(22, 15);
  const StreamFunction sf = stream_function(grid, jz_of(grid, exact));
  ASSERT_EQ(sf.nr_edges, grid.nr() + 1);
  ASSERT_EQ(sf.nz, grid.nz());
  ASSERT_EQ(sf.psi.size(), static_cast<std::size_t>(sf.nr_edges * sf.nz));
  ASSERT_EQ(sf.error.size(), sf.psi.size());
  ASSERT_EQ(sf.net.size(), static_cast<std::size_t>(sf.nz));
  double worst = 0.0;
  for (int iz = 0; iz < grid.nz(); ++iz) {
    for (int ir = 0; ir <= grid.nr(); ++ir) {
      worst =
          std::max(worst, std::fabs(sf.at(ir, iz) - row_average(grid, exact, grid.r_edge(ir), iz)));
      EXPECT_EQ(sf.error_at(ir, iz), 0.0);
    }
    EXPECT_EQ(sf.at(0, iz), 0.0);
    EXPECT_EQ(sf.at(grid.nr(), iz), 0.0);
    EXPECT_LT(std::fabs(sf.net[iz]), kRoundOff * A);
  }
  EXPECT_LT(worst, kRoundOff * A);
  // The check has teeth: psi at the row centre instead of the row average
  // differs by far more than round-off.
  const int iz = grid.nz() / 2, ir = grid.nr() / 2;
  EXPECT_GT(std::fabs(sf.at(ir, iz) - exact(grid.r_edge(ir), grid.z_centre(iz))), 1e-4 * A);
}

TEST(StreamFunction, NetFluxIsRemovedEvenly)
{
  // A uniform up-flux u on top of a roll: the row's net flux is u times the
  // row's area / 2 (psi units), and psi is the roll's alone.
  const CylindricalGrid grid = make_grid();
  const double u = 0.7;
  std::vector<double> jz = jz_of(grid, single_roll(kA));
  const StreamFunction roll = stream_function(grid, jz);
  for (double &v : jz) v += u;
  const StreamFunction sf = stream_function(grid, jz);
  for (int iz = 0; iz < grid.nz(); ++iz) {
    EXPECT_NEAR(sf.net[iz], u * 0.5 * (kRo * kRo - kRi * kRi), kRoundOff * kA);
    for (int ir = 0; ir <= grid.nr(); ++ir)
      EXPECT_NEAR(sf.at(ir, iz), roll.at(ir, iz), kRoundOff * kA);
  }
}

TEST(StreamFunction, BlockMeanAndStandardError)
{
  // Many independent rows so that the statistics of the errors are sharp.
  const CylindricalGrid grid = make_grid(22, 2000);
  const int blocks = 20;
  const double sigma = 0.5;
  const Psi flow = single_roll(40.0);
  std::mt19937_64 rng(12345);
  const Blocks b = noisy_blocks(jz_of(grid, flow), blocks, sigma, rng);
  const StreamFunction sf = stream_function(grid, b.jz);
  const StreamFunction of_mean = stream_function(grid, block_mean(b.jz));
  // The standard error of psi on edge k: psi(k) = sum_i a_i (1[i < k] - w_k)
  // j_i with a_i = (r_{i+1}^2 - r_i^2) / 2 and w_k the area fraction inside
  // r_k (the net flux removal), so Var = sigma^2 / B sum_i c_ik^2.
  const int nr = grid.nr();
  auto expected_error = [&](int k) {
    const double r0 = grid.r_edge(0), area = grid.r_edge(nr) * grid.r_edge(nr) - r0 * r0;
    const double w = (grid.r_edge(k) * grid.r_edge(k) - r0 * r0) / area;
    double s = 0.0;
    for (int i = 0; i < nr; ++i) {
      const double a =
          0.5 * (grid.r_edge(i + 1) * grid.r_edge(i + 1) - grid.r_edge(i) * grid.r_edge(i));
      const double c = a * ((i < k ? 1.0 : 0.0) - w);
      s += c * c;
    }
    return sigma * std::sqrt(s / blocks);
  };
  // psi is linear in j_z: the mean of the blocks' psi is the psi of the mean.
  double worst = 0.0, z2 = 0.0, ratio2 = 0.0;
  int count = 0;
  for (int iz = 0; iz < grid.nz(); ++iz) {
    EXPECT_EQ(sf.at(0, iz), 0.0);
    EXPECT_EQ(sf.error_at(0, iz), 0.0);
    for (int ir = 1; ir < nr; ++ir) {
      worst = std::max(worst, std::fabs(sf.at(ir, iz) - of_mean.at(ir, iz)));
      const double se = expected_error(ir);
      const double z = (sf.at(ir, iz) - row_average(grid, flow, grid.r_edge(ir), iz)) / se;
      z2 += z * z;
      ratio2 += std::pow(sf.error_at(ir, iz) / se, 2);
      ++count;
    }
  }
  EXPECT_LT(worst, kRoundOff * 40.0);
  // Each z is N(0, 1), so <z^2> = 1. The 21 edges of a row are correlated,
  // the 2000 rows independent: the mean of z^2 over a row has variance
  // <= 2, over all rows <= 2 / 2000, sd <= 0.032; tolerance 0.13 (4 sd).
  EXPECT_NEAR(z2 / count, 1.0, 0.13);
  // s^2 / sigma^2 over B blocks has mean 1 and variance 2 / (B - 1): over
  // 2000 independent rows the mean has sd <= sqrt(2 / 19 / 2000) = 0.0073;
  // tolerance 0.029 (4 sd). Using 1/B instead of 1/(B-1) would be off by 0.05.
  EXPECT_NEAR(ratio2 / count, 1.0, 0.029);
}

TEST(StreamFunction, OneBlockHasUnknownErrors)
{
  const CylindricalGrid grid = make_grid();
  const std::vector<std::vector<double>> one(1, jz_of(grid, single_roll(10.0)));
  const StreamFunction sf = stream_function(grid, one);
  const StreamFunction direct = stream_function(grid, one.front());
  for (std::size_t i = 0; i < sf.psi.size(); ++i) {
    EXPECT_DOUBLE_EQ(sf.psi[i], direct.psi[i]);
    EXPECT_TRUE(std::isnan(sf.error[i]));
  }
  Blocks b;
  b.jz = one;
  EXPECT_EQ(analyse_rolls(grid, input_of(grid, b)).roll_class, RollClass::Unclear);
}

TEST(StreamFunction, RejectsMismatchedFields)
{
  const CylindricalGrid grid = make_grid();
  EXPECT_THROW(stream_function(grid, std::vector<double>(grid.nbins() - 1)), std::invalid_argument);
  EXPECT_THROW(stream_function(grid, std::vector<std::vector<double>>{}), std::invalid_argument);
  std::vector<std::vector<double>> b(3, std::vector<double>(grid.nbins()));
  b[1].pop_back();
  EXPECT_THROW(stream_function(grid, b), std::invalid_argument);
}

// ---------------------------------------------------------------------------
// The criterion

TEST(Rolls, Names)
{
  EXPECT_STREQ(roll_class_name(RollClass::Unclear), "unclear");
  EXPECT_STREQ(roll_class_name(RollClass::Clockwise), "clockwise");
  EXPECT_STREQ(roll_class_name(RollClass::Counterclockwise), "counterclockwise");
  EXPECT_STREQ(roll_class_name(RollClass::Double), "double");
  EXPECT_STREQ(roll_class_name(static_cast<RollClass>(17)), "unclear");
  EXPECT_STREQ(annulus::cell_kind_name(CellKind::Roll), "roll");
  EXPECT_STREQ(annulus::cell_kind_name(CellKind::Eddy), "eddy");
  EXPECT_STREQ(annulus::cell_kind_name(CellKind::Cell), "cell");
  EXPECT_STREQ(annulus::wall_verdict_name(WallVerdict::Carries), "carries");
  EXPECT_STREQ(annulus::wall_verdict_name(WallVerdict::Free), "free");
  EXPECT_STREQ(annulus::wall_verdict_name(WallVerdict::Undecided), "undecided");
}

TEST(Rolls, BadCriterionNamesTheKeyAndValue)
{
  EXPECT_EQ(annulus::criterion_error(RollCriterion{}), "");
  struct Case {
    double RollCriterion::*field;
    double value;
    const char *message;
  };
  const Case cases[] = {
      {&RollCriterion::wall_band, 0.0, "wall_band must be > 0 (grain diameters), got 0"},
      {&RollCriterion::wall_band, -1.0, "wall_band must be > 0 (grain diameters), got -1"},
      {&RollCriterion::wall_band, NAN, "wall_band must be > 0 (grain diameters), got nan"},
      {&RollCriterion::bulk_fraction, 0.0, "bulk_fraction must be in (0, 1], got 0"},
      {&RollCriterion::bulk_fraction, 1.5, "bulk_fraction must be in (0, 1], got 1.5"},
      {&RollCriterion::height_fraction, 0.0, "height_fraction must be in (0, 1], got 0"},
      {&RollCriterion::height_fraction, 2.0, "height_fraction must be in (0, 1], got 2"},
      {&RollCriterion::flux_fraction, -0.1, "flux_fraction must be in [0, 1), got -0.1"},
      {&RollCriterion::flux_fraction, 1.0, "flux_fraction must be in [0, 1), got 1"},
      {&RollCriterion::significance, 0.0, "significance must be > 0, got 0"},
      {&RollCriterion::significance, INFINITY, "significance must be > 0, got inf"},
      {&RollCriterion::cell_significance, -2.0, "cell_significance must be > 0, got -2"}};
  const CylindricalGrid grid = make_grid();
  std::mt19937_64 rng(9);
  const RollInput in = input_of(grid, noisy_blocks(jz_of(grid, single_roll(kA)), 5, kSigma, rng));
  for (const Case &c : cases) {
    RollCriterion criterion;
    criterion.*c.field = c.value;
    EXPECT_EQ(annulus::criterion_error(criterion), c.message);
    EXPECT_THROW(analyse_rolls(grid, in, criterion), std::invalid_argument);
  }
  // Bands wider than half the gap: 11 diameters on a 22-bin grid of 0.5.
  RollCriterion wide;
  wide.wall_band = 5.5;
  EXPECT_EQ(annulus::criterion_error(wide, grid, 1.0), "");
  wide.wall_band = 5.8;
  EXPECT_EQ(annulus::criterion_error(wide, grid, 1.0),
            "wall_band 5.8 (grain diameters; 12 bins of 0.5 diameters) is wider than half the "
            "grid's radial range (22 bins)");
  // No analysis then, and the reason; psi is still there.
  const RollAnalysis none = analyse_rolls(grid, in, wide);
  EXPECT_EQ(none.skipped, annulus::criterion_error(wide, grid, 1.0));
  EXPECT_EQ(none.roll_class, RollClass::Unclear);
  EXPECT_TRUE(none.cells.empty());
  EXPECT_EQ(none.psi.psi.size(), static_cast<std::size_t>((grid.nr() + 1) * grid.nz()));
  EXPECT_EQ(analyse_rolls(grid, in).skipped, "");
  // A single radial bin leaves no room for a band.
  EXPECT_NE(annulus::criterion_error(RollCriterion{}, make_grid(1, 20), 1.0), "");
}

TEST(Rolls, RejectsMismatchedInput)
{
  const CylindricalGrid grid = make_grid();
  std::mt19937_64 rng(10);
  RollInput in = input_of(grid, noisy_blocks(jz_of(grid, single_roll(kA)), 5, kSigma, rng));
  RollInput bad = in;
  bad.jz.pop_back();
  EXPECT_THROW(analyse_rolls(grid, bad), std::invalid_argument);
  bad = in;
  bad.block_jz[2].push_back(0.0);
  EXPECT_THROW(analyse_rolls(grid, bad), std::invalid_argument);
  bad = in;
  bad.reliable.resize(3);
  EXPECT_THROW(analyse_rolls(grid, bad), std::invalid_argument);
  bad = in;
  bad.count.clear();
  EXPECT_THROW(analyse_rolls(grid, bad), std::invalid_argument);
  bad = in;
  bad.diameter = 0.0;
  EXPECT_THROW(analyse_rolls(grid, bad), std::invalid_argument);
}

// ---------------------------------------------------------------------------
// Single, double, noise

TEST(Rolls, SingleRollsOfBothSenses)
{
  const CylindricalGrid grid = make_grid();
  for (double a : {kA, -kA}) {
    std::mt19937_64 rng(a > 0 ? 1 : 2);
    const Psi flow = single_roll(a);
    const RollAnalysis r = analyse(grid, flow, kBlocks, kSigma, rng);
    const bool cw = a > 0;
    EXPECT_EQ(r.roll_class, cw ? RollClass::Clockwise : RollClass::Counterclockwise);
    // The roll is the one cell listed: the whole annulus, both walls.
    ASSERT_EQ(r.cells.size(), 1u);
    const RollCell &c = r.cells[0];
    EXPECT_EQ(c.kind, CellKind::Roll);
    EXPECT_EQ(c.sign, cw ? 1 : -1);
    EXPECT_TRUE(c.touches_inner && c.touches_outer && c.touches_base);
    EXPECT_GT(c.height_share, 0.9);
    // Strength = the roll cell's extreme: the exact extreme up to noise (the
    // noisy maximum is biased up by at most the largest noise among the
    // near-maximal edges, within 5 errors).
    EXPECT_DOUBLE_EQ(r.strength, c.psi);
    EXPECT_NEAR(r.strength, extreme_of(grid, flow, cw ? 1 : -1), 5.0 * r.strength_error);
    EXPECT_NEAR(c.r, kRi + 0.5 * kL, 2.0 * grid.dr() + 1e-12);
    EXPECT_NEAR(c.z, 0.5 * kH, 2.0 * grid.dz() + 1e-12);
    // The walls: down at one through every bulk row but the lowest and
    // highest, where sin(pi z / H) falls below the flux threshold; up at the
    // other.
    const annulus::WallFlux &down = cw ? r.outer : r.inner, &up = cw ? r.inner : r.outer;
    EXPECT_EQ(down.verdict, WallVerdict::Carries);
    EXPECT_EQ(up.verdict, WallVerdict::Free);
    EXPECT_EQ(r.bulk_rows, 18);    // centres 0.25 to 8.75: 90% of the grains below 9
    EXPECT_GE(down.down, 14);
    EXPECT_GE(up.up, 16);
    // The order parameter: the up-flow wall carries no down-flux at all, so
    // it is exactly 0 (clockwise) or 1 (counterclockwise), and so are all
    // its jackknife values.
    EXPECT_DOUBLE_EQ(r.order, cw ? 0.0 : 1.0);
    EXPECT_DOUBLE_EQ(r.order_error, 0.0);
  }
}

TEST(Rolls, DoubleRollAndItsOrderParameter)
{
  // Inner (counterclockwise) cell half as strong as the outer one: in the
  // noise-free field the band edges (2 diameters from each wall) see
  // D_i / D_o = 1/2 on every row, so the order parameter is exactly 1/3.
  const CylindricalGrid grid = make_grid();
  const Psi flow = double_roll(50.0, kA);
  {
    Blocks exact;
    exact.jz.assign(4, jz_of(grid, flow));
    RollInput in = input_of(grid, exact);
    const RollAnalysis r = analyse_rolls(grid, in);
    EXPECT_NEAR(r.order, 1.0 / 3.0, 1e-12);
  }
  std::mt19937_64 rng(3);
  const RollAnalysis r = analyse(grid, flow, kBlocks, kSigma, rng);
  EXPECT_EQ(r.roll_class, RollClass::Double);
  EXPECT_EQ(r.inner.verdict, WallVerdict::Carries);
  EXPECT_EQ(r.outer.verdict, WallVerdict::Carries);
  EXPECT_EQ(count_kind(r, CellKind::Roll), 2);
  // Strength: the weaker (inner) roll's magnitude, > 0.
  EXPECT_GT(r.strength, 0.0);
  EXPECT_NEAR(r.strength, -extreme_of(grid, flow, -1), 5.0 * r.strength_error);
  EXPECT_NEAR(r.order, 1.0 / 3.0, 4.0 * r.order_error);
  // The up-flow between the cells, at mid-gap.
  EXPECT_NEAR(r.upflow_radius, kRi + 0.5 * kL, grid.dr());
}

TEST(Rolls, OrderParameterErrorIsRight)
{
  // The jackknife error over the blocks against the scatter of the order
  // parameter over seeds: z = (order - 1/3) / error has unit variance. Over
  // 300 seeds the sample variance of a unit normal has sd 0.082; tolerance
  // 0.8 to 1.25 (the jackknife's own scatter widens z a little: Student-t
  // on 29 degrees of freedom has variance 1.07).
  const CylindricalGrid grid = make_grid();
  const Psi flow = double_roll(50.0, kA);
  const std::vector<double> jz = jz_of(grid, flow);
  std::mt19937_64 rng(33);
  double z2 = 0.0;
  const int trials = 300;
  for (int t = 0; t < trials; ++t) {
    const RollAnalysis r =
        analyse_rolls(grid, input_of(grid, noisy_blocks(jz, kBlocks, 3.0 * kSigma, rng)));
    ASSERT_TRUE(std::isfinite(r.order_error));
    z2 += std::pow((r.order - 1.0 / 3.0) / r.order_error, 2);
  }
  const double variance = z2 / trials;
  std::printf("order parameter: var of (order - exact) / jackknife error over %d seeds = %.3f\n",
              trials, variance);
  EXPECT_GT(variance, 0.8);
  EXPECT_LT(variance, 1.25);
}

TEST(Rolls, WeakFullHeightSecondCellMakesADoubleRoll)
{
  // A clockwise roll with a second, counterclockwise cell along the inner
  // wall a quarter as strong but through the whole height: a double roll
  // (its down-flux passes the flux threshold, a fifth of the outer wall's
  // mean, wherever sin(pi z / H) > 0.51: 13 of the 18 bulk rows). Ten times
  // weaker it is a secondary cell of a clockwise roll.
  const CylindricalGrid grid = make_grid();
  std::mt19937_64 rng(4);
  const RollAnalysis weak = analyse(grid, double_roll(0.25 * kA, kA), kBlocks, kSigma, rng);
  EXPECT_EQ(weak.roll_class, RollClass::Double);
  EXPECT_NEAR(weak.order, 0.2, 4.0 * weak.order_error);
  const RollAnalysis faint = analyse(grid, double_roll(0.025 * kA, kA), kBlocks, 0.1 * kSigma, rng);
  EXPECT_EQ(faint.roll_class, RollClass::Clockwise);
  EXPECT_EQ(faint.inner.verdict, WallVerdict::Free);
}

TEST(Rolls, FewBlocksGiveNoVerdict)
{
  // A strong roll over fewer than kVerdictBlocks complete blocks: resampling
  // so few blocks says little, so no wall is decided; from that many on it is.
  const CylindricalGrid grid = make_grid();
  std::mt19937_64 rng(17);
  const RollAnalysis few = analyse(grid, single_roll(kA), annulus::kVerdictBlocks - 1, kSigma, rng);
  EXPECT_EQ(few.roll_class, RollClass::Unclear);
  EXPECT_EQ(few.outer.verdict, WallVerdict::Undecided);
  EXPECT_TRUE(std::isnan(few.outer.confidence));
  EXPECT_GE(few.outer.down, few.outer.rows - 2);    // the rows' sides are still there
  const RollAnalysis enough = analyse(grid, single_roll(kA), annulus::kVerdictBlocks, kSigma, rng);
  EXPECT_EQ(enough.roll_class, RollClass::Clockwise);
}

TEST(Rolls, InvertedDoubleRollIsUnclear)
{
  // Up at both walls, down in between: no wall carries a down-flow.
  const CylindricalGrid grid = make_grid();
  std::mt19937_64 rng(5);
  const RollAnalysis r = analyse(grid, double_roll(-kA, -kA), kBlocks, kSigma, rng);
  EXPECT_EQ(r.inner.verdict, WallVerdict::Free);
  EXPECT_EQ(r.outer.verdict, WallVerdict::Free);
  EXPECT_EQ(r.roll_class, RollClass::Unclear);
  EXPECT_EQ(r.strength, 0.0);
  EXPECT_TRUE(std::isnan(r.order));    // no down-flux at either wall
  EXPECT_EQ(count_kind(r, CellKind::Cell), 2);
}

TEST(Rolls, NoiseOnlyIsUnclear)
{
  // Pure noise over many seeds: a class other than unclear needs half the
  // bulk rows of a wall reliably down and more than half of the other's
  // reliably not down, or both walls down: never seen.
  const CylindricalGrid grid = make_grid();
  const std::vector<double> zero(grid.nbins(), 0.0);
  const int trials = 4000;
  int called = 0, listed = 0;
  std::mt19937_64 rng(20240601);
  for (int t = 0; t < trials; ++t) {
    const RollAnalysis r =
        analyse_rolls(grid, input_of(grid, noisy_blocks(zero, kBlocks, kSigma, rng)));
    if (r.roll_class != RollClass::Unclear) ++called;
    listed += static_cast<int>(r.cells.size());
  }
  RecordProperty("noise_only_called", called);
  RecordProperty("noise_only_listed_cells", listed);
  std::printf("noise only, %d fields: %d classified, %d cells listed (cell_significance 5)\n",
              trials, called, listed);
  // Expected 0; allow 1 in 1000.
  EXPECT_LE(called, trials / 1000);
  // A cell is listed beyond 5 errors: noise makes few.
  EXPECT_LE(listed, trials / 20);
}

TEST(Rolls, WeakRollIsUnclearNotWrong)
{
  // A roll of amplitude 3 with errors ~2: too weak to decide. It must come
  // out unclear or clockwise, never another class; with ten times less noise
  // it is always clockwise.
  const CylindricalGrid grid = make_grid();
  std::mt19937_64 rng(6);
  int wrong = 0, clockwise = 0;
  const int trials = 1000;
  for (int t = 0; t < trials; ++t) {
    const RollAnalysis r = analyse(grid, single_roll(3.0), kBlocks, kSigma, rng);
    if (r.roll_class == RollClass::Clockwise)
      ++clockwise;
    else if (r.roll_class != RollClass::Unclear)
      ++wrong;
  }
  std::printf("weak roll (psi / error ~ 1.5), %d fields: %d clockwise, %d wrong\n", trials,
              clockwise, wrong);
  EXPECT_EQ(wrong, 0);
  for (int t = 0; t < 100; ++t)
    EXPECT_EQ(analyse(grid, single_roll(3.0), kBlocks, 0.02 * kSigma, rng).roll_class,
              RollClass::Clockwise);
}

TEST(Rolls, WeakRowsDecideTogether)
{
  // A weak roll whose rows are each only about 2 errors above the flux
  // threshold: too noisy to decide one by one at 3 errors, but all of them
  // together, resampled block by block, carry the verdict. Measured over
  // seeds: the fields classified, and those in which half the rows would be
  // 3 errors clear one by one.
  const CylindricalGrid grid = make_grid();
  const std::vector<double> jz = jz_of(grid, single_roll(12.0));
  std::mt19937_64 rng(16);
  const int trials = 200;
  int classified = 0, wrong = 0, rows_clear = 0;
  for (int t = 0; t < trials; ++t) {
    const RollAnalysis r =
        analyse_rolls(grid, input_of(grid, noisy_blocks(jz, kBlocks, kSigma, rng)));
    if (r.roll_class == RollClass::Clockwise) {
      ++classified;
      // With or without a roll cell (its edges may be too weak for one), the
      // strength is the clockwise extreme.
      EXPECT_GT(r.strength, 0.0);
      EXPECT_LE(r.strength, r.positive.psi);
    } else if (r.roll_class != RollClass::Unclear) {
      ++wrong;
    }
    int clear = 0;
    for (int iz = 0; iz < grid.nz(); ++iz)
      if (std::isfinite(r.outer.flux[iz]) &&
          r.outer.flux[iz] - r.flux_threshold > 3.0 * r.outer.flux_error[iz])
        ++clear;
    if (2 * clear >= r.outer.rows) ++rows_clear;
  }
  std::printf("weak roll, rows ~2 errors above the threshold, %d fields: %d clockwise, %d "
              "wrong; half the rows clear one by one in %d\n",
              trials, classified, wrong, rows_clear);
  EXPECT_EQ(wrong, 0);
  EXPECT_GE(classified, trials * 9 / 10);
  EXPECT_LE(rows_clear, trials / 2);
}

// ---------------------------------------------------------------------------
// Corner eddies

TEST(Rolls, CornerEddiesKeepASingleRoll)
{
  // Each single roll with a counter-rotating eddy in each of the four
  // corners stays single; the eddy is listed (as an eddy at the base
  // corners: it touches the base and a wall and reaches a quarter of the
  // bulk rows), its cell of the right sense. Measured over seeds: the rate
  // of another class.
  const CylindricalGrid grid = make_grid();
  const int trials = 200;
  for (double a : {kA, -kA})
    for (Corner corner : kCorners) {
      const Psi flow = sum(single_roll(a), corner_cell(corner, a > 0 ? -kEddy : kEddy));
      const std::vector<double> jz = jz_of(grid, flow);
      std::mt19937_64 rng(100 + static_cast<int>(corner) + (a > 0 ? 0 : 10));
      int other = 0, eddy_listed = 0;
      for (int t = 0; t < trials; ++t) {
        const RollAnalysis r =
            analyse_rolls(grid, input_of(grid, noisy_blocks(jz, kBlocks, kSigma, rng)));
        if (r.roll_class != (a > 0 ? RollClass::Clockwise : RollClass::Counterclockwise)) ++other;
        const bool base = corner == Corner::InnerBase || corner == Corner::OuterBase;
        for (const RollCell &c : r.cells)
          if (c.sign == (a > 0 ? -1 : 1) && c.kind == (base ? CellKind::Eddy : CellKind::Cell))
            ++eddy_listed;
      }
      std::printf("%s roll + %s eddy: %d of %d fields not single, eddy listed in %d\n",
                  a > 0 ? "clockwise" : "counterclockwise", corner_name(corner), other, trials,
                  eddy_listed);
      EXPECT_EQ(other, 0) << corner_name(corner);
      EXPECT_GE(eddy_listed, trials * 9 / 10) << corner_name(corner);
    }
}

TEST(Rolls, CornerEddyConvergesWithAveraging)
{
  // The class must not drift as the data improve: the same clockwise roll
  // with an inner-base eddy at 4 to 256 times the averaging (blocks) is
  // clockwise or, with the least data, unclear; never double.
  const CylindricalGrid grid = make_grid();
  const std::vector<double> jz =
      jz_of(grid, sum(single_roll(kA), corner_cell(Corner::InnerBase, -kEddy)));
  std::mt19937_64 rng(7);
  for (int blocks : {8, 32, 128, 512, 2048}) {
    const RollAnalysis r =
        analyse_rolls(grid, input_of(grid, noisy_blocks(jz, blocks, 4.0 * kSigma, rng)));
    EXPECT_TRUE(r.roll_class == RollClass::Clockwise ||
                (blocks <= 8 && r.roll_class == RollClass::Unclear))
        << blocks << " blocks: " << roll_class_name(r.roll_class);
    if (blocks >= 128) {
      EXPECT_EQ(count_kind(r, CellKind::Eddy), 1) << blocks;
    }
  }
}

// ---------------------------------------------------------------------------
// Both walls alike

TEST(Rolls, MirroredFlowsGiveMirroredAnswers)
{
  // The inner and the outer wall are treated alike: the analysis of the
  // mirrored blocks (each block's psi mirrored edge for edge, so the noise is
  // mirrored too) is the mirror of the analysis, to round-off.
  const CylindricalGrid grid = make_grid();
  std::vector<std::pair<std::string, Psi>> flows = {{"clockwise", single_roll(kA)},
                                                    {"double", double_roll(0.3 * kA, kA)},
                                                    {"noise", [](double, double) { return 0.0; }}};
  for (Corner corner : kCorners)
    flows.push_back({std::string("clockwise + ") + corner_name(corner),
                     sum(single_roll(kA), corner_cell(corner, -kEddy))});
  std::mt19937_64 rng(8);
  for (const auto &[name, flow] : flows) {
    const Blocks b = noisy_blocks(jz_of(grid, flow), kBlocks, kSigma, rng);
    const RollInput in = input_of(grid, b), mirror = input_of(grid, mirror_blocks(grid, b));
    const RollAnalysis r = analyse_rolls(grid, in), m = analyse_rolls(grid, mirror);
    SCOPED_TRACE(name);
    EXPECT_EQ(m.roll_class, mirror_class(r.roll_class));
    EXPECT_EQ(m.inner.verdict, r.outer.verdict);
    EXPECT_EQ(m.outer.verdict, r.inner.verdict);
    EXPECT_EQ(m.inner.down, r.outer.down);
    EXPECT_EQ(m.inner.up, r.outer.up);
    const double tol = 1e-9 * kA;
    EXPECT_NEAR(m.inner.mean_flux, r.outer.mean_flux, tol);
    EXPECT_NEAR(m.outer.mean_flux, r.inner.mean_flux, tol);
    if (std::isfinite(r.order)) {
      EXPECT_NEAR(m.order, 1.0 - r.order, 1e-9);
      EXPECT_NEAR(m.order_error, r.order_error, 1e-9);
    }
    EXPECT_NEAR(std::fabs(m.strength), std::fabs(r.strength), tol);
    ASSERT_EQ(m.cells.size(), r.cells.size());
    for (std::size_t k = 0; k < r.cells.size(); ++k) {
      EXPECT_EQ(m.cells[k].sign, -r.cells[k].sign);
      EXPECT_EQ(m.cells[k].kind, r.cells[k].kind);
      EXPECT_NEAR(m.cells[k].r, kRi + kRo - r.cells[k].r, 1e-9);
      EXPECT_EQ(m.cells[k].touches_inner, r.cells[k].touches_outer);
      EXPECT_EQ(m.cells[k].edges, r.cells[k].edges);
    }
  }
}

TEST(Rolls, MirroredCornerEddiesBothStaySingle)
{
  // The two base corners, eddy for eddy (the old classifier called the one
  // "unclear", the other "double"): a clockwise roll with an outer-corner
  // eddy and one with an inner-corner eddy are both clockwise, and their
  // mirrors both counterclockwise.
  const CylindricalGrid grid = make_grid();
  std::mt19937_64 rng(11);
  for (Corner corner : {Corner::InnerBase, Corner::OuterBase}) {
    const Psi cw = sum(single_roll(kA), corner_cell(corner, -kEddy));
    EXPECT_EQ(analyse(grid, cw, kBlocks, kSigma, rng).roll_class, RollClass::Clockwise)
        << corner_name(corner);
    EXPECT_EQ(analyse(grid, mirrored(cw), kBlocks, kSigma, rng).roll_class,
              RollClass::Counterclockwise)
        << corner_name(corner);
  }
}

// ---------------------------------------------------------------------------
// The rows and bins that take part

TEST(Rolls, UnreliableBinsNeitherMakeNorHideACell)
{
  // A clear clockwise roll plus, in three bins of a bulk row near the inner
  // wall, a strong steady down- and up-flow such as a handful of grains can
  // leave in sparse bins (constant over the blocks, so its block error is
  // small). Seen, it makes a counterclockwise cell there; with those bins
  // marked unreliable no cell is listed there and the class is unchanged.
  const CylindricalGrid grid = make_grid();
  std::vector<double> jz = jz_of(grid, single_roll(kA));
  const int row = 12;
  jz[grid.bin(5, row)] -= 400.0;
  jz[grid.bin(7, row)] += 400.0 *
                          (grid.r_edge(6) * grid.r_edge(6) - grid.r_edge(5) * grid.r_edge(5)) /
                          (grid.r_edge(8) * grid.r_edge(8) - grid.r_edge(7) * grid.r_edge(7));
  std::mt19937_64 rng(31);
  RollInput in = input_of(grid, noisy_blocks(jz, kBlocks, 0.1 * kSigma, rng));
  auto spurious = [&](const RollAnalysis &r) {
    return std::count_if(r.cells.begin(), r.cells.end(), [&](const RollCell &c) {
      return c.sign < 0 && std::fabs(c.z - grid.z_centre(row)) < 1e-9;
    });
  };
  const RollAnalysis seen = analyse_rolls(grid, in);
  EXPECT_EQ(spurious(seen), 1);
  for (int ir = 5; ir <= 7; ++ir) {
    in.reliable[grid.bin(ir, row)] = false;
    in.count[grid.bin(ir, row)] = 0.3;
  }
  const RollAnalysis masked = analyse_rolls(grid, in);
  EXPECT_EQ(spurious(masked), 0);
  EXPECT_EQ(masked.roll_class, RollClass::Clockwise);
}

TEST(Rolls, EmptyBinsAtTheWallsAreUsable)
{
  // Centre counting leaves the strip of half a diameter at each wall empty
  // (count 0, unreliable): its flux is exactly 0 in every block, so the wall
  // bands still count. The roll stays classified.
  const CylindricalGrid grid = make_grid();
  std::vector<double> jz = jz_of(grid, single_roll(kA));
  std::mt19937_64 rng(12);
  Blocks b = noisy_blocks(jz, kBlocks, kSigma, rng);
  const int nr = grid.nr();
  for (auto &block : b.jz)
    for (int iz = 0; iz < grid.nz(); ++iz)
      block[grid.bin(0, iz)] = block[grid.bin(nr - 1, iz)] = 0.0;
  RollInput in = input_of(grid, b);
  for (int iz = 0; iz < grid.nz(); ++iz)
    for (int ir : {0, nr - 1}) {
      in.reliable[grid.bin(ir, iz)] = false;
      in.count[grid.bin(ir, iz)] = 0.0;
    }
  const RollAnalysis r = analyse_rolls(grid, in);
  EXPECT_EQ(r.roll_class, RollClass::Clockwise);
  EXPECT_EQ(r.inner.rows, r.bulk_rows);
  EXPECT_EQ(r.outer.rows, r.bulk_rows);
  // A sparse (not empty) wall strip is not usable: the wall has no rows.
  for (int iz = 0; iz < grid.nz(); ++iz) in.count[grid.bin(0, iz)] = 0.5;
  const RollAnalysis sparse = analyse_rolls(grid, in);
  EXPECT_EQ(sparse.inner.rows, 0);
  EXPECT_EQ(sparse.inner.verdict, WallVerdict::Undecided);
  EXPECT_EQ(sparse.roll_class, RollClass::Unclear);
}

TEST(Rolls, RowsOfTheBaseStrokeDoNotCount)
{
  // A strong counter-rotating eddy confined to the two bottom rows at the
  // inner wall of a clockwise roll. With z_min above them (the base's
  // stroke) it is not seen: no cell reaches below z_min, and the inner wall
  // has no down rows.
  const CylindricalGrid grid = make_grid();
  const Psi flow = sum(single_roll(kA), corner_cell(Corner::InnerBase, -3.0 * kA, 3.0, 1.0));
  std::mt19937_64 rng(77);
  const Blocks b = noisy_blocks(jz_of(grid, flow), kBlocks, 0.1 * kSigma, rng);
  const RollAnalysis all = analyse_rolls(grid, input_of(grid, b));
  EXPECT_GT(all.inner.down, 0);
  const RollAnalysis bulk = analyse_rolls(grid, input_of(grid, b, grid.z_edge(2)));
  EXPECT_EQ(bulk.roll_class, RollClass::Clockwise);
  EXPECT_EQ(bulk.inner.down, 0);
  EXPECT_DOUBLE_EQ(bulk.bulk_z_lo, grid.z_centre(2));
  EXPECT_EQ(bulk.bulk_rows, 16);
  for (const RollCell &c : bulk.cells) EXPECT_GE(c.z_min, grid.z_centre(2));
}

TEST(Rolls, BulkTopFollowsTheGrains)
{
  // Grains in the lower half only, evenly: 90% of them lie below 0.45 H.
  const CylindricalGrid grid = make_grid();
  std::mt19937_64 rng(13);
  RollInput in = input_of(grid, noisy_blocks(jz_of(grid, single_roll(kA)), kBlocks, kSigma, rng));
  for (int iz = 0; iz < grid.nz(); ++iz)
    for (int ir = 0; ir < grid.nr(); ++ir) in.count[grid.bin(ir, iz)] = iz < 10 ? 5.0 : 0.0;
  const RollAnalysis r = analyse_rolls(grid, in);
  EXPECT_NEAR(r.bulk_z_top, 0.45 * kH, 1e-12);
  EXPECT_EQ(r.bulk_rows, 9);    // centres 0.25 to 4.25
  RollCriterion all;
  all.bulk_fraction = 1.0;
  EXPECT_NEAR(analyse_rolls(grid, in, all).bulk_z_top, 0.5 * kH, 1e-12);
}

TEST(Rolls, BlockSeries)
{
  // One row per complete block; the block psi follows the window's extremes,
  // and the blocks average to the window.
  const CylindricalGrid grid = make_grid();
  std::mt19937_64 rng(14);
  const Blocks b = noisy_blocks(jz_of(grid, single_roll(kA)), kBlocks, kSigma, rng);
  const RollAnalysis r = analyse_rolls(grid, input_of(grid, b));
  ASSERT_EQ(r.blocks.size(), static_cast<std::size_t>(kBlocks));
  double mean_psi = 0.0, mean_outer = 0.0;
  for (const auto &row : r.blocks) {
    mean_psi += row.psi_positive / kBlocks;
    mean_outer += row.outer_flux / kBlocks;
    EXPECT_TRUE(std::isfinite(row.order));
  }
  EXPECT_NEAR(mean_psi, r.positive.psi, 1e-9 * kA);
  EXPECT_NEAR(mean_outer, r.outer.mean_flux, 1e-9 * kA);
  // Independent blocks: the lag-1 autocorrelation of 30 is N(-1/30, ~1/30)
  // roughly; |r1| < 0.6 (3.3 sd).
  EXPECT_LT(std::fabs(r.autocorrelation[0]), 0.6);
}

// ---------------------------------------------------------------------------
// Written files, read back

namespace {

// An accumulator fed a steady flow with noise, block by block, through
// grains: one grain per bin of weight 1... 20 of them, with the v_z that
// gives the wanted j_z = sum w v_z / (samples V_bin).
annulus::FieldAccumulator accumulate(const CylindricalGrid &grid, const std::vector<double> &jz,
                                     int blocks, double sigma, std::mt19937_64 &rng)
{
  annulus::FieldAccumulator acc(grid, false, 1);
  std::normal_distribution<double> noise(0.0, sigma);
  for (int block = 0; block < blocks; ++block) {
    annulus::SampleSums sums = acc.empty_sums();
    for (int b = 0; b < grid.nbins(); ++b) {
      const int ir = b % grid.nr(), iz = b / grid.nr();
      const double v = (jz[b] + noise(rng)) * grid.bin_volume(b);
      for (int k = 0; k < 20; ++k) {
        annulus::Grain g{grid.r_centre(ir), 0.0, grid.z_centre(iz), 0.0, 0.0, v / 20.0, 1.0, 0.0};
        acc.add_grain(g, sums);
      }
    }
    acc.commit_sample(sums);
  }
  return acc;
}

std::string temporary_directory(const char *name)
{
  const auto dir = std::filesystem::temp_directory_path() / (std::string("annulus-rolls-") + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

}    // namespace

TEST(FieldFiles, ReadBackGivesTheSameAnalysis)
{
  const CylindricalGrid grid = make_grid();
  std::mt19937_64 rng(15);
  const annulus::FieldAccumulator acc =
      accumulate(grid, jz_of(grid, sum(single_roll(kA), corner_cell(Corner::OuterBase, -kEddy))),
                 40, kSigma, rng);
  annulus::FieldFileSettings s;
  s.source = "test";
  s.diameter = 1.0;
  s.roll_z_min = 0.6;
  s.block_duration = 0.5;
  s.criterion.wall_band = 1.5;
  const annulus::FieldAnalysis a = annulus::analyse_fields(acc, s, {});
  const std::string path = temporary_directory("read-back") + "/fields.txt";
  annulus::write_field_files(path, acc, a, s);

  const annulus::FieldWindow w = annulus::read_field_window(path);
  EXPECT_EQ(w.blocks_in_file, 40);
  EXPECT_EQ(w.first_block, 1);
  EXPECT_EQ(w.last_block, 40);
  EXPECT_DOUBLE_EQ(w.criterion.wall_band, 1.5);
  EXPECT_EQ(w.source, "test");
  const RollAnalysis again = analyse_rolls(w.grid, w.input, w.criterion);
  EXPECT_EQ(again.roll_class, a.rolls.roll_class);
  EXPECT_EQ(again.roll_class, RollClass::Clockwise);
  // The window is written with 8 digits, the blocks' j_z with 4 (their own
  // noise is far larger): the errors agree to about 1e-4.
  EXPECT_NEAR(again.strength, a.rolls.strength, 1e-6 * kA);
  EXPECT_NEAR(again.strength_error, a.rolls.strength_error, 1e-3 * a.rolls.strength_error);
  EXPECT_NEAR(again.order, a.rolls.order, 1e-5);
  EXPECT_EQ(again.cells.size(), a.rolls.cells.size());
  EXPECT_EQ(again.inner.down, a.rolls.inner.down);
  EXPECT_EQ(again.outer.up, a.rolls.outer.up);

  // Blocks 1 to 10 alone: the analysis of an accumulator of those blocks.
  std::mt19937_64 same(15);
  const annulus::FieldAccumulator first_ten =
      accumulate(grid, jz_of(grid, sum(single_roll(kA), corner_cell(Corner::OuterBase, -kEddy))),
                 10, kSigma, same);
  const annulus::FieldAnalysis b = annulus::analyse_fields(first_ten, s, {});
  const annulus::FieldWindow part = annulus::read_field_window(path, 1, 10);
  const RollAnalysis p = analyse_rolls(part.grid, part.input, part.criterion);
  EXPECT_EQ(p.roll_class, b.rolls.roll_class);
  EXPECT_NEAR(p.strength, b.rolls.strength, 1e-4 * kA);
  EXPECT_NEAR(p.order, b.rolls.order, 1e-4);
  EXPECT_EQ(p.blocks.size(), 10u);

  // Bad windows and files.
  EXPECT_THROW(annulus::read_field_window(path, 0, 5), std::runtime_error);
  EXPECT_THROW(annulus::read_field_window(path, 5, 41), std::runtime_error);
  EXPECT_THROW(annulus::read_field_window(path + ".missing"), std::runtime_error);
  {
    std::ofstream old(path + ".old");
    old << "# USER-ANNULUS fields, format 1: (r, z) bins\n";
  }
  try {
    annulus::read_field_window(path + ".old");
    FAIL() << "a format-1 file was read";
  } catch (const std::runtime_error &e) {
    EXPECT_NE(std::string(e.what()).find("format 1 is not supported"), std::string::npos)
        << e.what();
  }
  std::filesystem::remove(path + ".blocks");
  EXPECT_THROW(annulus::read_field_window(path), std::runtime_error);
}

namespace {

// A small written set: an accumulator of `blocks` blocks and its analysis.
struct WrittenSet {
  annulus::FieldAccumulator acc;
  annulus::FieldFileSettings settings;
  annulus::FieldAnalysis analysis;
};

WrittenSet small_set(int blocks, double time, int seed = 3)
{
  const CylindricalGrid grid = make_grid(12, 10);
  std::mt19937_64 rng(seed);
  WrittenSet set{accumulate(grid, jz_of(grid, single_roll(kA)), blocks, kSigma, rng), {}, {}};
  set.settings.source = "test";
  set.settings.diameter = 1.0;
  set.settings.time = time;
  set.settings.criterion.wall_band = 1.5;
  set.analysis = annulus::analyse_fields(set.acc, set.settings, {});
  return set;
}

void write_set(const std::string &path, const WrittenSet &set)
{
  annulus::write_field_files(path, set.acc, set.analysis, set.settings);
}

std::string header_line(const std::string &path, const char *key)
{
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);)
    if (line.rfind(key, 0) == 0) return line;
  return "";
}

int directory_entries(const std::string &dir)
{
  int n = 0;
  for ([[maybe_unused]] const auto &e : std::filesystem::directory_iterator(dir)) ++n;
  return n;
}

}    // namespace

TEST(FieldFiles, MixedSetIsRefusedNamingBothFilesAndValues)
{
  // issue 15, item 4: after a kill, FILE and FILE.blocks may come from
  // different writings; the reader must tell, from the '# time:' and
  // '# samples:' lines every file has.
  const std::string dir = temporary_directory("mixed"), path = dir + "/fields.txt";
  write_set(path, small_set(20, 10.0));
  std::filesystem::copy_file(path + ".blocks", dir + "/old.blocks");
  write_set(path, small_set(30, 15.0));
  EXPECT_NO_THROW(annulus::read_field_window(path));
  std::filesystem::copy_file(dir + "/old.blocks", path + ".blocks",
                             std::filesystem::copy_options::overwrite_existing);
  try {
    annulus::read_field_window(path);
    FAIL() << "a FILE.blocks of another writing was read";
  } catch (const std::runtime_error &e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(path + ".blocks: not from the same writing as " + path +
                             ": time: '10' here, '15' in " + path,
                         0),
              0u)
        << what;
  }
  // The same time but other samples (two writers of one FILE).
  WrittenSet other = small_set(20, 15.0);
  write_set(dir + "/other.txt", other);
  std::filesystem::copy_file(dir + "/other.txt.blocks", path + ".blocks",
                             std::filesystem::copy_options::overwrite_existing);
  try {
    annulus::read_field_window(path);
    FAIL() << "a FILE.blocks of other samples was read";
  } catch (const std::runtime_error &e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("samples: '20 blocks: 20"), std::string::npos) << what;
    EXPECT_NE(what.find("'30 blocks: 30"), std::string::npos) << what;
  }
}

TEST(FieldFiles, FailedWritingLeavesTheWholeOldSet)
{
  // issue 15, items 3 and 4: a writing that fails on its third file (here
  // FILE.r turned into a directory) replaces none: FILE and FILE.z stay
  // those of the old set, and no temporary is left.
  const std::string dir = temporary_directory("failed-writing"), path = dir + "/fields.txt";
  write_set(path, small_set(20, 10.0));
  const std::string old_time = header_line(path, "# time:");
  std::filesystem::remove(path + ".r");
  std::filesystem::create_directory(path + ".r");
  const int before = directory_entries(dir);
  try {
    write_set(path, small_set(30, 15.0));
    FAIL() << "the set was written with FILE.r a directory";
  } catch (const std::runtime_error &e) {
    EXPECT_NE(std::string(e.what()).find(path + ".r is a directory"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(header_line(path, "# time:"), old_time);
  EXPECT_EQ(header_line(path + ".z", "# time:"), old_time);
  EXPECT_EQ(header_line(path + ".blocks", "# time:"), old_time);
  EXPECT_EQ(directory_entries(dir), before);    // no temporaries
  EXPECT_NO_THROW(annulus::read_field_window(path));
  // The check made before a run finds the same problem.
  EXPECT_EQ(annulus::field_files_problem(path, false), path + ".r: " + path + ".r is a directory");
  EXPECT_EQ(annulus::field_files_problem(dir + "/new.txt", true), "");
  EXPECT_EQ(annulus::field_file_paths(dir + "/f", true),
            (std::vector<std::string>{dir + "/f", dir + "/f.z", dir + "/f.r", dir + "/f.modes",
                                      dir + "/f.rolls", dir + "/f.blocks"}));
  EXPECT_EQ(annulus::field_file_paths("/dev/null", true), std::vector<std::string>{"/dev/null"});
}

TEST(FieldFiles, FallbackTakesTheWholeSetWhenFileCannotBeWritten)
{
  // issue 15, item 3: the set goes to the first path that takes it, whole.
  const std::string dir = temporary_directory("fallback");
  const WrittenSet set = small_set(20, 10.0);
  const std::vector<std::string> paths = {dir + "/gone/fields.txt", "/dev/full",
                                          dir + "/fallback.txt", dir + "/second.txt"};
  const annulus::FieldFilesWritten out =
      annulus::write_field_files_to_first(paths, set.acc, set.analysis, set.settings);
  EXPECT_EQ(out.index, 2);
  ASSERT_EQ(out.failures.size(), 2u);
  EXPECT_NE(out.failures[0].find(dir + "/gone: No such file or directory"), std::string::npos)
      << out.failures[0];
  EXPECT_EQ(out.failures[1], "cannot write /dev/full: No space left on device");
  for (const std::string &file : annulus::field_file_paths(dir + "/fallback.txt", false))
    EXPECT_EQ(header_line(file, "# time:"), "# time: 10") << file;
  EXPECT_FALSE(std::filesystem::exists(dir + "/second.txt"));
  EXPECT_NO_THROW(annulus::read_field_window(dir + "/fallback.txt"));
  // None takes it: every reason is given.
  const annulus::FieldFilesWritten none = annulus::write_field_files_to_first(
      {"", dir, "/dev/full"}, set.acc, set.analysis, set.settings);
  EXPECT_EQ(none.index, -1);
  ASSERT_EQ(none.failures.size(), 3u);
  EXPECT_EQ(none.failures[0], "cannot write : an empty file name");
  EXPECT_EQ(none.failures[1], "cannot write " + dir + ": " + dir + " is a directory");
}

TEST(FieldFiles, DevicesAndFifosTakeTheWholeSetInOneOpening)
{
  // issue 15, item 3: /dev/null stays a character device and gets no
  // companions in /dev; a FIFO's reader gets every file of the set in turn
  // from one opening (a reader such as `cat` ends at the first close).
  const WrittenSet set = small_set(20, 10.0);
  write_set("/dev/null", set);
  struct stat st;
  ASSERT_EQ(stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
  EXPECT_FALSE(std::filesystem::exists("/dev/null.z"));
  EXPECT_THROW(write_set("/dev/full", set), std::runtime_error);

  const std::string dir = temporary_directory("fifo-set"), fifo = dir + "/fields.fifo";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  std::vector<std::string> headers;
  std::thread reader([&] {
    std::ifstream in(fifo);
    for (std::string line; std::getline(in, line);)
      if (line.rfind("# USER-ANNULUS fields", 0) == 0) headers.push_back(line);
  });
  bool written = false;
  for (int tries = 0; tries < 500 && !written; ++tries) {
    try {
      write_set(fifo, set);
      written = true;
    } catch (const std::runtime_error &) {    // the reader has not opened it yet
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }
  reader.join();
  EXPECT_TRUE(written);
  EXPECT_EQ(headers, (std::vector<std::string>{
                         "# USER-ANNULUS fields, format 2: (r, z) bins",
                         "# USER-ANNULUS fields, format 2: profiles against height",
                         "# USER-ANNULUS fields, format 2: radial temperature profiles over a "
                         "height band",
                         "# USER-ANNULUS fields, format 2: roll series, one row per complete block",
                         "# USER-ANNULUS fields, format 2: block counts and number fluxes"}));
  EXPECT_EQ(directory_entries(dir), 1);
}

TEST(FieldFiles, OldFixedTemporaryIsHarmless)
{
  // issue 15, item 4: a FILE.part of an earlier version's killed writer
  // (half a file) changes nothing: the set is written and read as if it were
  // not there, and it is left alone (the name may be a user's file).
  const std::string dir = temporary_directory("old-part"), path = dir + "/fields.txt";
  std::ofstream(path + ".part") << "# USER-ANNULUS fields, format 2: (r, z) bins\n0 0 1.5";
  std::ofstream(path + ".blocks.part") << "# USER-ANNULUS fields, format 2: block";
  write_set(path, small_set(20, 10.0));
  const annulus::FieldWindow w = annulus::read_field_window(path);
  EXPECT_EQ(w.blocks_in_file, 20);
  EXPECT_TRUE(std::filesystem::exists(path + ".part"));
  EXPECT_EQ(directory_entries(dir), 7);    // the 5 files and the 2 leftovers
}
