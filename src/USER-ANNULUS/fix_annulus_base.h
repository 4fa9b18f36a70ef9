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

namespace LAMMPS_NS {

class FixAnnulusBase : public FixAnnulusBoundary {
 public:
  FixAnnulusBase(class LAMMPS *, int, char **);
  void post_force(int) override;
  double compute_vector(int) override;

  const annulus::BaseDrive &get_drive() const { return drive; }

 protected:
  bool may_touch(int i, double margin) const override;
  std::vector<double> restart_extra_values() const override;
  void read_restart_extra(const double *values) override;

 private:
  annulus::BaseDrive drive;
  double time_origin;    // simulation time at which the drive's clock reads 0
  bool impact_speed_set;

  double drive_time() const;
};

}    // namespace LAMMPS_NS

#endif
#endif
