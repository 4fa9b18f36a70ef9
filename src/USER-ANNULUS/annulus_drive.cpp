#include "annulus_drive.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace annulus {

namespace {
  constexpr double kTwoPi = BaseDrive::kTwoPi;

  // The shortest of %.15g, %.16g, %.17g that reads back as the same double.
  std::string number(double value)
  {
    char buffer[64];
    for (int digits = 15; digits <= 17; ++digits) {
      std::snprintf(buffer, sizeof(buffer), "%.*g", digits, value);
      if (std::strtod(buffer, nullptr) == value) break;
    }
    return buffer;
  }

  // The phase modulo 2 pi, in [0, 2 pi). fmod is exact; adding 2 pi to a
  // tiny negative remainder can round up to 2 pi itself.
  double reduced_phase(double phase)
  {
    double reduced = std::fmod(phase, kTwoPi);
    if (reduced < 0.0) reduced += kTwoPi;
    if (reduced >= kTwoPi) reduced = 0.0;
    return reduced;
  }
}    // namespace

bool parse_drive_shape(const std::string &word, DriveShape &shape)
{
  if (word == "sawtooth") {
    shape = DriveShape::Sawtooth;
  } else if (word == "ramp") {
    shape = DriveShape::Ramp;
  } else if (word == "sine") {
    shape = DriveShape::Sine;
  } else {
    return false;
  }
  return true;
}

const char *drive_shape_name(DriveShape shape)
{
  switch (shape) {
  case DriveShape::Sawtooth:
    return "sawtooth";
  case DriveShape::Ramp:
    return "ramp";
  case DriveShape::Sine:
    return "sine";
  }
  return "unknown";
}

BaseDrive::BaseDrive(DriveShape shape, double amplitude, double frequency, double phase,
                     double mean_height, double time_origin) :
    shape_(shape),
    amplitude_(amplitude), frequency_(frequency), phase_(reduced_phase(phase)),
    mean_height_(mean_height), time_origin_(time_origin)
{
  const std::string problem = time_origin_problem(frequency, time_origin);
  if (!problem.empty()) throw std::invalid_argument(problem);
}

BaseDrive BaseDrive::with_time_origin(double time_origin) const
{
  return BaseDrive(shape_, amplitude_, frequency_, phase_, mean_height_, time_origin);
}

std::string BaseDrive::time_origin_problem(double frequency, double time_origin)
{
  if (time_origin == 0.0) return "";
  if (!std::isfinite(time_origin))
    return "the drive's time origin must be a finite number, got " + number(time_origin);
  const double periods = std::fabs(frequency * time_origin);
  if (periods <= kMaxClockPeriods) return "";
  return "the drive's time origin " + number(time_origin) + " lies " + number(periods) +
         " periods (of " + number(1.0 / frequency) + ") from t = 0, beyond the " +
         number(kMaxClockPeriods) +
         " within which a double resolves 1e-9 of a period: the base would move in coarse "
         "jumps or freeze; give a time origin near the simulation time";
}

std::string BaseDrive::clock_problem(double t) const
{
  const double periods = std::fabs(frequency_ * (t - time_origin_));
  if (periods <= kMaxClockPeriods) return "";
  return "at time " + number(t) + " the drive's clock reads " + number(periods) +
         " periods since its time origin " + number(time_origin_) + ", beyond the " +
         number(kMaxClockPeriods) +
         " within which a double resolves 1e-9 of a period: the base would move in coarse "
         "jumps or freeze; a run must stay within that many periods of the drive's time origin";
}

double BaseDrive::cycle_fraction(double t) const
{
  const double cycles = frequency_ * (t - time_origin_) + phase_ / kTwoPi;
  double s = cycles - std::floor(cycles);
  // floor() of a value just below an integer can leave s == 1 after rounding.
  if (s >= 1.0) s = 0.0;
  return s;
}

double BaseDrive::position(double t) const
{
  const double s = cycle_fraction(t);
  double unit = 0.0;    // position in units of the amplitude
  switch (shape_) {
  case DriveShape::Sawtooth:
    // 0 -> +1 over s in [0, 1/4], +1 -> -1 over [1/4, 3/4], -1 -> 0 after.
    if (s < 0.25)
      unit = 4.0 * s;
    else if (s < 0.75)
      unit = 2.0 - 4.0 * s;
    else
      unit = 4.0 * s - 4.0;
    break;
  case DriveShape::Ramp:
    // 0 -> +1 over [0, 1/2], jump to -1, then -1 -> 0 over [1/2, 1).
    unit = (s < 0.5) ? 2.0 * s : 2.0 * s - 2.0;
    break;
  case DriveShape::Sine:
    unit = std::sin(kTwoPi * s);
    break;
  }
  return mean_height_ + amplitude_ * unit;
}

double BaseDrive::velocity(double t) const
{
  const double s = cycle_fraction(t);
  const double scale = amplitude_ * frequency_;
  switch (shape_) {
  case DriveShape::Sawtooth:
    return (s < 0.25 || s >= 0.75) ? 4.0 * scale : -4.0 * scale;
  case DriveShape::Ramp:
    return 2.0 * scale;
  case DriveShape::Sine:
    return kTwoPi * scale * std::cos(kTwoPi * s);
  }
  return 0.0;
}

double BaseDrive::peak_speed() const
{
  const double scale = std::fabs(amplitude_ * frequency_);
  switch (shape_) {
  case DriveShape::Sawtooth:
    return 4.0 * scale;
  case DriveShape::Ramp:
    return 2.0 * scale;
  case DriveShape::Sine:
    return kTwoPi * scale;
  }
  return 0.0;
}

}    // namespace annulus
