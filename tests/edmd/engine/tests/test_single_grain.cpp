// A single ball on a vibrating base (docs/physics.rst section 7).
#include "engine_test_support.h"

#include <gtest/gtest.h>

namespace annulus::edmd::testing {
namespace {

  // Runs event by event and returns the time and take-off velocity of the
  // next `count` base impacts.
  struct Impact {
    double time, speed;
  };
  std::vector<Impact> next_impacts(Engine &engine, int count)
  {
    std::vector<Impact> out;
    std::uint64_t seen = engine.tallies().base.collisions;
    while (static_cast<int>(out.size()) < count) {
      if (engine.run_until(kInf, 1)) break;    // no event left
      if (engine.tallies().base.collisions != seen) {
        seen = engine.tallies().base.collisions;
        out.push_back({engine.time(), engine.state_now()[0].vz});
      }
    }
    return out;
  }

  EngineConfig single_ball(DriveShape shape, double amplitude, double e_base)
  {
    EngineConfig c = reference_annulus(1.0, 1.0);
    c.drive = BaseDrive(shape, amplitude, 50.0);
    c.e_base = e_base;
    c.tc = 0.0;
    return c;
  }

  std::vector<ParticleState> ball_at(double z, double vz)
  {
    ParticleState p;
    p.x = 9 * kSigma;
    p.y = 0.0;
    p.z = z;
    p.vx = p.vy = 0.0;
    p.vz = vz;
    return {p};
  }

  // Asymmetric sawtooth of zero amplitude: the base stays put but always
  // moves up at V, so the take-off speed follows u' = e u + (1 + e) V and
  // converges to u* = V (1 + e) / (1 - e).
  TEST(SingleBall, ZeroAmplitudeRampTakeOffSpeed)
  {
    const double e = 0.8;
    EngineConfig c = single_ball(DriveShape::Ramp, 0.1 * kSigma, e);
    c.flat_base = true;
    const double v = 2.0 * c.drive.amplitude() * c.drive.frequency();    // ramp speed
    ASSERT_EQ(c.drive.velocity(0.1234), v);
    const double u_star = v * (1.0 + e) / (1.0 - e);
    Engine engine(c, ball_at(0.5 * kSigma + 1e-4, 0.0));
    // The error shrinks by e per impact: 0.8^150 = 3e-15.
    const std::vector<Impact> impacts = next_impacts(engine, 150);
    ASSERT_EQ(impacts.size(), 150u);
    EXPECT_NEAR(impacts.back().speed / u_star, 1.0, 1e-9);
    // The map itself holds impact by impact.
    for (std::size_t k = 1; k < impacts.size(); ++k)
      EXPECT_NEAR(impacts[k].speed, e * impacts[k - 1].speed + (1.0 + e) * v, 1e-12 * u_star);
  }

  // Sinusoidal base A sin(omega t), e = 0.91: the period-1 orbit loses
  // stability at Gamma = 1.0131 by period doubling. Start on the period-1
  // orbit, perturbed, and look at the phases of the impacts after transients.
  std::vector<double> impact_phases(double gamma, int transient, int count)
  {
    const double e = 0.91, f = 50.0, omega = 2.0 * M_PI * f;
    const double amplitude = gamma * kGravity / (omega * omega);
    const EngineConfig c = single_ball(DriveShape::Sine, amplitude, e);
    // Period-1 orbit: flight time 1/f, take-off speed g / (2 f), impact at the
    // phase where the base speed is u (1 - e) / (1 + e), base decelerating.
    const double u = kGravity / (2.0 * f);
    const double phase = std::acos(u * (1.0 - e) / ((1.0 + e) * amplitude * omega));
    const double t0 = phase / omega;
    const double z0 = amplitude * std::sin(phase) + 0.5 * kSigma;
    Engine engine(c, ball_at(z0 + 1e-9, 1.02 * u), t0);
    next_impacts(engine, transient);
    std::vector<double> phases;
    for (const Impact &impact : next_impacts(engine, count)) {
      const double cycles = impact.time * f;
      phases.push_back(cycles - std::floor(cycles));
    }
    return phases;
  }

  TEST(SingleBall, SinePeriodOneBelowThreshold)
  {
    const std::vector<double> phases = impact_phases(1.00, 3000, 20);
    ASSERT_EQ(phases.size(), 20u);
    for (std::size_t k = 1; k < phases.size(); ++k)
      EXPECT_NEAR(phases[k], phases[k - 1], 1e-6) << "impact " << k;
  }

  TEST(SingleBall, SinePeriodDoubledAboveThreshold)
  {
    const std::vector<double> phases = impact_phases(1.03, 3000, 20);
    ASSERT_EQ(phases.size(), 20u);
    for (std::size_t k = 2; k < phases.size(); ++k) {
      EXPECT_NEAR(phases[k], phases[k - 2], 1e-6) << "impact " << k;
      EXPECT_GT(std::fabs(phases[k] - phases[k - 1]), 1e-3) << "impact " << k;
    }
  }

  // On every drive shape each impact happens on the base (the ramp's jump
  // down makes none) and sends the ball up relative to the base; the energy
  // balance holds throughout.
  class BaseShapes : public ::testing::TestWithParam<DriveShape> {};

