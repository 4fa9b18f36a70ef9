// Annulus geometry (docs/physics.rst sections 1 and 6): contact of a sphere with the
// inner (convex) and outer (concave) cylinder, the inward normal, the cheap
// touches() test, an off-centre axis, no inner wall at R_i = 0, and the
// equal-dissipation line (Eq. 5).
//
// Tolerances: every quantity is a sum or difference of a few O(R_o) lengths
// after one square root, so rounding errors are a few ulp of R_o; kTol below
// is 64 ulp of the largest length used.
#include "annulus_geometry.h"

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <random>

using annulus::AnnulusGeometry;
using annulus::Wall;
using annulus::WallContact;

namespace {

constexpr double kPi = 3.14159265358979323846264338327950288;
// The reference cell in reduced units (R_i = 3.5 sigma, R_o = 14.5 sigma).
constexpr double kRi = 3.5;
constexpr double kRo = 14.5;
constexpr double kRadius = 0.5;    // grain radius sigma / 2
constexpr double kTol = 64.0 * DBL_EPSILON * 20.0;

}    // namespace

TEST(Geometry, InnerWallOverlapAndNormal)
{
  const AnnulusGeometry g(kRi, kRo);
  ASSERT_TRUE(g.has_inner());
  for (double theta : {0.0, 0.3, 1.9, kPi, -2.4}) {
    const double r = 3.8;    // overlap 3.5 + 0.5 - 3.8 = 0.2
    const double x = r * std::cos(theta), y = r * std::sin(theta);
    const WallContact c = g.contact(Wall::Inner, x, y, kRadius);
    EXPECT_NEAR(c.overlap, 0.2, kTol);
    EXPECT_NEAR(c.radial_distance, r, kTol);
    // Convex wall: the normal points away from the axis, into the annulus.
    EXPECT_NEAR(c.normal[0], std::cos(theta), kTol);
    EXPECT_NEAR(c.normal[1], std::sin(theta), kTol);
    EXPECT_NEAR(std::hypot(c.normal[0], c.normal[1]), 1.0, kTol);
    EXPECT_NEAR(g.gap(Wall::Inner, x, y, kRadius), -0.2, kTol);
    EXPECT_TRUE(g.touches(Wall::Inner, x * x + y * y, kRadius));
    // Moving the centre along the normal by the overlap ends the contact.
    const WallContact out =
        g.contact(Wall::Inner, x + c.overlap * c.normal[0], y + c.overlap * c.normal[1], kRadius);
    EXPECT_NEAR(out.overlap, 0.0, kTol);
    // The same grain is far from the outer wall.
    EXPECT_NEAR(g.contact(Wall::Outer, x, y, kRadius).overlap, r + kRadius - kRo, kTol);
    EXPECT_FALSE(g.touches(Wall::Outer, x * x + y * y, kRadius));
  }
  // Exactly touching (centre at R_i + sigma/2): zero overlap, no contact.
  const WallContact c = g.contact(Wall::Inner, 0.0, 4.0, kRadius);
  EXPECT_EQ(c.overlap, 0.0);
  EXPECT_FALSE(g.touches(Wall::Inner, 16.0, kRadius));
}

