/* -*- c++ -*- ----------------------------------------------------------
   USER-ANNULUS: the energy check of fix annulus/base (keyword
   energy_check, see docs/fix_annulus_base.rst). Not a style: the base owns
   one. It gathers the energy of the scene from LAMMPS (the grains of the
   base's group, every fix gravity, the grain-grain contacts of
   pair_style granular, the tallies of every boundary fix of the package);
   the bookkeeping is annulus::EnergyBudget's (annulus_stability.h).
------------------------------------------------------------------------- */

#ifndef LMP_FIX_ANNULUS_BASE_AUDIT_H
#define LMP_FIX_ANNULUS_BASE_AUDIT_H

#include "pointers.h"

#include "annulus_stability.h"

namespace LAMMPS_NS {

class AnnulusEnergyAudit : protected Pointers {
 public:
  // A check of the grains in the group of `groupbit`, every 1000 steps
  // unless set_interval() says otherwise.
  AnnulusEnergyAudit(LAMMPS *lmp, int groupbit);
  // A check every `steps` steps, 0 for none.
  void set_interval(bigint steps) { every = steps; }

  // At the fix's init(): whether the grain-grain contacts can be counted
  // (warns when not: the check is then off).
  void init();
  // At the setup of a run: the budget restarts with its first step.
  void start_run();
  // At the end of every step: checks every `every` steps, warns once per
  // run of energy created, stops a run whose energy is not finite.
  void end_of_step();

  double residual() const { return budget.residual(); }
  // The largest excess / tolerance of the run.
  double worst_excess() const { return worst_excess_; }

 private:
  bigint every = 1000;
  int groupbit;
  annulus::EnergyBudget budget;
  double worst_excess_ = 0.0;
  bool warned = false;
  bool pair_energy_counted = false;    // pair_style granular with Hooke or Hertz normal laws
  double grains_counted = 0.0;         // in the group at the last evaluation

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
