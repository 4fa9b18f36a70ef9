// Cylindrical (r, z) binning (docs/physics.rst section 6): the exact area of two
// intersecting disks and the exact volume of a sphere in each annular bin.
//
// References, all independent of the code under test:
// - closed forms: containment, disjoint and tangent disks, the lens of two
//   equal disks; a sphere in one bin; a sphere centred on the axis inside a
//   cylinder, 4 pi/3 (a^3 - (a^2 - R^2)^{3/2}); a sphere cut by a plane (cap
//   pi c^2 (3a - c)/3); Viviani's window, the part of a sphere of radius a
//   inside a cylinder of radius a/2 through its centre, (2/9)(3 pi - 4) a^3.
// - the disk area as the integral over y of the overlap of the two chords at
//   height y (not the lens formula), by Gauss-Legendre quadrature after
//   y = m sin(theta) (removing the square roots at the ends), split at the
//   circles' crossings: converged to ~1e-15 of the area.
// - bin volumes integrated in the other order (the code slices the sphere
//   horizontally): in polar coordinates (rho, phi) in the horizontal plane
//   about the sphere's centre, the column above (rho, phi) is the height
//   interval [-h, h], h = sqrt(a^2 - rho^2), clipped to the bin's z range; the
//   rho integral along each ray is closed form, the phi integral is by
//   quadrature split at every angle where the ray's integrand changes form.
//   Its convergence (32 against 64 panels) is ~1e-14 of the sphere volume and
//   it reproduces Viviani's volume to 1e-15.
// - Monte Carlo with its binomial error bar for a few bins.
// The code claims 1e-10 of the sphere volume (annulus_binning.h); the
// measured worst case over thousands of random bins is ~7e-11, at a bin edge
// through the centre (d = r_e) with d + r_e = a.
#include "annulus_binning.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

using annulus::CylindricalGrid;
using annulus::disk_intersection_area;
using annulus::GridSpec;