TEST(Geometry, OuterWallOverlapAndNormal)
{
  const AnnulusGeometry g(kRi, kRo);
  for (double theta : {0.0, 0.7, 2.5, -kPi / 2, -1.1}) {
    const double r = 14.2;    // overlap 14.2 + 0.5 - 14.5 = 0.2
    const double x = r * std::cos(theta), y = r * std::sin(theta);
    const WallContact c = g.contact(Wall::Outer, x, y, kRadius);
    EXPECT_NEAR(c.overlap, 0.2, kTol);
    EXPECT_NEAR(c.radial_distance, r, kTol);
    // Concave wall: the normal points towards the axis, into the annulus.
    EXPECT_NEAR(c.normal[0], -std::cos(theta), kTol);
    EXPECT_NEAR(c.normal[1], -std::sin(theta), kTol);
    EXPECT_NEAR(std::hypot(c.normal[0], c.normal[1]), 1.0, kTol);
    EXPECT_NEAR(g.gap(Wall::Outer, x, y, kRadius), -0.2, kTol);
    EXPECT_TRUE(g.touches(Wall::Outer, x * x + y * y, kRadius));
    const WallContact out =
        g.contact(Wall::Outer, x + c.overlap * c.normal[0], y + c.overlap * c.normal[1], kRadius);
    EXPECT_NEAR(out.overlap, 0.0, kTol);
    EXPECT_FALSE(g.touches(Wall::Inner, x * x + y * y, kRadius));
  }
  // Exactly touching (centre at R_o - sigma/2): zero overlap, no contact.
  EXPECT_EQ(g.contact(Wall::Outer, -14.0, 0.0, kRadius).overlap, 0.0);
  EXPECT_FALSE(g.touches(Wall::Outer, 196.0, kRadius));
}

TEST(Geometry, FreeGrainHasNegativeOverlapAtBothWalls)
{
  const AnnulusGeometry g(kRi, kRo);
  const double x = 6.0, y = -6.0, r = std::sqrt(72.0);
  EXPECT_NEAR(g.contact(Wall::Inner, x, y, kRadius).overlap, kRi + kRadius - r, kTol);
  EXPECT_NEAR(g.contact(Wall::Outer, x, y, kRadius).overlap, r + kRadius - kRo, kTol);
  EXPECT_LT(g.contact(Wall::Inner, x, y, kRadius).overlap, 0.0);
  EXPECT_LT(g.contact(Wall::Outer, x, y, kRadius).overlap, 0.0);
  EXPECT_NEAR(g.gap(Wall::Inner, x, y, kRadius), r - kRi - kRadius, kTol);
  EXPECT_NEAR(g.gap(Wall::Outer, x, y, kRadius), kRo - r - kRadius, kTol);
}

// On the axis the normal is undefined; the header takes it along +x.
TEST(Geometry, NormalOnTheAxisIsAlongX)
{
  const AnnulusGeometry g(kRi, kRo, 1.5, -2.0);
  const WallContact in = g.contact(Wall::Inner, 1.5, -2.0, kRadius);
  EXPECT_EQ(in.radial_distance, 0.0);
  EXPECT_EQ(in.overlap, kRi + kRadius);
  EXPECT_EQ(in.normal[0], 1.0);
  EXPECT_EQ(in.normal[1], 0.0);
  const WallContact out = g.contact(Wall::Outer, 1.5, -2.0, kRadius);
  EXPECT_EQ(out.normal[0], -1.0);
  EXPECT_EQ(out.normal[1], 0.0);
}

// touches(wall, r^2, a) must agree with contact().overlap > 0 everywhere
// (it is the per-step filter in front of contact()). Random points in a box
// covering both walls and beyond, random radii, an off-centre axis; points
// within 1e-9 of a contact boundary (where the square-root-free comparison
// may legitimately round the other way) are skipped.
TEST(Geometry, TouchesAgreesWithContactOverRandomPoints)
{
  const AnnulusGeometry g(kRi, kRo, 2.25, -1.75);
  std::mt19937_64 rng(20250204);
  std::uniform_real_distribution<double> coord(-17.0, 17.0), rad(0.05, 1.5);
  int in_true = 0, in_false = 0, out_true = 0, out_false = 0;
  for (int i = 0; i < 200000; ++i) {
    const double x = g.x0() + coord(rng), y = g.y0() + coord(rng), a = rad(rng);
    const double rsq = g.radial_distance_squared(x, y);
    for (Wall wall : {Wall::Inner, Wall::Outer}) {
      const double overlap = g.contact(wall, x, y, a).overlap;
      if (std::fabs(overlap) < 1e-9) continue;
      const bool touching = g.touches(wall, rsq, a);
      ASSERT_EQ(touching, overlap > 0.0)
          << (wall == Wall::Inner ? "inner" : "outer") << " x " << x << " y " << y << " a " << a;
      int &count =
          wall == Wall::Inner ? (touching ? in_true : in_false) : (touching ? out_true : out_false);
      ++count;
    }
  }
  // Both outcomes occurred at both walls, so the comparison was not vacuous.
  EXPECT_GT(in_true, 1000);
  EXPECT_GT(in_false, 1000);
  EXPECT_GT(out_true, 1000);
  EXPECT_GT(out_false, 1000);
}

