// Base drive kinematics (docs/physics.rst section 3): the symmetric sawtooth, the
// ramp (asymmetric sawtooth) and the sine, with the sine's phase convention
// for every shape (phase 0, t = 0: mean height, rising).
//
// Tolerances. Exact checks use dyadic amplitudes, frequencies and times, for
// which every operation in the drive is exact, so they compare with ==. The
// other checks are bounded by the rounding of the cycle fraction
// s = f t + phase / (2 pi): an error of a few ulp of |s| moves the position by
// at most (peak speed / f) times that error; kRound below is that bound.
#include "annulus_drive.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

using annulus::BaseDrive;
using annulus::DriveShape;

namespace {

constexpr double kPi = 3.14159265358979323846264338327950288;
constexpr double kTwoPi = 2.0 * kPi;

// The monolayer reference drive of docs/physics.rst section 2 (not dyadic).
constexpr double kA = 1.12e-3;    // m
constexpr double kF = 50.0;       // Hz

// Dyadic drive: all positions and velocities at dyadic cycle fractions exact.
constexpr double kDyA = 0.75;
constexpr double kDyF = 4.0;

const std::vector<DriveShape> kShapes = {DriveShape::Sawtooth, DriveShape::Ramp, DriveShape::Sine};

// Bound on the position error caused by rounding the cycle fraction at time
// t: 8 ulp of (|f t| + |phase|/2pi + 1), times the largest slope ds -> z.
double position_rounding(const BaseDrive &d, double t)
{
  const double s_mag = std::fabs(d.frequency() * t) + std::fabs(d.phase()) / kTwoPi + 1.0;
  return 8.0 * DBL_EPSILON * s_mag * d.peak_speed() / d.frequency() +
         4.0 * DBL_EPSILON * (std::fabs(d.mean_height()) + std::fabs(d.amplitude()));
}

// Cycle fraction computed independently of the drive, for choosing sample
// times away from kinks and jumps.
double fraction(const BaseDrive &d, double t)
{
  const double c = d.frequency() * t + d.phase() / kTwoPi;
  return c - std::floor(c);
}

// Distance of the cycle fraction s from the nearest kink or jump of the shape.
double distance_to_kink(DriveShape shape, double s)
{
  std::vector<double> kinks;
  if (shape == DriveShape::Sawtooth) kinks = {0.25, 0.75};
  if (shape == DriveShape::Ramp) kinks = {0.5};
  double dist = 1.0;
  for (double k : kinks) {
    for (double shift : {-1.0, 0.0, 1.0}) dist = std::min(dist, std::fabs(s - (k + shift)));
  }
  return dist;
}

}    // namespace

TEST(Drive, ParseDriveShapeAcceptsTheThreeNames)
{
  DriveShape shape = DriveShape::Sine;
  ASSERT_TRUE(annulus::parse_drive_shape("sawtooth", shape));
  EXPECT_EQ(shape, DriveShape::Sawtooth);
  ASSERT_TRUE(annulus::parse_drive_shape("ramp", shape));
  EXPECT_EQ(shape, DriveShape::Ramp);
  ASSERT_TRUE(annulus::parse_drive_shape("sine", shape));
  EXPECT_EQ(shape, DriveShape::Sine);
  for (DriveShape s : kShapes) {
    DriveShape back = s == DriveShape::Sine ? DriveShape::Ramp : DriveShape::Sine;
    ASSERT_TRUE(annulus::parse_drive_shape(annulus::drive_shape_name(s), back));
    EXPECT_EQ(back, s);
  }
}

TEST(Drive, ParseDriveShapeRejectsOtherWords)
{
  for (const char *word : {"", "Sine", "SAWTOOTH", "saw", "triangle", "sinusoid", "sine ", " ramp",
                           "ramps", "square", "asymmetric"}) {
    DriveShape shape = DriveShape::Sawtooth;
    EXPECT_FALSE(annulus::parse_drive_shape(word, shape)) << "word '" << word << "'";
  }
}

TEST(Drive, Accessors)
{
  const BaseDrive d(DriveShape::Ramp, kA, kF, 0.3, -0.02);
  EXPECT_EQ(d.shape(), DriveShape::Ramp);
  EXPECT_EQ(d.amplitude(), kA);
  EXPECT_EQ(d.frequency(), kF);
  EXPECT_EQ(d.phase(), 0.3);
  EXPECT_EQ(d.mean_height(), -0.02);
  EXPECT_DOUBLE_EQ(d.period(), 1.0 / kF);
}

