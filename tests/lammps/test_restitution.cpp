// One grain hitting the base (static and moving), the inner wall (convex) and
// the outer wall (concave) at normal incidence rebounds with the configured
// restitution (docs/physics.rst section 7): within 0.5% for Hooke and 1% for Hertz
// at dt = t_c/100, as the issue requires. No gravity, so that the impact is
// a pure two-body collision with a known closing speed.
#include "lammps_session.h"

#include "contact_maps.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

using annulus_test::LammpsSession;

namespace {

constexpr double kDiameter = 0.005;    // m, glass beads of the study
constexpr double kRadius = 0.5 * kDiameter;
constexpr double kMass = 1.874e-4;      // kg
constexpr double kImpactSpeed = 0.3;    // m/s
constexpr double kInnerRadius = 0.0175;
constexpr double kOuterRadius = 0.0725;
constexpr double kHookeStiffness = 1.0e5;    // N/m
constexpr double kHertzStiffness = 2.0e8;    // N/m^2: F = k sqrt(R_eff delta) delta

enum class Target { StaticBase, MovingBase, InnerWall, OuterWall };

struct Case {
  Target target;
  annulus::NormalLaw law;
  double restitution;
};

std::string target_name(Target t)
{
  switch (t) {
  case Target::StaticBase:
    return "StaticBase";
  case Target::MovingBase:
    return "MovingBase";
  case Target::InnerWall:
    return "InnerWall";
  case Target::OuterWall:
    return "OuterWall";
  }
  return "";
}

// Radius of curvature of the surface as the fixes hand it to LAMMPS.
double effective_radius(Target t)
{
  if (t == Target::InnerWall) return kRadius * kInnerRadius / (kRadius + kInnerRadius);
  if (t == Target::OuterWall) return kRadius * kOuterRadius / (kOuterRadius - kRadius);
  return kRadius;
}

double contact_time(const Case &c, double closing_speed)
{
  if (c.law == annulus::NormalLaw::Hooke)
    return annulus::hooke_contact_time(
        kHookeStiffness, kMass, annulus::hooke_gamma_n(c.restitution, kHookeStiffness, kMass));
  const double k_hertz = kHertzStiffness * std::sqrt(effective_radius(c.target));
  return annulus::hertz_contact_time(k_hertz, kMass, closing_speed, c.restitution);
}

// Returns the measured restitution: the ratio of the separating to the
// closing normal speed relative to the surface. The error depends on where
// the contact starts on the timestep grid: `offset` (0 to 1) shifts the start
// by that fraction of one step of travel.
double measure_restitution(const Case &c, double steps_per_contact, double offset)
{
  const double base_speed = (c.target == Target::MovingBase) ? 0.1 : 0.0;
  const double closing_speed = kImpactSpeed + base_speed;
  const double t_c = contact_time(c, closing_speed);
  const double dt = t_c / steps_per_contact;
  const double gap = 0.1 * kRadius + offset * closing_speed * dt;

  LammpsSession lmp;
  lmp.run(annulus_test::granular_box(0.1, -0.05, 0.1, kHookeStiffness, 0.91, dt, false));
  const std::string model =
      (c.law == annulus::NormalLaw::Hooke ? "hooke " + std::to_string(kHookeStiffness)
                                          : "hertz " + std::to_string(kHertzStiffness)) +
      " " + std::to_string(c.restitution);

  double x = 0.5 * (kInnerRadius + kOuterRadius), z = 0.05, vx = 0.0, vz = 0.0;
  std::string fix;
  switch (c.target) {
  case Target::StaticBase:
    z = kRadius + gap;
    vz = -kImpactSpeed;
    fix = "fix surface all annulus/base granular " + model + " drive sawtooth 0 1";
    break;
  case Target::MovingBase:
    // A ramp of 2 A f = 0.1 m/s rising for half a second: constant speed.
    z = kRadius + gap;
    vz = -kImpactSpeed;
    fix = "fix surface all annulus/base granular " + model + " drive ramp 0.05 1";
    break;
  case Target::InnerWall:
    x = kInnerRadius + kRadius + gap;
    vx = -kImpactSpeed;
    fix = "fix surface all annulus/wall granular " + model + " inner " +
          std::to_string(kInnerRadius) + " outer " + std::to_string(kOuterRadius);
    break;
  case Target::OuterWall:
    x = kOuterRadius - kRadius - gap;
    vx = kImpactSpeed;
    fix = "fix surface all annulus/wall granular " + model + " inner " +
          std::to_string(kInnerRadius) + " outer " + std::to_string(kOuterRadius);
    break;
  }
  char lines[512];
  std::snprintf(lines, sizeof(lines),
                "create_atoms 1 single %.17g 0 %.17g units box\n"
                "set atom 1 diameter %.17g\n"
                "set atom 1 mass %.17g\n"
                "velocity all set %.17g 0 %.17g units box\n",
                x, z, kDiameter, kMass, vx, vz);
  lmp.run(lines);
  lmp.run(fix);
  // Approach, the contact, and well clear of it.
  const double duration = gap / closing_speed + 3.0 * t_c;
  lmp.run("run " + std::to_string(static_cast<long>(duration / dt) + 1));

  EXPECT_EQ(
      lmp.fix_vector("surface",
                     c.target == Target::StaticBase || c.target == Target::MovingBase ? 4 : 4),
      0.0)
      << "the grain should have left the surface";
  const std::vector<double> v = lmp.gather("v", 3);
  if (c.target == Target::InnerWall) return v[0] / kImpactSpeed;
  if (c.target == Target::OuterWall) return -v[0] / kImpactSpeed;
  return (v[2] - base_speed) / closing_speed;
}

class Restitution : public ::testing::TestWithParam<Case> {};

TEST_P(Restitution, OneContactRebounds)
{
  const Case c = GetParam();
  const double tolerance = (c.law == annulus::NormalLaw::Hooke) ? 0.005 : 0.01;
  // The error depends on where the contact's start and end fall between
  // steps: at exactly t_c/100 both fall at the same fraction of a step, so
  // the worst case is sought over many starting offsets, and at 1% off as
  // well, where the end falls elsewhere.
  constexpr int kOffsets = 12;
  for (double steps : {100.0, 99.0, 101.0})
    for (int k = 0; k < kOffsets; k++) {
      const double offset = static_cast<double>(k) / kOffsets;
      const double measured = measure_restitution(c, steps, offset);
      EXPECT_NEAR(measured / c.restitution, 1.0, tolerance)
          << target_name(c.target) << " measured " << measured << " configured " << c.restitution
          << " at t_c/" << steps << ", contact starting " << offset << " of a step later";
    }
}

std::vector<Case> all_cases()
{
  std::vector<Case> cases;
  for (Target t : {Target::StaticBase, Target::MovingBase, Target::InnerWall, Target::OuterWall})
    for (annulus::NormalLaw law : {annulus::NormalLaw::Hooke, annulus::NormalLaw::Hertz})
      for (double e : {0.2, 0.62, 0.79, 0.91, 1.0, 1.2}) cases.push_back({t, law, e});
  return cases;
}

std::string case_name(const ::testing::TestParamInfo<Case> &info)
{
  const Case &c = info.param;
  return target_name(c.target) + (c.law == annulus::NormalLaw::Hooke ? "Hooke" : "Hertz") + "E" +
         std::to_string(static_cast<int>(std::lround(100 * c.restitution)));
}

INSTANTIATE_TEST_SUITE_P(AllSurfaces, Restitution, ::testing::ValuesIn(all_cases()), case_name);

// The fixes warn when the timestep makes a contact's estimated restitution
// error exceed 0.5% (for Hooke e = 0.2: below about 33 steps), and say how
// many steps it gets.
std::string warnings_at(double steps_per_contact)
{
  const double t_c = annulus::hooke_contact_time(
      kHookeStiffness, kMass, annulus::hooke_gamma_n(0.2, kHookeStiffness, kMass));
  return annulus_test::warnings_of(
      annulus_test::granular_box(0.1, -0.05, 0.1, kHookeStiffness, 0.91, t_c / steps_per_contact,
                                 false) +
      "create_atoms 1 single 0.045 0 0.05 units box\n"
      "set atom 1 diameter 0.005\nset atom 1 mass 1.874e-4\n"
      "fix surface all annulus/wall granular hooke 1e5 0.2 inner 0.0175 outer 0.0725\n"
      "run 0");
}

TEST(StabilityCheck, WarnsWhenTheRestitutionErrorExceedsHalfAPercent)
{
  const std::string coarse = warnings_at(20.0);
  EXPECT_NE(coarse.find("annulus/wall"), std::string::npos) << coarse;
  EXPECT_NE(coarse.find("inner wall in only 20.0 steps"), std::string::npos) << coarse;
  EXPECT_NE(coarse.find("outer wall in only 20.0 steps"), std::string::npos) << coarse;
  EXPECT_EQ(warnings_at(60.0), "");
}

}    // namespace