// A sphere wider than the outer radius overlaps the outer wall wherever it is.
TEST(Geometry, SphereWiderThanOuterRadiusAlwaysTouchesOuterWall)
{
  const AnnulusGeometry g(kRi, kRo, -3.0, 4.0);
  for (double dx : {0.1, 2.0, 7.5, 13.0, 20.0}) {
    const double x = -3.0 + dx, y = 4.0 - 0.5 * dx, a = kRo + 0.5;
    EXPECT_TRUE(g.touches(Wall::Outer, g.radial_distance_squared(x, y), a));
    EXPECT_GT(g.contact(Wall::Outer, x, y, a).overlap, 0.0);
  }
}

// Shifting the axis to (x0, y0) shifts every result with it.
TEST(Geometry, OffCentreAxis)
{
  const double x0 = 0.125, y0 = -7.75;
  const AnnulusGeometry centred(kRi, kRo), shifted(kRi, kRo, x0, y0);
  EXPECT_EQ(shifted.x0(), x0);
  EXPECT_EQ(shifted.y0(), y0);
  EXPECT_EQ(shifted.inner_radius(), kRi);
  EXPECT_EQ(shifted.outer_radius(), kRo);
  EXPECT_DOUBLE_EQ(shifted.radial_distance_squared(x0 + 3.0, y0 + 4.0), 25.0);
  for (double r : {3.7, 4.1, 9.0, 13.9, 14.3}) {
    for (double theta : {0.2, 2.0, 4.0}) {
      const double x = r * std::cos(theta), y = r * std::sin(theta);
      for (Wall wall : {Wall::Inner, Wall::Outer}) {
        const WallContact a = centred.contact(wall, x, y, kRadius);
        const WallContact b = shifted.contact(wall, x + x0, y + y0, kRadius);
        EXPECT_NEAR(b.overlap, a.overlap, kTol);
        EXPECT_NEAR(b.normal[0], a.normal[0], kTol);
        EXPECT_NEAR(b.normal[1], a.normal[1], kTol);
        EXPECT_NEAR(b.radial_distance, r, kTol);
        EXPECT_EQ(shifted.touches(wall, shifted.radial_distance_squared(x + x0, y + y0), kRadius),
                  centred.touches(wall, x * x + y * y, kRadius));
      }
      EXPECT_EQ(shifted.contains_centre(x + x0, y + y0), centred.contains_centre(x, y));
    }
  }
  // (0, 8) is at r = 8 from the origin but r = 15.75 from (x0, y0).
  EXPECT_TRUE(centred.contains_centre(0.0, 8.0));
  EXPECT_FALSE(shifted.contains_centre(0.0, 8.0));
  EXPECT_TRUE(shifted.touches(Wall::Outer, shifted.radial_distance_squared(0.0, 8.0), kRadius));
  EXPECT_FALSE(shifted.contains_centre(x0, y0));    // on the shifted axis: inside R_i
}

// R_i = 0: a full cylinder, no inner wall anywhere, even on the axis.
TEST(Geometry, NoInnerWallWhenInnerRadiusIsZero)
{
  const AnnulusGeometry g(0.0, kRo, 1.0, 1.0);
  EXPECT_FALSE(g.has_inner());
  for (double rsq : {0.0, 1e-12, 0.01, 0.25, 1.0, 100.0}) {
    EXPECT_FALSE(g.touches(Wall::Inner, rsq, kRadius)) << "rsq " << rsq;
    EXPECT_FALSE(g.touches(Wall::Inner, rsq, 5.0)) << "rsq " << rsq;
  }
  // The outer wall still works, and the axis is inside the cell.
  EXPECT_TRUE(g.contains_centre(1.0, 1.0));
  EXPECT_TRUE(g.touches(Wall::Outer, 14.2 * 14.2, kRadius));
  EXPECT_NEAR(g.contact(Wall::Outer, 1.0 + 14.2, 1.0, kRadius).overlap, 0.2, kTol);
  // A default-constructed geometry has no inner wall either.
  EXPECT_FALSE(AnnulusGeometry().has_inner());
  EXPECT_TRUE(AnnulusGeometry(1e-3, 1.0).has_inner());
}

