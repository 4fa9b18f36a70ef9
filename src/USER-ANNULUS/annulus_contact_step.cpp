// The timing of a boundary contact's damping within a step (see the header).
#include "annulus_contact_step.h"

#include <algorithm>

namespace annulus {

double contact_start_weight(bool first_step, double overlap, double normal_speed, double dt)
{
  double before = 0.5;
  if (first_step && normal_speed < 0.0) before = std::min(1.0, overlap / (-normal_speed * dt));
  return before + 0.5;
}

double contact_end_weight(double gap, double separating_speed, double dt)
{
  return std::max(-0.5, 0.5 - gap / (separating_speed * dt));
}

double end_of_step_normal_speed(double half_step_speed, double force, double damping, double mass,
                                double dt)
{
  const double half_kick = 0.5 * dt / mass;
  return (half_step_speed + half_kick * force) / (1.0 + half_kick * damping);
}

double damped_normal_force(double elastic_force, double damping, double normal_speed,
                           bool limit_damping)
{
  const double force = elastic_force - damping * normal_speed;
  return (limit_damping && force < 0.0) ? 0.0 : force;
}

}    // namespace annulus
