// The soft-sphere LAMMPS input of a scene: the same grains, boundaries,
// drive, restitutions and binning as the hard-sphere engine's run, with
// LAMMPS's pair_style granular between grains and the package's fixes at the
// boundaries, all with one contact law (docs/physics.rst section 5). Generated
// from the scene, so that the two sides of a cross-check cannot drift apart.
#ifndef ANNULUS_EDMD_APP_LAMMPS_INPUT_H
#define ANNULUS_EDMD_APP_LAMMPS_INPUT_H

#include "contact_maps.h"
#include "scene.h"

#include <string>

namespace annulus::edmd::app {

struct SoftSphereModel {
  NormalLaw law = NormalLaw::Hooke;
  // Duration of a grain-grain contact (s); for Hertz at impact_speed.
  double contact_time = 1.0e-4;
  double steps_per_contact = 50.0;    // timestep = contact_time / steps_per_contact
  // Hertz only: the impact speed at which contact_time holds (m/s); 0 takes
  // twice the base's peak speed (or sqrt(g sigma) for a static base).
  double impact_speed = 0.0;
};

// What the input uses: the normal stiffness of pair_coeff and of the fixes'
// granular model (hooke: N/m; hertz: the k_n of F = k_n sqrt(R_eff delta)
// delta, N/m^2) and the timestep.
struct SoftSphereParameters {
  double stiffness = 0.0;
  double timestep = 0.0;
  double impact_speed = 0.0;    // Hertz: the speed used
};

// Throws InputError for a periodic-box scene (the package's fixes need the
// annulus) or a model that is not > 0.
SoftSphereParameters soft_sphere_parameters(const Scene &scene, const SoftSphereModel &model);

// The input: reads the grains from data_file, which holds the engine's state
// at start_time (the drive's clock starts there), runs scene.run.averaging
// seconds with a field sample every scene.run.sample_interval (rounded to
// whole steps), and writes the fields to fields_file with the scene's
// binning. Thermo output every scene.output.log_interval.
std::string soft_sphere_input(const Scene &scene, const SoftSphereModel &model,
                              const std::string &data_file, double start_time,
                              const std::string &fields_file);

}    // namespace annulus::edmd::app

#endif