  TEST_P(BaseShapes, ImpactsLieOnTheBase)
  {
    // A gentle drive (base speeds ~0.05 m/s, e_b = 0.5): flights stay below
    // a few sigma, so round-off stays far below the tolerances.
    const EngineConfig c = single_ball(GetParam(), 0.05 * kSigma, 0.5);
    Engine engine(c, ball_at(1.5 * kSigma, 0.0));
    const double e0 = total_energy(engine);
    std::uint64_t seen = 0;
    int impacts = 0;
    while (impacts < 300) {
      ASSERT_FALSE(engine.run_until(kInf, 1));
      if (engine.tallies().base.collisions == seen) continue;
      seen = engine.tallies().base.collisions;
      ++impacts;
      const double t = engine.time();
      const ParticleState p = engine.state_now()[0];
      EXPECT_NEAR(p.z, c.drive.position(t) + 0.5 * kSigma, 1e-12 * kSigma) << "impact " << impacts;
      EXPECT_GT(p.vz - c.drive.velocity(t), 0.0) << "impact " << impacts;
    }
    const Tallies &t = engine.tallies();
    EXPECT_NEAR((total_energy(engine) - e0 - (t.work_base - total_dissipated(t))) / e0, 0.0, 1e-12);
    EXPECT_LT(engine.max_overlap_seen(), 1e-12);
  }

  // The impacts of a ball of `c`, dropped from 1.5 sigma.
  std::vector<Impact> impacts_of(const EngineConfig &c, int count)
  {
    Engine engine(c, ball_at(1.5 * kSigma, 0.0));
    return next_impacts(engine, count);
  }

  // Issue 15, item 12: a drive phase of 1e17 rad was used as given, and the
  // drive's clock (f t + phase / 2 pi, 1.6e16 cycles) resolved no time at
  // all. BaseDrive reduces the phase modulo 2 pi: the run is exactly the run
  // of the remainder.
  TEST_P(BaseShapes, AHugePhaseRunsLikeItsRemainder)
  {
    EngineConfig huge = single_ball(GetParam(), 0.05 * kSigma, 0.5);
    huge.drive = BaseDrive(GetParam(), 0.05 * kSigma, 50.0, 1e17);
    EngineConfig remainder = huge;
    remainder.drive = BaseDrive(GetParam(), 0.05 * kSigma, 50.0, std::fmod(1e17, 2.0 * M_PI));
    EXPECT_GE(huge.drive.phase(), 0.0);
    EXPECT_LT(huge.drive.phase(), 2.0 * M_PI);
    const auto a = impacts_of(huge, 200), b = impacts_of(remainder, 200);
    ASSERT_EQ(a.size(), 200u);
    ASSERT_EQ(b.size(), 200u);
    for (std::size_t k = 0; k < a.size(); ++k) {
      ASSERT_EQ(a[k].time, b[k].time) << "impact " << k;
      ASSERT_EQ(a[k].speed, b[k].speed) << "impact " << k;
    }
  }

  // The engine follows the drive's time origin (its sawtooth and ramp pieces
  // were found from t, not t - t0): the drive with its origin a quarter
  // period later is the drive with its phase a quarter cycle earlier.
  TEST_P(BaseShapes, FollowsTheDrivesTimeOrigin)
  {
    const double f = 64.0, t0 = 1.0 / 256.0;    // a quarter period, exact
    EngineConfig later = single_ball(GetParam(), 0.05 * kSigma, 0.5);
    later.drive = BaseDrive(GetParam(), 0.05 * kSigma, f, 0.0, 0.0, t0);
    EngineConfig earlier = later;
    earlier.drive = BaseDrive(GetParam(), 0.05 * kSigma, f, -0.5 * M_PI);
    // Every impact on the base, moving up from it.
    Engine engine(later, ball_at(1.5 * kSigma, 0.0));
    std::vector<Impact> a;
    std::uint64_t seen = 0;
    while (a.size() < 100) {
      ASSERT_FALSE(engine.run_until(kInf, 1));
      if (engine.tallies().base.collisions == seen) continue;
      seen = engine.tallies().base.collisions;
      const double t = engine.time();
      const ParticleState p = engine.state_now()[0];
      a.push_back({t, p.vz});
      ASSERT_NEAR(p.z, later.drive.position(t) + 0.5 * kSigma, 1e-12 * kSigma) << a.size();
      ASSERT_GT(p.vz - later.drive.velocity(t), 0.0) << a.size();
    }
    // The same impacts as the earlier phase's, while the two clocks' round-off
    // has not grown (the sine's bounces amplify it).
    const auto b = impacts_of(earlier, 20);
    ASSERT_EQ(b.size(), 20u);
    for (std::size_t k = 0; k < b.size(); ++k) {
      EXPECT_NEAR(a[k].time, b[k].time, 1e-9) << "impact " << k;
      EXPECT_NEAR(a[k].speed, b[k].speed, 1e-9) << "impact " << k;
    }
    EXPECT_LT(engine.max_overlap_seen(), 1e-12);
  }

  // A start where the drive's clock no longer resolves its period (here
  // 5e8 periods from its origin, beyond BaseDrive::kMaxClockPeriods) is
  // refused, naming the drive's clock.
  TEST(SingleBall, AStartBeyondTheDrivesClockIsRefused)
  {
    const EngineConfig c = single_ball(DriveShape::Sawtooth, 0.05 * kSigma, 0.5);
    Snapshot far;
    far.time = 1e7;
    far.particles = ball_at(1.5 * kSigma, 0.0);
    far.particles[0].t_local = far.time;
    try {
      Engine engine(c, far);
      FAIL() << "the engine started at t = 1e7 s";
    } catch (const std::invalid_argument &e) {
      EXPECT_NE(std::string(e.what()).find("the drive's clock reads"), std::string::npos)
          << e.what();
    }
  }

  INSTANTIATE_TEST_SUITE_P(Drives, BaseShapes,
                           ::testing::Values(DriveShape::Sawtooth, DriveShape::Ramp,
                                             DriveShape::Sine));

}    // namespace
}    // namespace annulus::edmd::testing
