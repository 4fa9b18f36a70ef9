// Scenes shared by the style tests: a small vibrated annular bed.
#ifndef ANNULUS_TESTS_SCENES_H
#define ANNULUS_TESTS_SCENES_H

#include "lammps_session.h"

#include <string>

namespace annulus_test {

struct BedScene {
  int grains = 200;
  double grain_restitution = 0.91;
  double base_restitution = 0.91;
  double inner_restitution = 0.79;
  double outer_restitution = 0.79;
  double stiffness = 1.0e5;    // N/m, Hooke
  double timestep = 2.0e-6;    // s
  int seed = 4711;
  double initial_speed = 0.0;    // m/s, rms per velocity component
};

// Input lines of the monolayer annulus of docs/physics.rst (5 mm beads, R_i = 17.5
// mm, R_o = 72.5 mm, sawtooth A = 1.12 mm at 50 Hz) with `grains` beads
// placed at random without overlaps, with Maxwellian velocities of the given
// rms speed, in a layer above the base;
// fix IDs "base" and "walls". With a data file, the grains are read from it.
std::string bed_scene(const BedScene &scene, const std::string &data_file = "");

// Elastic energy stored in the grain-grain Hooke contacts, computed from the
// positions: sum over overlapping pairs of k delta^2 / 2.
double pair_contact_energy(LammpsSession &lmp, double stiffness);
// Translational kinetic plus gravitational potential energy of all grains.
double mechanical_energy(LammpsSession &lmp);

}    // namespace annulus_test

#endif
