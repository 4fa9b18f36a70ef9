// Base drive kinematics of a vibrated bed: exact position and velocity of the
// base at any time for the three drives of PHYSICS.md section 3.
// LAMMPS-free: used by fix annulus/base and by the reference engine.
#ifndef ANNULUS_DRIVE_H
#define ANNULUS_DRIVE_H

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

// The phase uses the sine's convention for every shape: at phase 0 and t = 0
// the base is at its mean height and rising. At phase pi/2 the sine and the
// sawtooth are at the top; the ramp, a whole period from -A to +A, is then at
// +A/2 and jumps from +A to -A at phase pi.
class BaseDrive {
 public:
  BaseDrive() = default;
  BaseDrive(DriveShape shape, double amplitude, double frequency, double phase = 0.0,
            double mean_height = 0.0);

  double position(double t) const;
  // Right-continuous: at a turning point or jump, the velocity of the piece
  // that starts there.
  double velocity(double t) const;
  // Largest |velocity| over a period.
  double peak_speed() const;
  double period() const { return 1.0 / frequency_; }

  DriveShape shape() const { return shape_; }
  double amplitude() const { return amplitude_; }
  double frequency() const { return frequency_; }
  double phase() const { return phase_; }
  double mean_height() const { return mean_height_; }

 private:
  // Fraction of the period elapsed since the last upward zero crossing of the
  // sine with the same phase, in [0, 1).
  double cycle_fraction(double t) const;

  DriveShape shape_ = DriveShape::Sawtooth;
  double amplitude_ = 0.0;
  double frequency_ = 1.0;
  double phase_ = 0.0;
  double mean_height_ = 0.0;
};

}    // namespace annulus

#endif