namespace {

constexpr double kPi = 3.14159265358979323846264338327950288;
constexpr double kClaim = 1e-10;    // accuracy of sphere_overlaps, of the sphere volume

double sphere_volume(double a)
{
  return 4.0 / 3.0 * kPi * a * a * a;
}

// Gauss-Legendre nodes and weights on [0, 1].
struct Gauss {
  std::vector<double> x, w;
  explicit Gauss(int n) : x(n), w(n)
  {
    for (int i = 0; i < n; ++i) {
      long double z = std::cos(kPi * (i + 0.75) / (n + 0.5)), dp = 1.0L;
      for (int it = 0; it < 200; ++it) {
        long double p0 = 1.0L, p1 = z;
        for (int k = 2; k <= n; ++k) {
          const long double p2 = ((2 * k - 1) * z * p1 - (k - 1) * p0) / k;
          p0 = p1;
          p1 = p2;
        }
        dp = n * (z * p1 - p0) / (z * z - 1.0L);
        const long double step = p1 / dp;
        z -= step;
        if (std::fabs(static_cast<double>(step)) < 1e-19) break;
      }
      x[i] = 0.5 * (1.0 - static_cast<double>(z));
      w[i] = static_cast<double>(1.0L / ((1.0L - z * z) * dp * dp));
    }
  }
};

// Composite Gauss-Legendre of f over [u, v] after u + (v - u) t^2 (3 - 2t),
// which smooths square-root and 3/2-power behaviour at both ends.
double integrate(const std::function<double(double)> &f, double u, double v, int panels)
{
  static const Gauss g(20);
  double sum = 0.0;
  for (int p = 0; p < panels; ++p)
    for (std::size_t i = 0; i < g.x.size(); ++i) {
      const double t = (p + g.x[i]) / panels;
      sum += g.w[i] / panels * 6.0 * t * (1.0 - t) * (v - u) *
             f(u + (v - u) * t * t * (3.0 - 2.0 * t));
    }
  return sum;
}

// Disk of radius a centred at (d, 0) and disk of radius R at the origin: the
// integral over y of the length of the overlap of their chords at height y.
double chord_area(double a, double d, double R)
{
  const double m = std::min(a, R);
  auto overlap = [&](double y) {
    const double ha = std::sqrt(std::max(0.0, a * a - y * y));
    const double hR = std::sqrt(std::max(0.0, R * R - y * y));
    return std::max(0.0, std::min(d + ha, hR) - std::max(d - ha, -hR));
  };
  // y = m sin(theta), theta in [0, pi/2] (the area is even in y).
  auto f = [&](double theta) { return overlap(m * std::sin(theta)) * m * std::cos(theta); };
  std::vector<double> br = {0.0, 0.5 * kPi};
  if (d > 0.0) {
    const double xc = (d * d + R * R - a * a) / (2.0 * d), yc2 = R * R - xc * xc;
    if (yc2 > 0.0 && std::sqrt(yc2) < m) br.push_back(std::asin(std::sqrt(yc2) / m));
  }
  std::sort(br.begin(), br.end());
  double sum = 0.0;
  for (std::size_t i = 0; i + 1 < br.size(); ++i)
    if (br[i + 1] > br[i]) sum += integrate(f, br[i], br[i + 1], 16);
  return 2.0 * sum;
}

// Integral over rho in [rho1, rho2] of rho L(rho), L the length of
// [-h, h] intersected with [s1, s2], h = sqrt(a^2 - rho^2): closed form on
// each rho interval where min(h, s2) and max(-h, s1) keep their form.
double column_integral(double rho1, double rho2, double a, double s1, double s2)
{
  std::vector<double> br = {rho1, rho2};
  for (double s : {s1, s2})
    if (std::fabs(s) < a) {
      const double rc = std::sqrt(a * a - s * s);
      if (rc > rho1 && rc < rho2) br.push_back(rc);
    }
  std::sort(br.begin(), br.end());
  auto h = [&](double r) { return std::sqrt(std::max(0.0, a * a - r * r)); };
  double sum = 0.0;
  for (std::size_t i = 0; i + 1 < br.size(); ++i) {
    const double p = br[i], q = br[i + 1];
    if (!(q > p)) continue;
    const double hm = h(0.5 * (p + q));
    const bool top_h = hm<s2, bottom_h = -hm> s1;
    if ((top_h ? hm : s2) <= (bottom_h ? -hm : s1)) continue;
    const double int_rho_h = (std::pow(h(p), 3) - std::pow(h(q), 3)) / 3.0;
    const double int_rho = 0.5 * (q * q - p * p);
    sum += (top_h ? int_rho_h : s2 * int_rho) - (bottom_h ? -int_rho_h : s1 * int_rho);
  }
  return sum;
}

// Volume of the sphere (radius a, centre at distance d from the axis) inside
// r < R and s1 < z - z_centre < s2, integrated along rays from the centre.
double reference_volume(double a, double d, double R, double s1, double s2, int panels = 32)
{
  if (!(R > 0.0) || !(s2 > s1)) return 0.0;
  auto ray = [&](double phi) {
    const double c = std::cos(phi), s = std::sin(phi);
    const double disc = R * R - d * d * s * s;
    if (disc <= 0.0) return 0.0;
    const double q = std::sqrt(disc);
    const double t1 = std::clamp(-d * c - q, 0.0, a), t2 = std::clamp(-d * c + q, 0.0, a);
    return t2 > t1 ? column_integral(t1, t2, a, s1, s2) : 0.0;
  };
  std::vector<double> br = {0.0, 0.5 * kPi, kPi};
  if (d > 0.0) {
    std::vector<double> radii = {a};
    for (double s : {s1, s2})
      if (std::fabs(s) < a) radii.push_back(std::sqrt(a * a - s * s));
    for (double rc : radii) {
      // directions from the centre to where the circle of radius rc about it
      // crosses the circle r = R
      const double xp = (R * R + d * d - rc * rc) / (2.0 * d), yp2 = R * R - xp * xp;
      if (yp2 > 0.0) br.push_back(std::atan2(std::sqrt(yp2), xp - d));
    }
    if (d > R) br.push_back(kPi - std::asin(R / d));    // rays tangent to r = R
  }
  std::sort(br.begin(), br.end());
  double sum = 0.0;
  for (std::size_t i = 0; i + 1 < br.size(); ++i)
    if (br[i + 1] > br[i]) sum += integrate(ray, br[i], br[i + 1], panels);
  return 2.0 * sum;
}

// Reference volume of the sphere in bin (ir, iz) of a grid.
double reference_bin(const CylindricalGrid &g, double a, double d, double zc, int ir, int iz)
{
  const double s1 = g.z_edge(iz) - zc, s2 = g.z_edge(iz + 1) - zc;
  return reference_volume(a, d, g.r_edge(ir + 1), s1, s2) -
         reference_volume(a, d, g.r_edge(ir), s1, s2);
}

std::map<int, double> overlaps(const CylindricalGrid &g, double x, double y, double z, double a)
{
  std::map<int, double> out;
  g.sphere_overlaps(x, y, z, a, [&](int bin, double v) {
    EXPECT_EQ(out.count(bin), 0u) << "bin " << bin << " visited twice";
    out[bin] = v;
  });
  return out;
}

double total(const std::map<int, double> &v)
{
  double sum = 0.0;
  for (const auto &kv : v) sum += kv.second;
  return sum;
}

}    // namespace

