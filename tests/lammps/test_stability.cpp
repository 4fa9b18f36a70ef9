// Guards against numerical trouble: the boundary fixes warn once per run of
// a contact deeper than 5% of the grain diameter, and the fixes and the
// compute stop with the atom's ID when a grain's position or velocity is not
// finite (a NaN defeats every geometric test and LAMMPS's neighbour check).
#include "lammps_session.h"

#include "library.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

using annulus_test::LammpsSession;

namespace {

constexpr double kMass = 1.874e-4;    // kg, a 5 mm glass bead
constexpr double kDiameter = 0.005;

// Warnings of a grain dropped from 5 cm onto a static base of stiffness k
// (grain at 1 m/s on impact, bouncing with e = 0.9), over 0.4 s.
std::string warnings_of_drop(double stiffness)
{
  return annulus_test::warnings_of(annulus_test::granular_box(0.1, -0.05, 0.2, 1e5, 0.91, 1e-5) +
                                   "create_atoms 1 single 0.03 0 0.0525 units box\n"
                                   "set atom 1 diameter 0.005\nset atom 1 mass 1.874e-4\n"
                                   "fix base all annulus/base granular hooke " +
                                   std::to_string(stiffness) +
                                   " 0.9 drive sawtooth 0 50\nrun 40000");
}

int count_of(const std::string &text, const std::string &word)
{
  int n = 0;
  for (auto at = text.find(word); at != std::string::npos; at = text.find(word, at + 1)) ++n;
  return n;
}

TEST(OverlapWarning, OncePerRunWhenAContactIsTooSoft)
{
  // Undamped, the deepest overlap of an impact at speed v is
  // v sqrt(m / k): 8.7e-3 sigma at k = 1e5 N/m (no warning), 0.10 sigma at
  // k = 750 N/m (a warning, and only one although the grain bounces on).
  const double deep = 1.0 * std::sqrt(kMass / 750.0) / kDiameter;
  ASSERT_GT(deep, 0.08);
  const std::string soft = warnings_of_drop(750.0);
  EXPECT_EQ(count_of(soft, "overlaps the base by"), 1) << soft;
  EXPECT_NE(soft.find("Fix annulus/base: atom 1 "), std::string::npos) << soft;
  const std::string stiff = warnings_of_drop(1e5);
  EXPECT_EQ(count_of(stiff, "overlaps"), 0) << stiff;
}

// Makes atom 1's vz NaN through the library interface, then runs.
std::string error_with_nan_velocity(const std::string &styles)
{
  LammpsSession lmp;
  lmp.run(annulus_test::granular_box(0.1, -0.05, 0.2, 1e5, 0.91, 2e-6));
  lmp.run("create_atoms 1 single 0.03 0 0.02 units box\n"
          "create_atoms 1 single -0.03 0 0.02 units box\n"
          "set type 1 diameter 0.005\nset type 1 mass 1.874e-4\n" +
          styles + "run 0");
  double v[6] = {0.0, 0.0, std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0, 0.0};
  lammps_scatter_atoms(lmp.handle(), "v", 1, 3, v);
  return lmp.error_of("run 10");
}

TEST(NonFiniteGrain, BoundaryFixesStopNamingTheAtom)
{
  const std::string base = error_with_nan_velocity(
      "fix base all annulus/base granular hooke 1e5 0.9 drive sawtooth 0.001 50\n");
  EXPECT_NE(base.find("Fix annulus/base: atom 1 has a non-finite position"), std::string::npos)
      << base;
  const std::string wall = error_with_nan_velocity(
      "fix walls all annulus/wall granular hooke 1e5 0.8 inner 0.0175 outer 0.0725\n");
  EXPECT_NE(wall.find("Fix annulus/wall: atom 1 has a non-finite"), std::string::npos) << wall;
}

TEST(NonFiniteGrain, BinningStopsBeforeAveragingIt)
{
  const std::string error = error_with_nan_velocity(
      "compute bins all annulus/bin radii 0.0175 0.0725 z 0 0.05 bin 1 1 sigma\n"
      "fix fields all annulus/ave 1 bins file /dev/null\n");
  EXPECT_NE(error.find("Compute annulus/bin: atom 1 has a non-finite"), std::string::npos) << error;
  EXPECT_NE(error.find("nan"), std::string::npos) << error;
}

}    // namespace