// Triangle between -A and +A: 0 rising at s = 0, top at 1/4, 0 falling at
// 1/2, bottom at 3/4. Velocity is right-continuous: at a turning point it is
// the velocity of the piece that starts there.
TEST(Drive, SawtoothTurningPoints)
{
  const BaseDrive d(DriveShape::Sawtooth, kDyA, kDyF);
  const double P = 1.0 / kDyF, V = 4.0 * kDyA * kDyF;
  EXPECT_EQ(d.position(0.0), 0.0);
  EXPECT_EQ(d.velocity(0.0), V);
  EXPECT_EQ(d.position(0.25 * P), kDyA);
  EXPECT_EQ(d.velocity(0.25 * P), -V);
  EXPECT_EQ(d.position(0.5 * P), 0.0);
  EXPECT_EQ(d.velocity(0.5 * P), -V);
  EXPECT_EQ(d.position(0.75 * P), -kDyA);
  EXPECT_EQ(d.velocity(0.75 * P), V);
  EXPECT_EQ(d.position(P), 0.0);
  EXPECT_EQ(d.velocity(P), V);
  // Just before a turning point the previous piece still holds.
  const double eps = 1.0 / 1048576.0;    // 2^-20 of a second, exact
  EXPECT_EQ(d.velocity(0.25 * P - eps), V);
  EXPECT_EQ(d.velocity(0.75 * P - eps), -V);
  EXPECT_EQ(d.position(0.25 * P - eps), kDyA - V * eps);
  EXPECT_EQ(d.position(0.75 * P - eps), -kDyA + V * eps);
}

TEST(Drive, SawtoothInsidePieces)
{
  const BaseDrive d(DriveShape::Sawtooth, kDyA, kDyF);
  const double P = 1.0 / kDyF, V = 4.0 * kDyA * kDyF;
  // s = 1/8: 4 s A; s = 3/8 and 5/8: (2 - 4 s) A; s = 7/8: (4 s - 4) A.
  EXPECT_EQ(d.position(0.125 * P), 0.5 * kDyA);
  EXPECT_EQ(d.velocity(0.125 * P), V);
  EXPECT_EQ(d.position(0.375 * P), 0.5 * kDyA);
  EXPECT_EQ(d.velocity(0.375 * P), -V);
  EXPECT_EQ(d.position(0.625 * P), -0.5 * kDyA);
  EXPECT_EQ(d.velocity(0.625 * P), -V);
  EXPECT_EQ(d.position(0.875 * P), -0.5 * kDyA);
  EXPECT_EQ(d.velocity(0.875 * P), V);
  // Reference drive, non-dyadic: a triangle of slope 4 A f.
  const BaseDrive r(DriveShape::Sawtooth, kA, kF);
  for (double s : {0.05, 0.2, 0.3, 0.6, 0.7, 0.8, 0.95}) {
    double unit = s < 0.25 ? 4.0 * s : (s < 0.75 ? 2.0 - 4.0 * s : 4.0 * s - 4.0);
    const double t = s / kF;
    EXPECT_NEAR(r.position(t), kA * unit, position_rounding(r, t)) << "s = " << s;
    EXPECT_DOUBLE_EQ(r.velocity(t), (s < 0.25 || s > 0.75 ? 4.0 : -4.0) * kA * kF);
  }
}

// The ramp rises from -A to +A at 2 A f over the whole period. With the sine's
// phase convention it is at the mean height rising at s = 0, so it reaches +A
// and jumps back to -A at s = 1/2.
TEST(Drive, RampInsideAndVelocity)
{
  const BaseDrive d(DriveShape::Ramp, kDyA, kDyF);
  const double P = 1.0 / kDyF, V = 2.0 * kDyA * kDyF;
  EXPECT_EQ(d.position(0.0), 0.0);
  EXPECT_EQ(d.position(0.25 * P), 0.5 * kDyA);
  EXPECT_EQ(d.position(0.75 * P), -0.5 * kDyA);
  EXPECT_EQ(d.position(0.125 * P), 0.25 * kDyA);
  EXPECT_EQ(d.position(0.875 * P), -0.25 * kDyA);
  // The velocity is 2 A f everywhere, including at the jump (right-continuous:
  // the new piece rises too).
  for (double s : {0.0, 0.125, 0.25, 0.4375, 0.5, 0.5625, 0.75, 0.999}) {
    EXPECT_EQ(d.velocity(s * P), V) << "s = " << s;
  }
}