// ---------------------------------------------------------------------------
// disk_intersection_area

TEST(DiskIntersection, Containment)
{
  EXPECT_NEAR(disk_intersection_area(0.3, 0.5, 1.0), kPi * 0.09, 1e-15);
  EXPECT_NEAR(disk_intersection_area(2.0, 1.0, 0.5), kPi * 0.25, 1e-15);
  EXPECT_NEAR(disk_intersection_area(0.3, 0.0, 1.0), kPi * 0.09, 1e-15);
  EXPECT_NEAR(disk_intersection_area(1.0, 0.0, 1.0), kPi, 1e-15);
  // internally tangent (d = R - a), both ways round
  EXPECT_NEAR(disk_intersection_area(0.25, 0.75, 1.0), kPi * 0.0625, 1e-15);
  EXPECT_NEAR(disk_intersection_area(1.0, 0.75, 0.25), kPi * 0.0625, 1e-15);
}

TEST(DiskIntersection, DisjointAndDegenerate)
{
  EXPECT_EQ(disk_intersection_area(0.5, 2.0, 1.0), 0.0);
  EXPECT_EQ(disk_intersection_area(0.5, 1.5, 1.0), 0.0);    // externally tangent
  EXPECT_EQ(disk_intersection_area(0.0, 0.5, 1.0), 0.0);
  EXPECT_EQ(disk_intersection_area(0.5, 0.5, 0.0), 0.0);
  EXPECT_EQ(disk_intersection_area(-1.0, 0.5, 1.0), 0.0);
  // just inside external tangency the lens grows like h^{3/2}, h the depth:
  // its area is 4/3 sqrt(2 a R / (a + R)) h^{3/2} (1 + O(h))
  // (the O(h) correction is ~1e-6 at h = 1e-6). At h = 1e-10 the lens is
  // 1e-15 of the disks and still accurate relatively (an acos form of the
  // lens formula is off by ~1e-4 already at h = 1e-6); the rounding of
  // d = 1.5 - h leaves ~1e-6 relative.
  for (double h : {1e-6, 1e-10}) {
    const double lens = disk_intersection_area(0.5, 1.5 - h, 1.0);
    EXPECT_NEAR(lens, 4.0 / 3.0 * std::sqrt(2.0 * 0.5 / 1.5) * std::pow(h, 1.5), 1e-5 * lens);
  }
}

