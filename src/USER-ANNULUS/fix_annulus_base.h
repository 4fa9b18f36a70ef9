/* -*- c++ -*- ----------------------------------------------------------
   USER-ANNULUS: fix annulus/base, a horizontal base at z_b(t) driven by a
   symmetric sawtooth, a ramp or a sinusoid, pushing grains through a LAMMPS
   granular contact model with its own restitution.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(annulus/base,FixAnnulusBase);
// clang-format on
#else

#ifndef LMP_FIX_ANNULUS_BASE_H
#define LMP_FIX_ANNULUS_BASE_H

#include "fix_annulus_boundary.h"

#include "annulus_drive.h"
#include "annulus_stability.h"

namespace LAMMPS_NS {

class FixAnnulusBase : public FixAnnulusBoundary {
 public:
  FixAnnulusBase(class LAMMPS *, int, char **);
  void init() override;
  void setup(int) override;
  void post_force(int) override;
  void end_of_step() override;
  double compute_vector(int) override;

  const annulus::BaseDrive &get_drive() const { return drive; }

 protected:
  bool may_touch(int i, double margin) const override;
  std::vector<double> restart_extra_values() const override;
  void read_restart_extra(const double *values) override;
  std::string geometry_description() const override;

 private:
  annulus::BaseDrive drive;    // with its time origin (the clock's zero)
  bool impact_speed_set;

  // Energy check every energy_check_every steps (0: none), see
  // docs/fix_annulus_base.rst.
  bigint energy_check_every;
  annulus::EnergyBudget budget;
  double worst_energy_excess;    // largest excess / tolerance of the run
  bool energy_warned;
  bool pair_energy_counted;    // pair_style granular with Hooke or Hertz normal models
  double grains_counted;       // in the group at the last energy evaluation

  // The energy of the scene and what its boundaries supplied, summed over
  // ranks (collective).
  struct SceneEnergy {
    double mechanical;    // kinetic + rotational + gravitational + all contacts' elastic
    double kinetic;       // translational + rotational
    double elastic;       // grain-grain and boundary contacts
    double scale;         // kinetic + elastic + weight x diameter of every grain
    double work, dissipated;
    bool finite;
  };
  SceneEnergy scene_energy();
  double pair_elastic_energy(bool &finite);
};

}    // namespace LAMMPS_NS

#endif
#endif