TEST(Drive, RampJumpsByTwoAmplitudesAtHalfPeriod)
{
  const BaseDrive d(DriveShape::Ramp, kDyA, kDyF);
  const double P = 1.0 / kDyF, V = 2.0 * kDyA * kDyF;
  const double eps = 1.0 / 1048576.0;
  // Exact at dyadic times: top just before, bottom at the jump.
  EXPECT_EQ(d.position(0.5 * P), -kDyA);
  EXPECT_EQ(d.position(0.5 * P - eps), kDyA - V * eps);
  EXPECT_EQ(d.position(0.5 * P - eps) - d.position(0.5 * P), 2.0 * kDyA - V * eps);

  // Dense scan of the reference drive over five periods: exactly one jump per
  // period, of 2 A (minus the rise during one sample), located at s = 1/2
  // (within one sample); elsewhere the steps are V dt. Phase 0.7 and a
  // negative start make the jump times non-dyadic.
  const BaseDrive r(DriveShape::Ramp, kA, kF, 0.7);
  const int per_period = 1000, periods = 5;
  const double dt = 1.0 / (kF * per_period), Vr = 2.0 * kA * kF;
  const double t0 = -1.3 / kF;
  int jumps = 0;
  for (int i = 0; i < per_period * periods; ++i) {
    const double t = t0 + i * dt;
    const double dz = r.position(t + dt) - r.position(t);
    const double tol = position_rounding(r, t) + position_rounding(r, t + dt);
    if (dz < 0.0) {
      ++jumps;
      // Both pieces rise at V, so the step across the jump is -2 A + V dt.
      EXPECT_NEAR(dz, -2.0 * kA + Vr * dt, tol) << "t = " << t;
      // The jump lies in (t, t + dt]: s = 1/2 is crossed there.
      const double s0 = fraction(r, t), s1 = fraction(r, t + dt);
      EXPECT_TRUE(s0 < 0.5 + 1e-12 && s1 >= 0.5 - 1e-12 && s1 > s0) << s0 << " " << s1;
    } else {
      EXPECT_NEAR(dz, Vr * dt, tol) << "t = " << t;
    }
  }
  EXPECT_EQ(jumps, periods);
}

TEST(Drive, SinePositionAndVelocity)
{
  for (double phase : {0.0, 0.4, -2.1, kPi, 7.0}) {
    const BaseDrive d(DriveShape::Sine, kA, kF, phase);
    for (double t : {0.0, 1.0e-3, 3.7e-3, 0.0151, 0.1234, -0.0077}) {
      const double arg = kTwoPi * kF * t + phase;
      EXPECT_NEAR(d.position(t), kA * std::sin(arg), position_rounding(d, t));
      // Velocity error: 2 pi f times the position bound.
      EXPECT_NEAR(d.velocity(t), kTwoPi * kA * kF * std::cos(arg),
                  kTwoPi * kF * position_rounding(d, t));
    }
  }
  // Turning points and zero crossings (exact dyadic cycle fractions).
  const BaseDrive s(DriveShape::Sine, kDyA, kDyF);
  // Rounding: a few ulp of the amplitude, and of the peak speed.
  const double P = 1.0 / kDyF, vpeak = kTwoPi * kDyA * kDyF;
  const double tol = 4.0 * DBL_EPSILON * kDyA, vtol = 4.0 * DBL_EPSILON * vpeak;
  EXPECT_NEAR(s.position(0.0), 0.0, tol);
  EXPECT_NEAR(s.velocity(0.0), vpeak, vtol);
  EXPECT_NEAR(s.position(0.25 * P), kDyA, tol);
  EXPECT_NEAR(s.velocity(0.25 * P), 0.0, vtol);
  EXPECT_NEAR(s.position(0.5 * P), 0.0, tol);
  EXPECT_NEAR(s.velocity(0.5 * P), -vpeak, vtol);
  EXPECT_NEAR(s.position(0.75 * P), -kDyA, tol);
  EXPECT_NEAR(s.velocity(0.75 * P), 0.0, vtol);
}