TEST(DiskIntersection, EqualDisks)
{
  // Half overlap (each centre on the other's circle): r^2 (2 pi/3 - sqrt(3)/2).
  for (double r : {0.5, 1.0, 3.7})
    EXPECT_NEAR(disk_intersection_area(r, r, r), r * r * (2.0 * kPi / 3.0 - std::sqrt(3.0) / 2.0),
                1e-14 * r * r);
  // Lens of equal disks: 2 r^2 acos(d / 2r) - (d / 2) sqrt(4 r^2 - d^2).
  for (double d : {1e-6, 0.1, 0.7, 1.3, 1.99, 2.0 - 1e-9}) {
    const double r = 1.0, exact = 2.0 * r * r * std::acos(d / (2.0 * r)) -
                                  0.5 * d * std::sqrt(4.0 * r * r - d * d);
    EXPECT_NEAR(disk_intersection_area(r, d, r), exact, 1e-14) << "d = " << d;
  }
}

TEST(DiskIntersection, MatchesChordIntegration)
{
  // The chord-overlap quadrature converges to ~1e-15 of the smaller disk; the
  // lens formula loses a few digits near tangencies (cancellation between
  // O(1) terms), so the tolerance is 1e-12 of the smaller disk's area.
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double worst = 0.0;
  for (int k = 0; k < 2000; ++k) {
    const double a = 0.05 + 2.0 * u(rng), R = 0.05 + 2.0 * u(rng);
    double d = 3.0 * u(rng);
    if (k % 4 == 1) d = a + R - 1e-4 * u(rng);               // near external tangency
    if (k % 4 == 2) d = std::fabs(R - a) + 1e-4 * u(rng);    // near internal tangency
    const double area = disk_intersection_area(a, d, R);
    const double ref = chord_area(a, d, R), scale = kPi * std::min(a, R) * std::min(a, R);
    worst = std::max(worst, std::fabs(area - ref) / scale);
    ASSERT_NEAR(area, ref, 1e-12 * scale) << "a = " << a << " d = " << d << " R = " << R;
    ASSERT_NEAR(area, disk_intersection_area(R, d, a), 1e-13 * scale);    // symmetric
  }
  RecordProperty("worst_relative_error", std::to_string(worst));
}

// ---------------------------------------------------------------------------
// The reference integration itself, against closed forms.

TEST(SphereOverlapReference, ClosedForms)
{
  const double a = 0.7, V = sphere_volume(a);
  const double viviani = 2.0 / 9.0 * (3.0 * kPi - 4.0) * a * a * a;
  EXPECT_NEAR(reference_volume(a, a / 2, a / 2, -a, a), viviani, 1e-14 * V);
  EXPECT_NEAR(reference_volume(a, a / 2, a / 2, -a, 0.0), viviani / 2, 1e-14 * V);
  const double R = 0.4, centred = 4.0 / 3.0 * kPi * (std::pow(a, 3) - std::pow(a * a - R * R, 1.5));
  EXPECT_NEAR(reference_volume(a, 0.0, R, -1.0, 1.0), centred, 1e-14 * V);
  const double c = 0.3, cap = kPi * c * c * (3.0 * a - c) / 3.0;
  EXPECT_NEAR(reference_volume(a, 1.1, 5.0, a - c, 1.0), cap, 1e-14 * V);
  EXPECT_NEAR(reference_volume(a, 1.1, 5.0, -1.0, 1.0), V, 1e-14 * V);
}

// ---------------------------------------------------------------------------
// sphere_overlaps

TEST(SphereOverlaps, OneBinWhenWellInside)
{
  const CylindricalGrid g(GridSpec{3.5, 14.5, 11, 0.0, 10.0, 10});
  const double a = 0.3;
  const auto v = overlaps(g, 6.0 * std::cos(2.0), 6.0 * std::sin(2.0), 4.5, a);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v.begin()->first, g.locate(6.0 * std::cos(2.0), 6.0 * std::sin(2.0), 4.5));
  EXPECT_NEAR(v.begin()->second, sphere_volume(a), 1e-14 * sphere_volume(a));
}

