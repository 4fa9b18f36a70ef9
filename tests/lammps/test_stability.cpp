// Guards against numerical trouble: the boundary fixes warn once per run of
// a contact deeper than 5% of the grain diameter, warn at a run's start
// when the timestep makes a contact's restitution error exceed 0.5%, and the fixes and the
// compute stop with the atom's ID when a grain's position or velocity is not
// finite (a NaN defeats every geometric test and LAMMPS's neighbour check).
#include "annulus_stability.h"
#include "lammps_session.h"

#include "library.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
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

namespace {

std::string number(double value)
{
  char text[64];
  std::snprintf(text, sizeof(text), "%.17g", value);
  return text;
}

// The timestep warning of the boundary fixes follows the measured
// restitution error of a contact (docs/contact_models.rst, "Stability
// limits"): it warns when the estimated error passes 0.5%. Warnings of one
// grain near two Hooke walls of restitution e, at `steps` steps per wall
// contact.
std::string timestep_warnings(const std::string &law, double restitution, double steps)
{
  double t_c;
  std::string model;
  if (law == "hooke") {
    t_c = annulus::hooke_contact_time(1e5, kMass, annulus::hooke_gamma_n(restitution, 1e5, kMass));
    model = "hooke 1e5 ";
  } else {
    // k_H = 2e8 sqrt(R) at the walls' impact_speed of 0.3 m/s; the convex
    // inner wall's contact is a little shorter than this flat estimate.
    t_c = annulus::hertz_contact_time(2e8 * std::sqrt(0.5 * kDiameter), kMass, 0.3, restitution);
    model = "hertz 2e8 ";
  }
  return annulus_test::warnings_of(
      annulus_test::granular_box(0.1, -0.05, 0.1, 1e5, 0.91, t_c / steps, false) +
      "create_atoms 1 single 0.045 0 0.05 units box\n"
      "set atom 1 diameter 0.005\nset atom 1 mass 1.874e-4\n"
      "fix surface all annulus/wall granular " +
      model + number(restitution) + " inner 0.0175 outer 0.0725 impact_speed 0.3\nrun 0");
}

TEST(TimestepWarning, RecommendedSettingsAreQuietForModerateDamping)
{
  // dt = t_c/20 of the grain-grain contact gives the walls sqrt(2) x 20 =
  // 28 steps: measured errors below 0.3% for Hooke e >= 0.5.
  for (double e : {0.5, 0.79, 0.91, 1.2})
    EXPECT_EQ(timestep_warnings("hooke", e, 28.3), "") << "e = " << e;
  EXPECT_EQ(timestep_warnings("hertz", 0.91, 28.3), "");
}

TEST(TimestepWarning, StrongDampingIsToldItsError)
{
  // Hooke e = 0.1: 1% at t_c/35 (measured), so about 1.6% at 28 steps.
  const std::string hooke = timestep_warnings("hooke", 0.1, 28.3);
  EXPECT_EQ(count_of(hooke, "WARNING"), 2) << hooke;
  EXPECT_NE(hooke.find("outer wall in only 28.3 steps"), std::string::npos) << hooke;
  const double expected =
      100.0 * annulus::restitution_error_estimate(annulus::NormalLaw::Hooke, 0.1, 28.3);
  EXPECT_NEAR(expected, 1.56, 0.01);
  char figure[64];
  std::snprintf(figure, sizeof(figure), "off by about %.2g%%", expected);
  EXPECT_NE(hooke.find(figure), std::string::npos) << hooke;
  // e = 0.2 is still told (about 0.7%); at 50 steps neither is.
  EXPECT_NE(timestep_warnings("hooke", 0.2, 28.3).find("may be off by"), std::string::npos);
  EXPECT_EQ(timestep_warnings("hooke", 0.2, 50.0), "");
  // Hertz e = 0.5 needs t_c/35 for 1%: 28 steps warn.
  EXPECT_NE(timestep_warnings("hertz", 0.5, 28.3).find("may be off by"), std::string::npos);
}

}    // namespace