// Phase 0, t = 0: mean height, rising, for every shape; a phase is a shift of
// the time by phase / (2 pi f); phase pi/2 puts sawtooth and sine at the top.
TEST(Drive, PhaseConventionForEveryShape)
{
  const double mean = 0.0125;
  for (DriveShape shape : kShapes) {
    const BaseDrive d(shape, kA, kF, 0.0, mean);
    EXPECT_NEAR(d.position(0.0), mean, position_rounding(d, 0.0));
    EXPECT_GT(d.velocity(0.0), 0.0);
    // Rising through the mean: slightly before below, slightly after above.
    EXPECT_LT(d.position(-1.0e-6 / kF), mean);
    EXPECT_GT(d.position(1.0e-6 / kF), mean);

    for (double phase : {0.5 * kPi, 1.0, -2.5, 4.0}) {
      const BaseDrive p(shape, kA, kF, phase, mean);
      const double shift = phase / (kTwoPi * kF);
      for (double t : {0.0, 1.1e-3, 6.3e-3, 0.0179, -0.0042}) {
        if (distance_to_kink(shape, fraction(p, t)) < 1e-9) continue;
        const double tol = position_rounding(p, t) + position_rounding(d, t + shift);
        EXPECT_NEAR(p.position(t), d.position(t + shift), tol)
            << annulus::drive_shape_name(shape) << " phase " << phase << " t " << t;
        EXPECT_NEAR(p.velocity(t), d.velocity(t + shift), kTwoPi * kF * tol);
      }
    }
  }
  const BaseDrive saw(DriveShape::Sawtooth, kDyA, kDyF, 0.5 * kPi);
  EXPECT_NEAR(saw.position(0.0), kDyA, 8.0 * DBL_EPSILON);
  const BaseDrive sine(DriveShape::Sine, kDyA, kDyF, 0.5 * kPi);
  EXPECT_NEAR(sine.position(0.0), kDyA, 8.0 * DBL_EPSILON);
  EXPECT_NEAR(sine.velocity(0.0), 0.0, 1e-12);
  // Phase pi: the sawtooth at the mean falling; the ramp has just jumped.
  const BaseDrive saw_pi(DriveShape::Sawtooth, kDyA, kDyF, kPi);
  EXPECT_NEAR(saw_pi.position(0.0), 0.0, 8.0 * DBL_EPSILON);
  EXPECT_LT(saw_pi.velocity(0.0), 0.0);
  const BaseDrive ramp_pi(DriveShape::Ramp, kDyA, kDyF, kPi);
  EXPECT_EQ(ramp_pi.position(0.0), -kDyA);
  // The ramp rises over the whole period from the mean at phase 0, so at
  // phase pi/2 (a quarter period later) it is half-way up, not at the top:
  // the header's "at phase pi/2 it is at the top" holds for sawtooth and
  // sine only (a ramp at the top at pi/2 could not be at the mean at 0).
  const BaseDrive ramp_half(DriveShape::Ramp, kDyA, kDyF, 0.5 * kPi);
  EXPECT_EQ(ramp_half.position(0.0), 0.5 * kDyA);
}

TEST(Drive, MeanHeightShiftsPositionOnly)
{
  for (DriveShape shape : kShapes) {
    const BaseDrive d0(shape, kA, kF, 0.9, 0.0);
    const BaseDrive d1(shape, kA, kF, 0.9, 0.0375);
    for (double t : {0.0, 2.3e-3, 0.0111, -0.0061}) {
      EXPECT_NEAR(d1.position(t) - d0.position(t), 0.0375, 8.0 * DBL_EPSILON * 0.0375);
      EXPECT_EQ(d1.velocity(t), d0.velocity(t));
    }
  }
}

// Sample densely across several periods: the position never jumps by more
// than peak_speed * dt (the sawtooth attains it inside its pieces), and stays
// within [-A, A] about the mean.
TEST(Drive, SawtoothAndSineAreContinuous)
{
  for (DriveShape shape : {DriveShape::Sawtooth, DriveShape::Sine}) {
    const BaseDrive d(shape, kA, kF, 0.37, 0.002);
    const double dt = 1.0 / (kF * 997.0);
    const double t0 = -2.01 / kF;
    double biggest = 0.0;
    for (int i = 0; i < 997 * 6; ++i) {
      const double t = t0 + i * dt;
      const double z0 = d.position(t), z1 = d.position(t + dt);
      const double tol = position_rounding(d, t) + position_rounding(d, t + dt);
      EXPECT_LE(std::fabs(z1 - z0), d.peak_speed() * dt + tol)
          << annulus::drive_shape_name(shape) << " t = " << t;
      EXPECT_LE(std::fabs(z0 - 0.002), kA + tol);
      biggest = std::max(biggest, std::fabs(z1 - z0));
    }
    // The bound is tight: the steepest step is close to peak_speed * dt
    // (sine: the best sampled step is 2 sin(d/2) cos(e) with d = 2 pi/997
    // and |e| <= d/2, so it falls short by at most d^2/24 + d^2/8 < 7e-6).
    EXPECT_GT(biggest, d.peak_speed() * dt * (1.0 - 1e-5));
  }
}

