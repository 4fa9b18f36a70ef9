// Reference scenes and deterministic initial states for the engine's tests
// and benchmarks: the study's annulus and an elastic periodic box; an FCC
// lattice in the box and a loose lattice stack in the annulus, with random
// velocities from a seeded generator.
#ifndef ANNULUS_EDMD_PLACEMENT_H
#define ANNULUS_EDMD_PLACEMENT_H

#include "edmd_engine.h"

#include <cstdint>
#include <vector>

namespace annulus::edmd {

// The reference annulus of docs/physics.rst section 2 (5 mm grains of 1.874e-4 kg,
// g = 9.81, R_i = 3.5 sigma, R_o = 14.5 sigma, symmetric sawtooth at 50 Hz,
// e = e_b = 0.91, the engine's default TC) with the given drive amplitude
// and wall restitutions.
EngineConfig reference_annulus(double amplitude, double e_inner, double e_outer);
// Elastic grains of unit diameter and mass in a periodic box, no gravity.
EngineConfig elastic_box(double tc = 0.0);

// 4 cells^3 grains on an FCC lattice at number density n (per sigma^3 of
// config.diameter); sets config.box to the cubic box edge. Velocities are
// Maxwellian with zero total momentum, rescaled so that T = m <c_x^2> is
// exactly `temperature`.
std::vector<ParticleState> fcc_in_box(EngineConfig &config, int cells, double number_density,
                                      double temperature, std::uint64_t seed);

// `count` grains on square lattices of spacing 1.05 sigma (each layer shifted
// at random) stacked from the top of the base up, inside the annulus of
// config. Velocity components are Gaussian with standard deviation `speed`.
std::vector<ParticleState> lattice_in_annulus(const EngineConfig &config, std::size_t count,
                                              double speed, std::uint64_t seed);

}    // namespace annulus::edmd

#endif
