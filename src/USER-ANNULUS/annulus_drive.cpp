#include "annulus_drive.h"

#include <cmath>

namespace annulus {

namespace {
  constexpr double kTwoPi = 6.283185307179586476925286766559;
}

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
                     double mean_height) :
    shape_(shape),
    amplitude_(amplitude), frequency_(frequency), phase_(phase), mean_height_(mean_height)
{}

double BaseDrive::cycle_fraction(double t) const
{
  const double cycles = frequency_ * t + phase_ / kTwoPi;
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