// Inside the pieces the velocity is the slope of the position. Central
// differences with h = 1e-4 P: exact for linear pieces up to rounding
// (2 kRound / 2h); for the sine the truncation error is v''' h^2 / 6 with
// |v'''| <= (2 pi f)^3 A.
TEST(Drive, VelocityIsSlopeOfPosition)
{
  for (DriveShape shape : kShapes) {
    const BaseDrive d(shape, kA, kF, -0.8, 0.01);
    const double h = 1.0e-4 / kF;
    for (int i = 0; i < 400; ++i) {
      const double t = -0.05 + i * 0.000317;
      if (distance_to_kink(shape, fraction(d, t)) < 2.0 * h * kF) continue;
      const double slope = (d.position(t + h) - d.position(t - h)) / (2.0 * h);
      double tol = (position_rounding(d, t + h) + position_rounding(d, t - h)) / (2.0 * h);
      if (shape == DriveShape::Sine) tol += std::pow(kTwoPi * kF, 3) * kA * h * h / 6.0;
      EXPECT_NEAR(d.velocity(t), slope, tol) << annulus::drive_shape_name(shape) << " t " << t;
    }
  }
}

TEST(Drive, Periodicity)
{
  for (DriveShape shape : kShapes) {
    const BaseDrive d(shape, kA, kF, 2.2, -0.001);
    const double P = d.period();
    for (double t : {0.0013, 0.0071, 0.0149, 0.0188}) {
      if (distance_to_kink(shape, fraction(d, t)) < 1e-6) continue;
      for (int n : {-7, -2, -1, 1, 3, 10, 100}) {
        const double tn = t + n * P;
        const double tol = position_rounding(d, t) + position_rounding(d, tn);
        EXPECT_NEAR(d.position(tn), d.position(t), tol)
            << annulus::drive_shape_name(shape) << " n " << n;
        EXPECT_NEAR(d.velocity(tn), d.velocity(t), kTwoPi * kF * tol);
      }
    }
  }
}

// Negative times follow the same formulas: with phase 0 the sawtooth, the
// ramp (away from its jump) and the sine are odd in t, their velocity even.
TEST(Drive, NegativeTimes)
{
  for (DriveShape shape : kShapes) {
    const BaseDrive d(shape, kA, kF);
    for (double t : {0.0007, 0.0031, 0.0052, 0.0093, 0.0137, 0.0311}) {
      if (distance_to_kink(shape, fraction(d, t)) < 1e-6) continue;
      const double tol = 2.0 * position_rounding(d, t);
      EXPECT_NEAR(d.position(-t), -d.position(t), tol) << annulus::drive_shape_name(shape);
      EXPECT_NEAR(d.velocity(-t), d.velocity(t), kTwoPi * kF * tol);
    }
    // Just below zero, where f t + phase/2pi rounds the fraction up to 1.
    for (double t : {-1.0e-300, -1.0e-18, -1.0e-13}) {
      EXPECT_NEAR(d.position(t), d.velocity(0.0) * t, position_rounding(d, t));
      EXPECT_GT(d.velocity(t), 0.0);
    }
  }
  const BaseDrive saw(DriveShape::Sawtooth, kDyA, kDyF);
  EXPECT_EQ(saw.position(-0.25 / kDyF), -kDyA);
  EXPECT_EQ(saw.position(-0.75 / kDyF), kDyA);
  EXPECT_EQ(saw.position(-1.125 / kDyF), -0.5 * kDyA);
  const BaseDrive ramp(DriveShape::Ramp, kDyA, kDyF);
  EXPECT_EQ(ramp.position(-0.5 / kDyF), -kDyA);    // s = 1/2: just jumped
  EXPECT_EQ(ramp.position(-0.25 / kDyF), -0.5 * kDyA);
}

TEST(Drive, PeakSpeed)
{
  const BaseDrive saw(DriveShape::Sawtooth, kA, kF);
  const BaseDrive ramp(DriveShape::Ramp, kA, kF);
  const BaseDrive sine(DriveShape::Sine, kA, kF);
  EXPECT_DOUBLE_EQ(saw.peak_speed(), 4.0 * kA * kF);
  EXPECT_DOUBLE_EQ(ramp.peak_speed(), 2.0 * kA * kF);
  EXPECT_DOUBLE_EQ(sine.peak_speed(), kTwoPi * kA * kF);
  // peak_speed is the largest |velocity| over a period, also for a negative
  // amplitude (an inverted drive); the sine's maximum is sampled at s = 0.
  for (double amplitude : {kA, -kA}) {
    for (DriveShape shape : kShapes) {
      const BaseDrive d(shape, amplitude, kF, 0.0);
      double vmax = 0.0;
      for (int i = 0; i < 1000; ++i) vmax = std::max(vmax, std::fabs(d.velocity(i * 1e-3 / kF)));
      EXPECT_GT(d.peak_speed(), 0.0);
      EXPECT_NEAR(vmax, d.peak_speed(), 1e-12 * d.peak_speed())
          << annulus::drive_shape_name(shape) << " A " << amplitude;
    }
  }
}

