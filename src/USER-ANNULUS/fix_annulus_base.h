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

#include "fix_annulus_base_audit.h"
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

  // The base another style (`command`, e.g. "Fix annulus/wall") works with:
  // the fix of ID `id`, which must be a fix annulus/base, or with an empty
  // `id` the only one defined, nullptr for none. Several bases and no `id`
  // are an error that names them and the keyword 'base ID'.
  static FixAnnulusBase *find(LAMMPS *lmp, const std::string &command, const std::string &id);

 protected:
  bool may_touch(int i, double margin) const override;
  std::vector<double> restart_extra_values() const override;
  void read_restart_extra(const double *values) override;
  std::string geometry_description() const override;

 private:
  annulus::BaseDrive drive;    // with its time origin (the clock's zero)
  bool impact_speed_set;

  AnnulusEnergyAudit audit;    // keyword energy_check, see docs/fix_annulus_base.rst
};

}    // namespace LAMMPS_NS

#endif
#endif
