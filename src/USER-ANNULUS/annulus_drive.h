// Base drive kinematics of a vibrated bed: exact position and velocity of the
// base at any time for the three drives of docs/physics.rst section 3.
// LAMMPS-free: used by fix annulus/base and by the reference engine.
#ifndef ANNULUS_DRIVE_H
#define ANNULUS_DRIVE_H

#include <cmath>
#include <string>

namespace annulus {

enum class DriveShape {
  Sawtooth,    // symmetric triangle wave between -A and +A, speed 4 A f
  Ramp,        // rises at 2 A f for a whole period, then jumps back
  Sine         // A sin(2 pi f t + phase)
};

// Parse "sawtooth", "ramp" or "sine"; returns false on anything else.
bool parse_drive_shape(const std::string &word, DriveShape &shape);
const char *drive_shape_name(DriveShape shape);

// The phase uses the sine's convention for every shape: at phase 0 and t = t0
// (the time origin) the base is at its mean height and rising. At phase pi/2
// the sine and the sawtooth are at the top; the ramp, a whole period from -A
// to +A, is then at +A/2 and jumps from +A to -A at phase pi.
//
// The drive's clock is the number of periods f (t - t0) + phase / (2 pi).
// - The phase is reduced modulo 2 pi on input: phase() is in [0, 2 pi), and
//   a phase p + 2 pi k gives the drive of p (to the rounding of the given
//   double). A non-finite phase stays non-finite (NaN), for the caller's
//   checks.
// - A double resolves 2^-30 (1e-9) of a period only while the clock stays
//   within kMaxClockPeriods = 2^22 (4.2e6) periods of its origin; beyond,
//   the base would move in coarse jumps or freeze. The constructor refuses
//   (std::invalid_argument, naming the value) a time origin t0 that is not
//   finite or more than kMaxClockPeriods periods from t = 0, and
//   clock_problem(t) tells whether the clock at a time t is still resolved.
// Code that works with the clock directly (phase() and frequency(), e.g. to
// find the pieces of the sawtooth) must use t - time_origin() as the time.
class BaseDrive {
 public:
  static constexpr double kMaxClockPeriods = 4194304.0;    // 2^22

  BaseDrive() = default;
  BaseDrive(DriveShape shape, double amplitude, double frequency, double phase = 0.0,
            double mean_height = 0.0, double time_origin = 0.0);

  // The same drive with another time origin (validated as in the constructor).
  BaseDrive with_time_origin(double time_origin) const;

  double position(double t) const;
  // Right-continuous: at a turning point or jump, the velocity of the piece
  // that starts there.
  double velocity(double t) const;
  // Largest |velocity| over a period.
  double peak_speed() const;
  // The top and the bottom of the base's stroke, z0 + |A| and z0 - |A|.
  double top() const { return mean_height_ + std::fabs(amplitude_); }
  double bottom() const { return mean_height_ - std::fabs(amplitude_); }
  // The turning points: the times at which the base turns (the sawtooth and
  // the sine at their top and bottom, half a period apart) or jumps back (the
  // ramp, a period apart), numbered by integers k (as doubles) with k = 0 the
  // first at or after the clock's origin. Between two of them the sawtooth
  // and the ramp move at constant velocity.
  double turning_point(double k) const
  {
    return time_origin_ + (turning_offset() + k * turning_cycles() - phase_ / kTwoPi) / frequency_;
  }
  // The k of the last turning point at or before t.
  double last_turning_point(double t) const
  {
    double k = std::floor((frequency_ * (t - time_origin_) + phase_ / kTwoPi - turning_offset()) /
                          turning_cycles());
    while (turning_point(k) > t) k -= 1.0;
    while (turning_point(k + 1.0) <= t) k += 1.0;
    return k;
  }
  static constexpr double kTwoPi = 6.283185307179586476925286766559;
  double period() const { return 1.0 / frequency_; }

  // "" when the clock at time t is within kMaxClockPeriods of the time
  // origin, else a sentence that says why the drive cannot resolve it.
  std::string clock_problem(double t) const;
  // "" when the time origin is usable with this frequency (see above), else
  // the reason, naming the value.
  static std::string time_origin_problem(double frequency, double time_origin);

  DriveShape shape() const { return shape_; }
  double amplitude() const { return amplitude_; }
  double frequency() const { return frequency_; }
  double phase() const { return phase_; }    // in [0, 2 pi)
  double mean_height() const { return mean_height_; }
  double time_origin() const { return time_origin_; }

 private:
  // Fraction of the period elapsed since the last upward zero crossing of the
  // sine with the same phase, in [0, 1).
  double cycle_fraction(double t) const;
  // Periods between turning points, and the cycle fraction of the first.
  double turning_cycles() const { return shape_ == DriveShape::Ramp ? 1.0 : 0.5; }
  double turning_offset() const { return shape_ == DriveShape::Ramp ? 0.5 : 0.25; }

  DriveShape shape_ = DriveShape::Sawtooth;
  double amplitude_ = 0.0;
  double frequency_ = 1.0;
  double phase_ = 0.0;
  double mean_height_ = 0.0;
  double time_origin_ = 0.0;
};

}    // namespace annulus

#endif