// docs/physics.rst section 3: mean |v_b| over a period is 4 A f for the sawtooth
// and (2/pi) A omega for the sine. Midpoint rule with N = 4000 cells: the
// kinks of |cos| at s = 1/4, 3/4 fall on cell boundaries, so the error is at
// most max|f''| / (24 N^2) = 2 pi A f (2 pi)^2 / (24 N^2); the sawtooth's and
// the ramp's |v| are constant and exact up to rounding.
TEST(Drive, MeanAbsoluteSpeedOverAPeriod)
{
  const int N = 4000;
  auto mean_abs_speed = [N](const BaseDrive &d) {
    double sum = 0.0;
    for (int i = 0; i < N; ++i) sum += std::fabs(d.velocity((i + 0.5) / N * d.period()));
    return sum / N;
  };
  const double omega = kTwoPi * kF;
  const double sine_tol = kTwoPi * kA * kF * kTwoPi * kTwoPi / (24.0 * N * N);
  EXPECT_NEAR(mean_abs_speed(BaseDrive(DriveShape::Sawtooth, kA, kF)), 4.0 * kA * kF,
              1e-12 * kA * kF);
  EXPECT_NEAR(mean_abs_speed(BaseDrive(DriveShape::Ramp, kA, kF)), 2.0 * kA * kF, 1e-12 * kA * kF);
  EXPECT_NEAR(mean_abs_speed(BaseDrive(DriveShape::Sine, kA, kF)), (2.0 / kPi) * kA * omega,
              sine_tol);
  // The equivalence 4 A f = (2/pi) A' omega: a sine of amplitude
  // A' = 4 A f pi / (2 omega) (which is A itself) has the sawtooth's mean |v|.
  const double a_sine = 4.0 * kA * kF * kPi / (2.0 * omega);
  EXPECT_NEAR(mean_abs_speed(BaseDrive(DriveShape::Sine, a_sine, kF)),
              mean_abs_speed(BaseDrive(DriveShape::Sawtooth, kA, kF)), sine_tol + 1e-12 * kA * kF);
}