namespace {

// Warnings of one grain above a static Hooke base (k = 1e5 N/m) of
// restitution e at the timestep dt.
std::string base_timestep_warnings(double restitution, double dt)
{
  char model[128];
  std::snprintf(model, sizeof(model), "hooke 1e5 %.17g", restitution);
  return annulus_test::warnings_of(
      annulus_test::granular_box(0.1, -0.05, 0.1, 1e5, 0.91, dt, false) +
      "create_atoms 1 single 0.045 0 0.05 units box\n"
      "set atom 1 diameter 0.005\nset atom 1 mass 1.874e-4\n"
      "fix base all annulus/base granular " +
      std::string(model) + " drive sawtooth 0 50\nrun 0");
}

// Issue 15, item 14: the timestep warning was calibrated only for e >= 0.1
// (below it took the limit of e = 0.1): a base of e_b = 1e-6 at the
// monolayer's dt = 2 us (307 steps per contact, where the measured error is
// 7%) was not warned of. The limits are now measured down to e = 1e-8.
TEST(TimestepWarning, TinyRestitutionIsWarnedAtTheDefaultSteps)
{
  const double t_c =
      annulus::hooke_contact_time(1e5, kMass, annulus::hooke_gamma_n(1e-6, 1e5, kMass));
  ASSERT_NEAR(t_c / 2e-6, 307.0, 1.0);
  const std::string warned = base_timestep_warnings(1e-6, 2e-6);
  EXPECT_NE(warned.find("Fix annulus/base: the timestep resolves a contact with the base in "
                        "only 306.7 steps"),
            std::string::npos)
      << warned;
  EXPECT_NE(warned.find("its restitution 1e-06 may be off by about 9.1%"), std::string::npos)
      << warned;
  // 0.5% needs 1310 steps; at 2000 it is quiet.
  EXPECT_NE(warned.find("1310 steps keep it below 0.5%"), std::string::npos) << warned;
  EXPECT_EQ(base_timestep_warnings(1e-6, t_c / 2000.0), "");
  // The walls and Hertz contacts alike, at the recommended 28 steps.
  for (double e : {1e-9, 1e-6, 1e-3, 0.05}) {
    EXPECT_NE(timestep_warnings("hooke", e, 28.3).find("may be off by"), std::string::npos) << e;
    EXPECT_NE(timestep_warnings("hertz", e, 28.3).find("may be off by"), std::string::npos) << e;
  }
  // The model of the error at the measured points (docs/contact_models.rst).
  using annulus::NormalLaw;
  EXPECT_NEAR(annulus::restitution_error_estimate(NormalLaw::Hooke, 1e-6, 925.7), 0.01, 1e-12);
  EXPECT_NEAR(annulus::restitution_error_estimate(NormalLaw::Hertz, 1e-8, 5650.3), 0.01, 1e-12);
  // Measured at 303 steps: 7.0% (the estimate, 9.3%, is on the safe side).
  EXPECT_GT(annulus::restitution_error_estimate(NormalLaw::Hooke, 1e-6, 303.35), 0.070);
  // More damping never needs fewer steps, down to e -> 0.
  double last = 0.0;
  for (double e = 2.0; e > 1e-12; e *= 0.7) {
    for (NormalLaw law : {NormalLaw::Hooke, NormalLaw::Hertz}) {
      const double n = annulus::steps_for_one_percent_error(law, e);
      EXPECT_TRUE(std::isfinite(n) && n > 0.0) << e;
    }
    const double n = annulus::steps_for_one_percent_error(NormalLaw::Hooke, e);
    EXPECT_GE(n, last) << e;
    last = n;
  }
}

// Issue 15, item 15: fix gravity defined after the boundary fixes adds its
// force after their end-of-step damping, which then misses it; that was not
// told.
TEST(FixOrder, ForceFixesDefinedAfterTheBoundaryFixesAreWarnedOf)
{
  const std::string setup = annulus_test::granular_box(0.1, -0.05, 0.1, 1e5, 0.91, 2e-6, false) +
                            "create_atoms 1 single 0.045 0 0.0025 units box\n"
                            "set atom 1 diameter 0.005\nset atom 1 mass 1.874e-4\n";
  const std::string base = "fix base all annulus/base granular hooke 1e5 0.5 drive sawtooth 0 50\n";
  const std::string walls =
      "fix walls all annulus/wall granular hooke 1e5 0.5 inner 0.0175 outer 0.0725\n";
  const std::string gravity = "fix late all gravity 9.81 vector 0 0 -1\n";
  const std::string late = annulus_test::warnings_of(setup + base + walls + gravity + "run 0");
  EXPECT_NE(late.find("Fix annulus/base: fix late (style gravity) is defined after this fix"),
            std::string::npos)
      << late;
  EXPECT_NE(late.find("settles too deep"), std::string::npos) << late;
  EXPECT_NE(late.find("Fix annulus/wall: fix late (style gravity)"), std::string::npos) << late;
  // Told once, not at every run.
  EXPECT_EQ(count_of(annulus_test::warnings_of(setup + base + gravity + "run 0\nrun 0\nrun 0"),
                     "is defined after"),
            1);
  // Defined first, or only fixes of the package after: quiet.
  EXPECT_EQ(annulus_test::warnings_of(setup + gravity + base + walls + "run 0"), "");
  EXPECT_EQ(annulus_test::warnings_of(setup + "fix viscous all viscous 1e-6\n" + base + "run 0"),
            "");
  EXPECT_NE(annulus_test::warnings_of(setup + base + "fix viscous all viscous 1e-6\nrun 0")
                .find("fix viscous (style viscous) is defined after"),
            std::string::npos);
}

}    // namespace

namespace {

// Friction acts through torques: a frictional boundary model without an
// integrator of the spins is told so once; with fix nve/sphere, or without
// friction, nothing is said.
std::string rotation_warnings(const std::string &integrator, const std::string &tangential)
{
  std::string box = annulus_test::granular_box(0.1, -0.05, 0.1, 1e5, 0.91, 5e-6, false);
  const std::string sphere = "fix integrate all nve/sphere";
  const std::size_t at = box.find(sphere);
  if (at != std::string::npos) box.replace(at, sphere.size(), "fix integrate all " + integrator);
  return annulus_test::warnings_of(box +
                                   "create_atoms 1 single 0.045 0 0.05 units box\n"
                                   "set atom 1 diameter 0.005\nset atom 1 mass 1.874e-4\n"
                                   "fix surface all annulus/wall granular hooke 1e5 0.79 " +
                                   tangential + " inner 0.0175 outer 0.0725\nrun 0");
}

TEST(RotationWarning, FrictionWithoutASpinIntegratorIsTold)
{
  const std::string friction = "tangential linear_history 28571 0.2857 0.1";
  const std::string plain_nve = rotation_warnings("nve", friction);
  EXPECT_EQ(count_of(plain_nve, "WARNING"), 1) << plain_nve;
  EXPECT_NE(plain_nve.find("no fix integrates the grains' rotation: use fix nve/sphere"),
            std::string::npos)
      << plain_nve;
  EXPECT_EQ(rotation_warnings("nve/sphere", friction), "");
  EXPECT_EQ(rotation_warnings("nve", "tangential linear_nohistory 0 0"), "");
  EXPECT_NE(rotation_warnings("nve", "rolling sds 1000 10 0.05 tangential linear_history 28571 "
                                     "0.2857 0.1")
                .find("exerts torques"),
            std::string::npos);
}

}    // namespace