TEST(SphereOverlaps, SumsToSphereVolumeInsideTheGrid)
{
  // Fine bins (down to 0.2 a) so that spheres cover many edges, centres
  // anywhere a sphere fits, including on and near the axis.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (const GridSpec &spec :
       {GridSpec{0.0, 4.0, 40, -1.0, 3.0, 40}, GridSpec{2.0, 6.0, 7, 0.0, 4.0, 3}}) {
    const CylindricalGrid g(spec);
    for (int k = 0; k < 300; ++k) {
      const double a = 0.5 * u(rng) + 0.02;
      const double lo = spec.r_lo > 0.0 ? spec.r_lo + a : 0.0;
      double d = lo + (spec.r_hi - a - lo) * u(rng);
      if (k < 10 && spec.r_lo == 0.0) d = 1e-3 * k * a;    // on and near the axis
      const double th = 2.0 * kPi * u(rng);
      const double z = spec.z_lo + a + (spec.z_hi - spec.z_lo - 2.0 * a) * u(rng);
      const auto v = overlaps(g, d * std::cos(th), d * std::sin(th), z, a);
      ASSERT_NEAR(total(v), sphere_volume(a), kClaim * sphere_volume(a)) << "d = " << d;
      for (const auto &kv : v) {
        // visited bins have volume and lie within the sphere's reach
        EXPECT_GT(kv.second, 0.0);
        const int ir = kv.first % g.nr(), iz = kv.first / g.nr();
        EXPECT_LT(g.r_edge(ir), d + a);
        EXPECT_GT(g.r_edge(ir + 1), d - a);
        EXPECT_LT(g.z_edge(iz), z + a);
        EXPECT_GT(g.z_edge(iz + 1), z - a);
      }
    }
  }
}

TEST(SphereOverlaps, ClosedFormCuts)
{
  const double a = 0.5, V = sphere_volume(a);
  // Viviani: grid r in [0, a/2] holds the window, split by a z edge through the centre.
  {
    const CylindricalGrid g(GridSpec{0.0, 0.25, 1, -1.0, 1.0, 2});
    const auto v = overlaps(g, 0.25, 0.0, 0.0, a);
    const double viviani = 2.0 / 9.0 * (3.0 * kPi - 4.0) * a * a * a;
    ASSERT_EQ(v.size(), 2u);
    EXPECT_NEAR(v.at(0), viviani / 2, kClaim * V);
    EXPECT_NEAR(v.at(1), viviani / 2, kClaim * V);
  }
  // On the axis: the bins r < 0.3 and 0.3 < r < 0.6 (edge through the sphere).
  {
    const CylindricalGrid g(GridSpec{0.0, 0.6, 2, -1.0, 1.0, 1});
    const auto v = overlaps(g, 0.0, 0.0, 0.1, a);
    const double inner = 4.0 / 3.0 * kPi * (std::pow(a, 3) - std::pow(a * a - 0.09, 1.5));
    EXPECT_NEAR(v.at(0), inner, kClaim * V);
    EXPECT_NEAR(v.at(1), V - inner, kClaim * V);
  }
}

