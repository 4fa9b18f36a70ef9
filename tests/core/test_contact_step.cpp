// The timing of a boundary contact's damping within a velocity-Verlet step
// (annulus_contact_step.h): the end-of-step velocity solve, the crediting
// of a contact's first and last steps against their exact values, and the
// restitution of one Hooke contact integrated as LAMMPS does (velocity
// Verlet, the force evaluated with the half-step velocity) against the
// closed form.
#include "annulus_contact_step.h"
#include "contact_maps.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace {

constexpr double kMass = 1.874e-4;      // kg, the reference grain
constexpr double kRadius = 2.5e-3;      // m
constexpr double kStiffness = 1.0e5;    // N/m

TEST(ContactStep, EndOfStepSpeedSolvesTheHalfKick)
{
  // v1 = v + dt/(2m) (F - c v1) for a linear damper, whatever the force.
  const double dt = 2e-6;
  for (double v : {-0.7, 0.0, 0.3})
    for (double force : {-2.0, 0.0, 5.0})
      for (double c : {0.0, 0.01, 3.0}) {
        const double v1 = annulus::end_of_step_normal_speed(v, force, c, kMass, dt);
        EXPECT_NEAR(v1, v + 0.5 * dt / kMass * (force - c * v1), 1e-15 * (1.0 + std::fabs(v1)));
      }
  // Closed form: a free damper, v1 = v / (1 + c dt / 2m).
  EXPECT_DOUBLE_EQ(annulus::end_of_step_normal_speed(0.5, 0.0, 0.2, 0.1, 0.5), 0.5 / 1.5);
  // No damping: the plain half kick.
  EXPECT_DOUBLE_EQ(annulus::end_of_step_normal_speed(0.5, 2.0, 0.0, 0.1, 0.5), 0.5 + 5.0);
}

TEST(ContactStep, FirstStepIsCreditedFromTheContactsStart)
{
  const double dt = 1e-6;
  // In the middle of a contact, or on a first step that is not approaching,
  // the whole step.
  EXPECT_EQ(annulus::contact_start_weight(false, 1e-6, -0.5, dt), 1.0);
  EXPECT_EQ(annulus::contact_start_weight(true, 1e-6, 0.5, dt), 1.0);
  // Approaching at 0.5 m/s with an overlap of 0.1 um: the contact began
  // 0.2 us = 0.2 dt before t, and lasts the step's second half.
  EXPECT_NEAR(annulus::contact_start_weight(true, 1e-7, -0.5, dt), 0.7, 1e-15);
  // Never more than one step before t.
  EXPECT_EQ(annulus::contact_start_weight(true, 1e-5, -0.5, dt), 1.5);
}

TEST(ContactStep, LastStepIsCreditedUpToTheContactsEnd)
{
  const double dt = 1e-6;
  // Separating at 0.5 m/s, 0.1 um clear: the contact ended 0.2 dt before t,
  // so 0.3 of [t - dt/2, t + dt/2] was in contact.
  EXPECT_NEAR(annulus::contact_end_weight(1e-7, 0.5, dt), 0.3, 1e-15);
  // Ended 0.8 dt before t: the last step's interval was 0.3 dt short, taken
  // back.
  EXPECT_NEAR(annulus::contact_end_weight(4e-7, 0.5, dt), -0.3, 1e-15);
  // At most the last step's half that follows its midpoint.
  EXPECT_EQ(annulus::contact_end_weight(1e-5, 0.5, dt), -0.5);
}

TEST(ContactStep, LimitDampingNeverPulls)
{
  EXPECT_DOUBLE_EQ(annulus::damped_normal_force(2.0, 1.0, 0.5, false), 1.5);
  EXPECT_DOUBLE_EQ(annulus::damped_normal_force(2.0, 1.0, 3.0, false), -1.0);
  EXPECT_EQ(annulus::damped_normal_force(2.0, 1.0, 3.0, true), 0.0);
}

// One grain falling onto a wall at x = 0 at speed v0, integrated as LAMMPS
// does (velocity Verlet, the contact force from the half-step velocity,
// damping c = m gamma_n), with or without the fixes' corrections; returns
// the restitution. `phase` in (0, 1] places the contact's start in a step.
double integrated_restitution(double restitution, double steps_per_contact, double phase,
                              bool corrected)
{
  const double gamma = annulus::hooke_gamma_n(restitution, kStiffness, kMass);
  const double c0 = kMass * gamma;
  const double dt = annulus::hooke_contact_time(kStiffness, kMass, gamma) / steps_per_contact;
  const double v0 = 0.5;
  double x = kRadius + v0 * dt * phase, v = -v0, force = 0.0;
  bool touched = false, bounced = false;
  for (int step = 0; step < 100000; step++) {
    v += 0.5 * dt * force / kMass;
    x += dt * v;
    force = 0.0;
    if (x < kRadius) {
      const double overlap = kRadius - x, elastic = kStiffness * overlap;
      if (corrected) {
        const double c = c0 * annulus::contact_start_weight(!touched, overlap, v, dt);
        const double v_end = annulus::end_of_step_normal_speed(v, elastic, c, kMass, dt);
        force = annulus::damped_normal_force(elastic, c, v_end, false);
      } else {
        force = elastic - c0 * v;
      }
      touched = bounced = true;
    } else if (touched) {
      if (corrected && v > 0.0) {
        const double c = c0 * annulus::contact_end_weight(x - kRadius, v, dt);
        force = -c * annulus::end_of_step_normal_speed(v, 0.0, c, kMass, dt);
      }
      touched = false;
    } else if (bounced) {
      return v / v0;
    }
    v += 0.5 * dt * force / kMass;
  }
  return 0.0;
}

TEST(ContactStep, CorrectedHookeContactHasTheAnalyticRestitution)
{
  // Worst relative error over the contact's start within a step, at
  // dt = t_c / 100: LAMMPS's own damping is first order (2.4% at e = 0.2),
  // the corrected one is 0.1% (docs/contact_models.rst).
  for (double e : {0.2, 0.5, 0.91}) {
    const double exact =
        annulus::hooke_restitution(kStiffness, kMass, annulus::hooke_gamma_n(e, kStiffness, kMass));
    ASSERT_NEAR(exact, e, 1e-12);
    double worst = 0.0, worst_plain = 0.0;
    for (int k = 1; k <= 20; k++) {
      const double phase = k / 20.0;
      worst = std::max(worst, std::fabs(integrated_restitution(e, 100.0, phase, true) / e - 1.0));
      worst_plain = std::max(worst_plain,
                             std::fabs(integrated_restitution(e, 100.0, phase, false) / e - 1.0));
    }
    EXPECT_LT(worst, 1e-3) << "e = " << e;
    if (e == 0.2) {
      EXPECT_GT(worst_plain, 1e-2);
    }
    EXPECT_LT(worst, 0.25 * worst_plain) << "e = " << e;
  }
}

}    // namespace
