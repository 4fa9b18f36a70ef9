#include "scenes.h"

#include <cmath>
#include <cstdio>

namespace annulus_test {

std::string bed_scene(const BedScene &s, const std::string &data_file)
{
  char buffer[2048];
  std::string lines =
      granular_box(0.08, -0.01, 0.3, s.stiffness, s.grain_restitution, s.timestep, true, data_file);
  if (data_file.empty()) {
    std::snprintf(buffer, sizeof(buffer),
                  "region outer_fill cylinder z 0 0 0.0695 0.003 0.03\n"
                  "region inner_fill cylinder z 0 0 0.0205 0.003 0.03 side out\n"
                  "region fill intersect 2 outer_fill inner_fill\n"
                  "create_atoms 1 random %d %d fill overlap 0.0051 maxtry 1000\n"
                  "set type 1 diameter 0.005\n"
                  "set type 1 mass 1.874e-4\n",
                  s.grains, s.seed);
    lines += buffer;
  }
  std::snprintf(buffer, sizeof(buffer),
                "fix base all annulus/base granular hooke %.17g %.17g drive sawtooth 1.12e-3 50\n"
                "fix walls all annulus/wall granular hooke %.17g %.17g inner 0.0175 outer 0.0725 "
                "restitution/inner %.17g restitution/outer %.17g\n",
                s.stiffness, s.base_restitution, s.stiffness, s.outer_restitution,
                s.inner_restitution, s.outer_restitution);
  lines += buffer;
  if (data_file.empty() && s.initial_speed > 0.0) {
    // LAMMPS takes a temperature: k_B T = m v^2 (SI units).
    const double temperature = 1.874e-4 * s.initial_speed * s.initial_speed / 1.380649e-23;
    std::snprintf(buffer, sizeof(buffer), "velocity all create %.17g %d loop geom\n", temperature,
                  s.seed + 1);
    lines += buffer;
  }
  return lines;
}

double pair_contact_energy(LammpsSession &lmp, double stiffness)
{
  const std::vector<double> x = lmp.gather("x", 3);
  const std::vector<double> radius = lmp.gather("radius", 1);
  const int n = lmp.natoms();
  double energy = 0.0;
  for (int i = 0; i < n; i++)
    for (int j = i + 1; j < n; j++) {
      const double dx = x[3 * i] - x[3 * j], dy = x[3 * i + 1] - x[3 * j + 1],
                   dz = x[3 * i + 2] - x[3 * j + 2];
      const double overlap = radius[i] + radius[j] - std::sqrt(dx * dx + dy * dy + dz * dz);
      if (overlap > 0.0) energy += 0.5 * stiffness * overlap * overlap;
    }
  return energy;
}

double mechanical_energy(LammpsSession &lmp)
{
  const std::vector<double> x = lmp.gather("x", 3);
  const std::vector<double> v = lmp.gather("v", 3);
  const std::vector<double> mass = lmp.gather("rmass", 1);
  double energy = 0.0;
  for (int i = 0; i < lmp.natoms(); i++) {
    const double v2 =
        v[3 * i] * v[3 * i] + v[3 * i + 1] * v[3 * i + 1] + v[3 * i + 2] * v[3 * i + 2];
    energy += mass[i] * (0.5 * v2 + 9.81 * x[3 * i + 2]);
  }
  return energy;
}

}    // namespace annulus_test