TEST(SphereOverlaps, MatchesIndependentIntegrationInEveryBin)
{
  // Random grids (bins from 0.1 a to 1.2 a wide, r_lo = 0 or > 0) and
  // centres anywhere the sphere touches the grid, including edges through
  // the centre; every bin compared with the ray integration.
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double a = 0.5, V = sphere_volume(a);
  double worst = 0.0;
  for (int k = 0; k < 400; ++k) {
    GridSpec spec;
    spec.r_lo = k % 3 == 0 ? 0.0 : 0.3 * u(rng);
    spec.nr = 1 + k % 5;
    spec.r_hi = spec.r_lo + spec.nr * (0.05 + 0.55 * u(rng));
    spec.z_lo = -0.6 * u(rng) - 0.05;
    spec.nz = 1 + k % 4;
    spec.z_hi = spec.z_lo + spec.nz * (0.05 + 0.55 * u(rng));
    const CylindricalGrid g(spec);
    double d = std::fabs(spec.r_lo - a + (spec.r_hi - spec.r_lo + 2.0 * a) * u(rng));
    if (k % 6 == 1) d = g.r_edge(static_cast<int>(u(rng) * spec.nr));    // edge through centre
    const double z = 0.2 * (u(rng) - 0.5);
    const auto v = overlaps(g, d * std::cos(1.0), d * std::sin(1.0), z, a);
    for (int ir = 0; ir < g.nr(); ++ir)
      for (int iz = 0; iz < g.nz(); ++iz) {
        const double ref = reference_bin(g, a, d, z, ir, iz);
        const auto it = v.find(g.bin(ir, iz));
        const double got = it == v.end() ? 0.0 : it->second;
        worst = std::max(worst, std::fabs(got - ref) / V);
        ASSERT_NEAR(got, ref, kClaim * V) << "case " << k << " bin (" << ir << ", " << iz << ")";
      }
  }
  RecordProperty("worst_error_of_sphere_volume", std::to_string(worst));
}

TEST(SphereOverlaps, StraddlingEdgesMatchMonteCarlo)
{
  // A sphere straddling a radial and a z edge, off-centre axis; the volume
  // in each of the four bins by Monte Carlo in the sphere's bounding cube:
  // V_cube k / N, standard error V_cube sqrt(p (1 - p) / N). Tolerance 5 sigma.
  GridSpec spec = GridSpec{4.0, 5.0, 2, 0.0, 2.0, 2};
  spec.x0 = 1.5;
  spec.y0 = -0.7;
  const CylindricalGrid g(spec);
  const double a = 0.5, cx = spec.x0 + 4.6 * std::cos(0.4), cy = spec.y0 + 4.6 * std::sin(0.4);
  const double cz = 0.8;
  const auto v = overlaps(g, cx, cy, cz, a);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-a, a);
  const long n = 2000000;
  std::vector<long> hits(g.nbins(), 0);
  for (long i = 0; i < n; ++i) {
    const double dx = u(rng), dy = u(rng), dz = u(rng);
    if (dx * dx + dy * dy + dz * dz > a * a) continue;
    const int b = g.locate(cx + dx, cy + dy, cz + dz);
    if (b >= 0) ++hits[b];
  }
  const double cube = 8.0 * a * a * a;
  for (int b = 0; b < g.nbins(); ++b) {
    const double p = static_cast<double>(hits[b]) / n;
    const double sigma = cube * std::sqrt(p * (1.0 - p) / n);
    ASSERT_GT(p, 0.01) << "every bin holds part of the sphere";
    EXPECT_NEAR(v.at(b), cube * p, 5.0 * sigma) << "bin " << b;
  }
}

TEST(SphereOverlaps, PartialCoverageAtTheGridBoundary)
{
  const double a = 0.5, V = sphere_volume(a);
  const CylindricalGrid g(GridSpec{3.5, 14.5, 11, 0.0, 10.0, 10});
  // through the base: the part above z = 0 is the sphere less a cap of height a - z
  for (double z : {0.3, 0.0, -0.2}) {
    const double c = a - z, cap = kPi * c * c * (3.0 * a - c) / 3.0;
    EXPECT_NEAR(total(overlaps(g, 6.0, 0.0, z, a)), V - cap, kClaim * V) << "z = " << z;
  }
  // through the top
  EXPECT_NEAR(total(overlaps(g, 0.0, 8.0, 9.9, a)), kPi * 0.6 * 0.6 * (1.5 - 0.6) / 3.0,
              kClaim * V);
  // through the inner and the outer grid radius (and a corner)
  for (double d : {3.3, 3.5, 3.9}) {
    EXPECT_NEAR(total(overlaps(g, 0.0, -d, 5.0, a)), V - reference_volume(a, d, 3.5, -1.0, 1.0),
                kClaim * V)
        << "d = " << d;
  }
  for (double d : {14.2, 14.5, 14.9}) {
    EXPECT_NEAR(total(overlaps(g, d, 0.0, 5.0, a)), reference_volume(a, d, 14.5, -1.0, 1.0),
                kClaim * V)
        << "d = " << d;
  }
  EXPECT_NEAR(total(overlaps(g, 14.3, 0.0, 0.1, a)), reference_volume(a, 14.3, 14.5, -0.1, 1.0),
              kClaim * V);
  // outside or just touching: nothing visited
  EXPECT_TRUE(overlaps(g, 2.9, 0.0, 5.0, a).empty());
  EXPECT_TRUE(overlaps(g, 15.0, 0.0, 5.0, a).empty());
  EXPECT_TRUE(overlaps(g, 6.0, 0.0, -0.5, a).empty());
  EXPECT_TRUE(overlaps(g, 6.0, 0.0, 10.6, a).empty());
  EXPECT_TRUE(overlaps(g, 6.0, 0.0, 5.0, 0.0).empty());
}

