// The study's reference values and analysis defaults (annulus_study.h).
#include "annulus_study.h"

#include "annulus_field_file.h"
#include "annulus_geometry.h"

#include <gtest/gtest.h>

using namespace annulus;

namespace {

// The radii in diameters and in metres are the same doubles.
TEST(Study, ReferenceAnnulus)
{
  EXPECT_EQ(reference::kInnerRadiusDiameters * reference::kDiameter, reference::kInnerRadius);
  EXPECT_EQ(reference::kOuterRadiusDiameters * reference::kDiameter, reference::kOuterRadius);
  EXPECT_EQ(reference::kGravityCgs, 100.0 * reference::kGravity);
}

TEST(Study, TemperatureBand)
{
  const HeightBand band = default_temperature_band(-0.01, 0.005);
  EXPECT_DOUBLE_EQ(band.lo, -0.01 + 0.0125);
  EXPECT_DOUBLE_EQ(band.hi, -0.01 + 0.025);
}

TEST(Study, RollRowsStartADiameterAboveTheStroke)
{
  EXPECT_DOUBLE_EQ(roll_rows_bottom(1.12e-3, 0.005), 6.12e-3);
}

// Eq. 5 is reported only with an inner wall: the restitutions are left at 0
// (not reported) without one, the radii always set.
TEST(Study, WallsInTheFieldFileSettings)
{
  FieldFileSettings with, without;
  set_walls(with, AnnulusGeometry(0.0175, 0.0725), 0.79, 0.6);
  EXPECT_EQ(with.inner_radius, 0.0175);
  EXPECT_EQ(with.outer_radius, 0.0725);
  EXPECT_EQ(with.inner_restitution, 0.79);
  EXPECT_EQ(with.outer_restitution, 0.6);
  set_walls(without, AnnulusGeometry(0.0, 0.0725), 0.79, 0.6);
  EXPECT_EQ(without.inner_radius, 0.0);
  EXPECT_EQ(without.outer_radius, 0.0725);
  EXPECT_EQ(without.inner_restitution, 0.0);
  EXPECT_EQ(without.outer_restitution, 0.0);
}

// Where grain centres may be placed: clear of both walls, from the axis on
// without an inner wall.
TEST(Study, CentreRadiiOfPlacedGrains)
{
  const AnnulusGeometry ring(0.0175, 0.0725), disc(0.0, 0.0725);
  EXPECT_DOUBLE_EQ(ring.lowest_centre_radius(0.0025, 1e-9), 0.0175 + 0.0025 + 1e-9);
  EXPECT_DOUBLE_EQ(ring.highest_centre_radius(0.0025, 1e-9), 0.0725 - 0.0025 - 1e-9);
  EXPECT_EQ(ring.lowest_centre_radius(0.0025), 0.0175 + 0.0025);
  EXPECT_EQ(disc.lowest_centre_radius(0.0025, 1e-9), 0.0);
  EXPECT_EQ(disc.highest_centre_radius(0.0025), 0.0725 - 0.0025);
  // A sphere at either radius touches no wall.
  for (double r : {ring.lowest_centre_radius(0.0025), ring.highest_centre_radius(0.0025)}) {
    EXPECT_LE(ring.contact(Wall::Inner, r, 0.0, 0.0025).overlap, 1e-15);
    EXPECT_LE(ring.contact(Wall::Outer, r, 0.0, 0.0025).overlap, 1e-15);
  }
}

}    // namespace
