// Issue 15, item 8: a run boundary must be invisible to the boundary
// contacts. A script that loops over short runs (fix pour, if/jump loops,
// "run 1" in a loop) must get the same physics as one run. LAMMPS's setup of
// each run recomputes the forces from the current state, where the velocity
// is the end-of-step one and the timing of the contact's first and last step
// is not known; before the fix, e_b = 0.2 came out 0.2000 in one run but
// 0.2022 as 400 x "run 1" (dt = t_c/100), with the dissipation 0.9% off,
// while "run N pre no" (no setup) was exact. The fixes now give an atom whose
// state is the one the last step left the same force again at setup.
//
// Each case: one grain hits a surface; the rebound, the position, the spin
// and the tallies after one run, after many short runs, after runs of
// "pre no", and after short runs with an atom created between them (as fix
// pour does) must agree to round-off (1e-12 relative; they agree bit for
// bit on one rank).
#include "lammps_session.h"

#include "contact_maps.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using annulus_test::LammpsSession;

namespace {

constexpr double kMass = 1.874e-4, kDiameter = 0.005, kRadius = 0.5 * kDiameter;
constexpr double kStiffness = 1.0e5;    // N/m, Hooke
constexpr double kSpeed = 0.3;          // m/s, normal impact speed
constexpr double kInner = 0.0175, kOuter = 0.0725;
constexpr double kAgreement = 1e-12;

enum class Surface { Base, InnerWall, FrictionalBase };
enum class Schedule { OneRun, ManyRuns, RunsOfSevenSteps, PreNo, AtomsAddedBetweenRuns };

const char *schedule_name(Schedule s)
{
  switch (s) {
  case Schedule::OneRun:
    return "one run";
  case Schedule::ManyRuns:
    return "run 1 repeated";
  case Schedule::RunsOfSevenSteps:
    return "run 7 repeated";
  case Schedule::PreNo:
    return "run 1 pre no post no repeated";
  case Schedule::AtomsAddedBetweenRuns:
    return "run 10 repeated, an atom created far away between runs";
  }
  return "";
}

struct Outcome {
  double restitution;         // rebound / impact normal speed
  double tangential;          // velocity along the surface after the contact
  double spin;                // angular velocity after the contact
  double position;            // the normal coordinate at the end
  double work, dissipated;    // tallies of the surface
};

double contact_time(double e)
{
  return annulus::hooke_contact_time(kStiffness, kMass,
                                     annulus::hooke_gamma_n(e, kStiffness, kMass));
}

// One grain hits the surface at normal incidence (or, on the frictional base,
// obliquely with a tangential speed of 0.2 m/s), dt = t_c/100 with the
// contact starting 0.37 of a step after a step; gravity is off, so that the
// rebound is a pure two-body collision.
Outcome collide(Surface surface, double e, Schedule schedule)
{
  const double t_c = contact_time(e);
  const double dt = t_c / 100.0;
  const double gap = 0.05 * kRadius + 0.37 * kSpeed * dt;
  const int steps = static_cast<int>((gap / kSpeed + 2.0 * t_c) / dt);

  LammpsSession lmp;
  lmp.run(annulus_test::granular_box(0.1, -0.05, 0.1, kStiffness, 0.91, dt, false));
  char lines[1024];
  const double tangential = surface == Surface::FrictionalBase ? 0.2 : 0.0;
  if (surface == Surface::InnerWall) {
    std::snprintf(lines, sizeof(lines),
                  "create_atoms 1 single %.17g 0 0.05 units box\n"
                  "fix surface all annulus/wall granular hooke %.17g %.17g inner %.17g outer "
                  "%.17g\n"
                  "velocity all set %.17g 0 0 units box\n",
                  kInner + kRadius + gap, kStiffness, e, kInner, kOuter, -kSpeed);
  } else {
    const std::string friction =
        surface == Surface::FrictionalBase ? " tangential linear_history 2e4 0.5 0.3" : "";
    std::snprintf(lines, sizeof(lines),
                  "create_atoms 1 single 0.045 0 %.17g units box\n"
                  "fix surface all annulus/base granular hooke %.17g %.17g%s drive sawtooth 0 1\n"
                  "velocity all set 0 %.17g %.17g units box\n",
                  kRadius + gap, kStiffness, e, friction.c_str(), tangential, -kSpeed);
  }
  lmp.run(lines);
  lmp.run("set atom 1 diameter 0.005\nset atom 1 mass 1.874e-4");

  switch (schedule) {
  case Schedule::OneRun:
    lmp.run("run " + std::to_string(steps));
    break;
  case Schedule::ManyRuns:
    for (int k = 0; k < steps; k++) lmp.run("run 1");
    break;
  case Schedule::RunsOfSevenSteps:
    for (int done = 0; done < steps; done += 7)
      lmp.run("run " + std::to_string(std::min(7, steps - done)));
    break;
  case Schedule::PreNo:
    lmp.run("run 1");
    for (int k = 1; k < steps; k++) lmp.run("run 1 pre no post no");
    break;
  case Schedule::AtomsAddedBetweenRuns:
    for (int done = 0, n = 0; done < steps; done += 10, n++) {
      lmp.run("run " + std::to_string(std::min(10, steps - done)));
      // Inside the annulus, far from the surface, the grain and each other.
      std::snprintf(lines, sizeof(lines),
                    "create_atoms 1 single -0.045 %.17g 0.08 units box\n"
                    "set atom %d diameter 0.005\nset atom %d mass 1.874e-4",
                    -0.03 + 0.006 * n, n + 2, n + 2);
      if (n < 10) lmp.run(lines);
    }
    break;
  }

  const std::vector<double> v = lmp.gather("v", 3), x = lmp.gather("x", 3),
                            omega = lmp.gather("omega", 3);
  Outcome o{};
  if (surface == Surface::InnerWall) {
    o.restitution = v[0] / kSpeed;
    o.tangential = v[1];
    o.position = x[0];
    o.dissipated = lmp.fix_vector("surface", 0);
  } else {
    o.restitution = v[2] / kSpeed;
    o.tangential = v[1];
    o.position = x[2];
    o.work = lmp.fix_vector("surface", 2);
    o.dissipated = lmp.fix_vector("surface", 3);
  }
  o.spin = omega[0];
  EXPECT_EQ(lmp.fix_vector("surface", 4), 0.0) << "the grain should have left the surface";
  return o;
}

void expect_same(const Outcome &a, const Outcome &b, const std::string &what)
{
  auto close = [](double p, double q, double scale) {
    return std::fabs(p - q) <= kAgreement * scale;
  };
  EXPECT_TRUE(close(a.restitution, b.restitution, std::fabs(b.restitution)))
      << what << ": restitution " << a.restitution << " against " << b.restitution;
  EXPECT_TRUE(close(a.tangential, b.tangential, 0.3))
      << what << ": tangential velocity " << a.tangential << " against " << b.tangential;
  EXPECT_TRUE(close(a.spin, b.spin, 0.3 / kRadius))
      << what << ": spin " << a.spin << " against " << b.spin;
  EXPECT_TRUE(close(a.position, b.position, kDiameter))
      << what << ": position " << a.position << " against " << b.position;
  EXPECT_TRUE(close(a.work, b.work, std::fabs(b.dissipated) + 1e-300))
      << what << ": work " << a.work << " against " << b.work;
  EXPECT_TRUE(close(a.dissipated, b.dissipated, std::fabs(b.dissipated)))
      << what << ": dissipated " << a.dissipated << " against " << b.dissipated;
}

struct Case {
  Surface surface;
  double restitution;
};

class RunBoundary : public ::testing::TestWithParam<Case> {};

TEST_P(RunBoundary, ShortRunsGiveTheSamePhysicsAsOneRun)
{
  const Case c = GetParam();
  const Outcome one = collide(c.surface, c.restitution, Schedule::OneRun);
  // The single run itself rebounds with the configured restitution.
  EXPECT_NEAR(one.restitution / c.restitution, 1.0, 0.005);
  EXPECT_GT(one.dissipated, 0.0);
  std::printf("e = %g: one run %.10f, dissipated %.10g J\n", c.restitution, one.restitution,
              one.dissipated);
  for (Schedule s : {Schedule::ManyRuns, Schedule::RunsOfSevenSteps, Schedule::PreNo,
                     Schedule::AtomsAddedBetweenRuns}) {
    const Outcome other = collide(c.surface, c.restitution, s);
    std::printf("e = %g: %s %.10f, dissipated %.10g J\n", c.restitution, schedule_name(s),
                other.restitution, other.dissipated);
    expect_same(other, one, schedule_name(s));
  }
}

std::string case_name(const ::testing::TestParamInfo<Case> &info)
{
  static const char *const names[] = {"Base", "InnerWall", "FrictionalBase"};
  return std::string(names[static_cast<int>(info.param.surface)]) + "E" +
         std::to_string(static_cast<int>(std::lround(100 * info.param.restitution)));
}

INSTANTIATE_TEST_SUITE_P(Contacts, RunBoundary,
                         ::testing::Values(Case{Surface::Base, 0.2}, Case{Surface::Base, 0.91},
                                           Case{Surface::InnerWall, 0.2},
                                           Case{Surface::FrictionalBase, 0.5}),
                         case_name);

// A grain moved, or given another velocity, between runs is evaluated
// afresh at the setup (its velocity taken as the end-of-step one it is): a
// grain lifted out of a contact in progress gets no contact force at all.
TEST(RunBoundary, AGrainMovedBetweenRunsIsEvaluatedAfresh)
{
  const double t_c = contact_time(0.5);
  LammpsSession lmp;
  lmp.run(annulus_test::granular_box(0.1, -0.05, 0.1, kStiffness, 0.91, t_c / 100.0, false));
  lmp.run("create_atoms 1 single 0.045 0 0.00252 units box\n"
          "set atom 1 diameter 0.005\nset atom 1 mass 1.874e-4\n"
          "velocity all set 0 0 -0.3 units box\n"
          "fix surface all annulus/base granular hooke 1e5 0.5 drive sawtooth 0 1\n"
          "run 60");
  ASSERT_EQ(lmp.fix_vector("surface", 4), 1.0) << "the grain should be in contact";
  lmp.run("set atom 1 z 0.02\nrun 0");
  EXPECT_EQ(lmp.fix_vector("surface", 4), 0.0);
  const std::vector<double> f = lmp.gather("f", 3);
  EXPECT_EQ(f[2], 0.0) << "a stale contact force was applied";
}

}    // namespace