TEST(SphereOverlaps, OffCentreAxisIsATranslation)
{
  GridSpec shifted = GridSpec{1.0, 4.0, 6, 0.0, 3.0, 6};
  shifted.x0 = -2.0;
  shifted.y0 = 5.0;
  const CylindricalGrid g0(GridSpec{1.0, 4.0, 6, 0.0, 3.0, 6}), g1(shifted);
  const auto v0 = overlaps(g0, 2.2, 1.1, 1.4, 0.45);
  const auto v1 = overlaps(g1, 2.2 - 2.0, 1.1 + 5.0, 1.4, 0.45);
  ASSERT_EQ(v0.size(), v1.size());
  for (const auto &kv : v0) EXPECT_NEAR(v1.at(kv.first), kv.second, 1e-13);
}

#include "annulus_quadrature.h"

// The n-point Gauss-Legendre rule on [0, 1] integrates x^k exactly
// (1 / (k + 1)) for k <= 2n - 1; for k = 2n it falls short by the remainder
// (n!)^4 / ((2n + 1) ((2n)!)^2).
TEST(GaussLegendre, ExactUpToDegreeTwoNMinusOne)
{
  for (int n : {1, 2, 6, 12, 16}) {
    const annulus::GaussLegendre rule = annulus::gauss_legendre(n);
    for (int k = 0; k <= 2 * n; ++k) {
      double sum = 0.0;
      for (int i = 0; i < n; ++i) sum += rule.weight[i] * std::pow(rule.node[i], k);
      if (k <= 2 * n - 1) {
        EXPECT_NEAR(sum, 1.0 / (k + 1), 1e-14) << "n " << n << " k " << k;
      } else if (n <= 6) {
        const double remainder = std::pow(std::tgamma(n + 1.0), 4) /
                                 ((2 * n + 1) * std::pow(std::tgamma(2 * n + 1.0), 2));
        EXPECT_NEAR(1.0 / (k + 1) - sum, remainder, 1e-6 * remainder) << "n " << n;
      }
    }
  }
}

// ---------------------------------------------------------------------------
// Bin counts from widths (issue 15, item 11): one rule for every user of the
// grid, which refuses widths that give more bins than allowed (or than an int
// holds) with a message naming the width, instead of overflowing to one bin.

namespace {

std::string bin_count_error(double lo, double hi, double width, long max_bins = annulus::kMaxBins)
{
  try {
    annulus::bin_count(lo, hi, width, max_bins);
  } catch (const std::invalid_argument &e) {
    return e.what();
  }
  return "";
}

}    // namespace