// Issue 15, item 12: the phase is reduced modulo a cycle on input, so that a
// phase p + 2 pi k gives the drive of p, however large k: before, the clock
// f t + phase / (2 pi) lost its fraction once the phase passed about 1e10
// rad (the reference engine then stopped with a misleading error, and looped
// forever from about 6e16 rad) and froze the base at its mean height, still
// with a velocity, from 1e16 rad on.
TEST(Drive, PhaseIsReducedModuloACycle)
{
  for (DriveShape shape : kShapes) {
    for (double p : {0.0, 0.3, 2.2, 6.0}) {
      const BaseDrive d(shape, kA, kF, p, 0.001);
      EXPECT_EQ(d.phase(), p) << "a phase in [0, 2 pi) is kept as given";
      for (double k : {1.0, -1.0, 7.0, -3.0, 1000.0, 1.0e6, -1.0e9, 1.0e12}) {
        const double shifted = p + kTwoPi * k;
        const BaseDrive s(shape, kA, kF, shifted, 0.001);
        EXPECT_GE(s.phase(), 0.0);
        EXPECT_LT(s.phase(), kTwoPi);
        // The given phase is known to half an ulp; its reduction adds k times
        // the rounding of 2 pi (2.5e-16) and one more rounding.
        const double phase_error = 2.0 * std::nextafter(std::fabs(shifted), HUGE_VAL) -
                                   2.0 * std::fabs(shifted) + std::fabs(k) * 2.5e-16 +
                                   4.0 * DBL_EPSILON * kTwoPi;
        for (double t : {0.0, 1.7e-3, 0.0123, -0.0071}) {
          // Away from the kinks, by more than the phase's uncertainty.
          if (distance_to_kink(shape, fraction(d, t)) < 1e-9 + phase_error) continue;
          const double tol =
              2.0 * position_rounding(d, t) + d.peak_speed() / (kTwoPi * kF) * phase_error;
          EXPECT_NEAR(s.position(t), d.position(t), tol)
              << annulus::drive_shape_name(shape) << " p " << p << " k " << k << " t " << t;
          EXPECT_NEAR(s.velocity(t), d.velocity(t), kTwoPi * kF * tol)
              << annulus::drive_shape_name(shape) << " p " << p << " k " << k << " t " << t;
        }
      }
    }
    // Phases far beyond any resolution of a cycle (6e16, 1e300 rad) still
    // give a moving base: over one period it spans [-A, A] and its velocity
    // is the slope of its position.
    for (double huge : {6.0e16, -6.0e16, 1.0e300}) {
      const BaseDrive h(shape, kA, kF, huge);
      EXPECT_GE(h.phase(), 0.0);
      EXPECT_LT(h.phase(), kTwoPi);
      double lowest = HUGE_VAL, highest = -HUGE_VAL;
      for (int i = 0; i < 1000; ++i) {
        const double z = h.position(i / (1000.0 * kF));
        lowest = std::min(lowest, z);
        highest = std::max(highest, z);
      }
      EXPECT_NEAR(highest, kA, 1e-2 * kA) << annulus::drive_shape_name(shape) << " " << huge;
      EXPECT_NEAR(lowest, -kA, 1e-2 * kA) << annulus::drive_shape_name(shape) << " " << huge;
      const double t = 0.0037, h_step = 1.0e-4 / kF;
      if (distance_to_kink(shape, h.phase() / kTwoPi + kF * t) > 4.0 * h_step * kF) {
        const double slope = (h.position(t + h_step) - h.position(t - h_step)) / (2.0 * h_step);
        EXPECT_NEAR(h.velocity(t), slope, 1e-3 * h.peak_speed())
            << annulus::drive_shape_name(shape) << " " << huge;
      }
    }
  }
  // A non-finite phase stays non-finite, for the callers' own checks.
  EXPECT_TRUE(std::isnan(BaseDrive(DriveShape::Sine, kA, kF, HUGE_VAL).phase()));
  EXPECT_TRUE(std::isnan(BaseDrive(DriveShape::Sine, kA, kF, std::nan("")).phase()));
}

// Issue 15, item 12: the time origin t0 shifts the drive's clock, f (t - t0);
// one so far from t = 0 that the clock cannot resolve the period any more
// (beyond 2^22 periods, where a double resolves 2^-30 of a period) is refused
// with a message naming the value: before, LAMMPS's time_origin 1e300 froze
// the base at its mean height while it still imparted its velocity.
TEST(Drive, TimeOriginShiftsTheClockAndIsRefusedWhenUnresolved)
{
  for (DriveShape shape : kShapes) {
    const BaseDrive d(shape, kDyA, kDyF, 0.5, 0.01);
    const BaseDrive shifted(shape, kDyA, kDyF, 0.5, 0.01, 0.375);
    EXPECT_EQ(shifted.time_origin(), 0.375);
    EXPECT_EQ(d.with_time_origin(0.375).time_origin(), 0.375);
    for (double t : {0.0, 0.0625, 0.3125, -0.1875}) {    // dyadic: t + t0 - t0 == t
      EXPECT_EQ(shifted.position(t + 0.375), d.position(t));
      EXPECT_EQ(shifted.velocity(t + 0.375), d.velocity(t));
    }
  }
  // The largest accepted origin and the clock at times near it.
  const double limit = BaseDrive::kMaxClockPeriods / kDyF;
  EXPECT_NO_THROW(BaseDrive(DriveShape::Sawtooth, kDyA, kDyF, 0.0, 0.0, limit));
  EXPECT_NO_THROW(BaseDrive(DriveShape::Sawtooth, kDyA, kDyF, 0.0, 0.0, -limit));
  EXPECT_EQ(BaseDrive::time_origin_problem(kDyF, limit), "");
  for (double t0 : {1.0e300, -1.0e300, 2.0 * limit, 1.0e7}) {
    const std::string problem = BaseDrive::time_origin_problem(kDyF, t0);
    char value[64];
    std::snprintf(value, sizeof(value), "%.15g", t0);
    EXPECT_NE(problem.find(std::string("time origin ") + value), std::string::npos) << problem;
    EXPECT_NE(problem.find("periods"), std::string::npos) << problem;
    try {
      BaseDrive(DriveShape::Sine, kA, kF, 0.0, 0.0, t0);
      ADD_FAILURE() << "time origin " << t0 << " accepted";
    } catch (const std::invalid_argument &e) {
      EXPECT_NE(std::string(e.what()).find(value), std::string::npos) << e.what();
    }
    EXPECT_THROW(BaseDrive().with_time_origin(t0 * 1e3), std::invalid_argument);
  }
  for (double t0 : {HUGE_VAL, -HUGE_VAL, std::nan("")})
    EXPECT_THROW(BaseDrive(DriveShape::Sine, kA, kF, 0.0, 0.0, t0), std::invalid_argument);

  // clock_problem: the clock at a time t, f |t - t0|, against the same bound.
  const BaseDrive origin(DriveShape::Ramp, kA, kF, 0.0, 0.0, 10.0);
  EXPECT_EQ(origin.clock_problem(10.0), "");
  EXPECT_EQ(origin.clock_problem(10.0 + 0.99 * BaseDrive::kMaxClockPeriods / kF), "");
  const std::string late = origin.clock_problem(1.0e6);
  EXPECT_NE(late.find("1000000"), std::string::npos) << late;
  EXPECT_NE(late.find("time origin 10"), std::string::npos) << late;
  EXPECT_NE(origin.clock_problem(std::nan("")), "");
}