TEST(Geometry, ContainsCentreIncludesTheWalls)
{
  const AnnulusGeometry g(kRi, kRo);
  EXPECT_TRUE(g.contains_centre(kRi, 0.0));     // on the inner wall (exact)
  EXPECT_TRUE(g.contains_centre(0.0, -kRo));    // on the outer wall (exact)
  EXPECT_TRUE(g.contains_centre(6.0, 8.0));     // r = 10
  EXPECT_FALSE(g.contains_centre(std::nextafter(kRi, 0.0), 0.0));
  EXPECT_FALSE(g.contains_centre(0.0, std::nextafter(kRo, 20.0)));
  EXPECT_FALSE(g.contains_centre(0.0, 0.0));
  EXPECT_FALSE(g.contains_centre(12.0, 9.0));    // r = 15
  EXPECT_FALSE(g.contains_centre(2.0, 2.0));     // r = 2.83 < 3.5
}

TEST(Geometry, CurvatureSign)
{
  // constexpr (usable in constant expressions), checked at run time.
  constexpr int inner = annulus::curvature_sign(Wall::Inner);
  constexpr int outer = annulus::curvature_sign(Wall::Outer);
  EXPECT_EQ(inner, +1);    // convex
  EXPECT_EQ(outer, -1);    // concave
  EXPECT_EQ(annulus::curvature_sign(Wall::Inner), +1);
  EXPECT_EQ(annulus::curvature_sign(Wall::Outer), -1);
}

// Eq. 5: e_ow = 1 - (R_i/R_o)(1 - e_iw); equivalently R_o (1 - e_ow) =
// R_i (1 - e_iw) (equal area-weighted dissipation).
TEST(Geometry, EqualDissipationOuterRestitution)
{
  // 1 - (3.5/14.5) 0.8 = 1 - 5.6/29 = 23.4/29.
  EXPECT_NEAR(annulus::equal_dissipation_outer_restitution(3.5, 14.5, 0.2), 23.4 / 29.0,
              4.0 * DBL_EPSILON);
  EXPECT_NEAR(annulus::equal_dissipation_outer_restitution(3.5, 14.5, 0.2), 0.80689655172413793,
              4.0 * DBL_EPSILON);
  // Dimensional radii give the same (17.5 mm / 72.5 mm).
  EXPECT_NEAR(annulus::equal_dissipation_outer_restitution(0.0175, 0.0725, 0.2), 23.4 / 29.0,
              4.0 * DBL_EPSILON);
  for (double e_iw : {0.2, 0.62, 0.79, 1.0, 1.2}) {
    const double e_ow = annulus::equal_dissipation_outer_restitution(kRi, kRo, e_iw);
    EXPECT_NEAR(kRo * (1.0 - e_ow), kRi * (1.0 - e_iw), 16.0 * DBL_EPSILON * kRo);
    // The outer wall, having the larger area, must dissipate less per impact.
    if (e_iw < 1.0) {
      EXPECT_GT(e_ow, e_iw);
    } else if (e_iw > 1.0) {
      EXPECT_LT(e_ow, e_iw);    // energy-injecting walls: mirrored
    }
  }
  EXPECT_EQ(annulus::equal_dissipation_outer_restitution(kRi, kRo, 1.0), 1.0);
  EXPECT_DOUBLE_EQ(annulus::equal_dissipation_outer_restitution(kRo, kRo, 0.37), 0.37);
  EXPECT_EQ(annulus::equal_dissipation_outer_restitution(0.0, kRo, 0.2), 1.0);
}