TEST(BinCount, RoundsTheRangeToWholeBins)
{
  EXPECT_EQ(annulus::bin_count(0.0175, 0.0725, 0.005), 11);
  EXPECT_EQ(annulus::bin_count(0.0, 2.5, 1.0), 3);    // 2.5 rounds up, as std::lround
  EXPECT_EQ(annulus::bin_count(0.0, 0.05, 0.0025), 20);
  EXPECT_EQ(annulus::bin_count(0.0, 1.0, 1.0e30), 1);           // at least one bin
  EXPECT_EQ(annulus::bin_count(0.0, 1.0, 1.0e-7), 10000000);    // exactly the maximum
}

TEST(BinCount, RefusesWidthsThatGiveTooManyBins)
{
  // issue 15, item 11: `bin 1e-30 1 box` gave one radial bin silently.
  const std::string tiny = bin_count_error(0.0175, 0.0725, 1e-30);
  EXPECT_EQ(tiny, "width 1e-30 gives 5.5e+28 bins over 0.055, more than the 10000000 allowed");
  EXPECT_NE(bin_count_error(0.0, 1.0, 0.99e-7), "");      // one more than allowed
  EXPECT_NE(bin_count_error(0.0, 1.0, 1e-3, 999), "");    // a stated maximum
  EXPECT_EQ(annulus::bin_count(0.0, 1.0, 1e-3, 1000), 1000);
  // A maximum beyond int is capped at int: the count always fits.
  const std::string huge = bin_count_error(0.0, 1.0, 1e-10, std::numeric_limits<long>::max());
  EXPECT_NE(huge.find("more than the 2147483647 allowed"), std::string::npos) << huge;
  EXPECT_NE(bin_count_error(0.0, 1.0e300, 1e-300), "");    // the ratio overflows to inf
}

TEST(BinCount, RefusesBadWidthsAndRanges)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(bin_count_error(0.0, 1.0, 0.0), "width 0 must be a finite number > 0");
  EXPECT_EQ(bin_count_error(0.0, 1.0, -0.5), "width -0.5 must be a finite number > 0");
  EXPECT_EQ(bin_count_error(0.0, 1.0, nan), "width nan must be a finite number > 0");
  EXPECT_EQ(bin_count_error(0.0, 1.0, inf), "width inf must be a finite number > 0");
  EXPECT_NE(bin_count_error(1.0, 1.0, 0.1).find("is empty or not finite"), std::string::npos);
  EXPECT_NE(bin_count_error(1.0, 0.0, 0.1), "");
  EXPECT_NE(bin_count_error(0.0, inf, 0.1), "");
  EXPECT_NE(bin_count_error(nan, 1.0, 0.1), "");
}

TEST(BinCount, GridsRefuseMoreBinsThanAllowed)
{
  // issue 15, item 11: nr x nz beyond the maximum (and beyond int, where
  // nbins() would overflow) is refused by the grid itself.
  GridSpec spec;
  spec.nr = 4000;
  spec.nz = 4000;
  try {
    CylindricalGrid grid(spec);
    FAIL() << "a grid of 16000000 bins was made";
  } catch (const std::invalid_argument &e) {
    EXPECT_EQ(std::string(e.what()), "4000 x 4000 = 16000000 bins, more than the 10000000 allowed");
  }
  spec.nr = spec.nz = 46341;    // nr * nz > INT_MAX
  EXPECT_THROW(CylindricalGrid{spec}, std::invalid_argument);
  spec.nr = 10000;
  spec.nz = 1000;
  EXPECT_NO_THROW(CylindricalGrid{spec});
  spec.z_hi = std::numeric_limits<double>::infinity();
  EXPECT_THROW(CylindricalGrid{spec}, std::invalid_argument);
}

TEST(GridDifference, NamesWhatChanged)
{
  // issue 15, item 16: what fix annulus/ave reports of a replaced compute.
  GridSpec a;
  a.nr = 11;
  a.nz = 10;
  EXPECT_EQ(annulus::grid_difference(a, a), "");
  GridSpec b = a;
  b.nr = 22;
  b.ntheta = 8;
  b.x0 = 0.5;
  EXPECT_EQ(annulus::grid_difference(a, b), "nr 11, now 22; sectors 1, now 8; axis x0 0, now 0.5");
}