// The stroke: z0 +- |A|, whatever the sign of A and the shape.
TEST(Drive, TopAndBottomOfTheStroke)
{
  for (DriveShape shape : {DriveShape::Sawtooth, DriveShape::Ramp, DriveShape::Sine}) {
    const BaseDrive up(shape, kA, kF, 0.0, -0.02), down(shape, -kA, kF, 0.0, -0.02);
    EXPECT_EQ(up.top(), -0.02 + kA);
    EXPECT_EQ(up.bottom(), -0.02 - kA);
    EXPECT_EQ(down.top(), up.top());
    EXPECT_EQ(down.bottom(), up.bottom());
  }
  // The positions never leave it.
  const BaseDrive d(DriveShape::Sine, kA, kF, 0.7, 0.01);
  for (int k = 0; k < 1000; ++k) {
    const double z = d.position(k * 1.234e-4);
    EXPECT_LE(z, d.top());
    EXPECT_GE(z, d.bottom());
  }
}

// Turning points: the sawtooth and the sine at the top and the bottom, half a
// period apart; the ramp at its jump, a period apart; phase and time origin
// move them; last_turning_point finds the one at or before any time.
TEST(Drive, TurningPoints)
{
  const double P = 1.0 / kDyF;
  const BaseDrive saw(DriveShape::Sawtooth, kDyA, kDyF), ramp(DriveShape::Ramp, kDyA, kDyF);
  const BaseDrive sine(DriveShape::Sine, kDyA, kDyF);
  EXPECT_EQ(saw.turning_point(0.0), 0.25 * P);
  EXPECT_EQ(saw.turning_point(1.0), 0.75 * P);
  EXPECT_EQ(saw.turning_point(-1.0), -0.25 * P);
  EXPECT_EQ(sine.turning_point(2.0), 1.25 * P);
  EXPECT_EQ(ramp.turning_point(0.0), 0.5 * P);
  EXPECT_EQ(ramp.turning_point(1.0), 1.5 * P);
  // Exact at dyadic times: the sawtooth at its top, then its bottom.
  EXPECT_EQ(saw.position(saw.turning_point(0.0)), kDyA);
  EXPECT_EQ(saw.position(saw.turning_point(1.0)), -kDyA);
  // The velocity is constant between two turning points and changes at each.
  for (double k = -3.0; k <= 3.0; k += 1.0) {
    const double a = saw.turning_point(k), b = saw.turning_point(k + 1.0);
    EXPECT_EQ(saw.velocity(a), saw.velocity(0.5 * (a + b)));
    EXPECT_EQ(saw.velocity(b), -saw.velocity(a));
  }
  // At a quarter period of phase the sawtooth starts at its top.
  const BaseDrive shifted(DriveShape::Sawtooth, kDyA, kDyF, 0.5 * M_PI, 0.0, 3.0);
  EXPECT_NEAR(shifted.turning_point(0.0), 3.0, 1e-15);
  for (const BaseDrive *d : {&saw, &ramp, &sine, &shifted})
    for (double t : {-1.0, -0.3, 0.0, 0.0625, 0.125, 0.2, 1.0 / 3.0, 7.5, 1e3}) {
      const double k = d->last_turning_point(t);
      EXPECT_EQ(k, std::floor(k));
      EXPECT_LE(d->turning_point(k), t) << t;
      EXPECT_GT(d->turning_point(k + 1.0), t) << t;
    }
  EXPECT_EQ(saw.last_turning_point(saw.turning_point(4.0)), 4.0);
}
