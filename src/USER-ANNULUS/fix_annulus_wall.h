/* -*- c++ -*- ----------------------------------------------------------
   USER-ANNULUS: fix annulus/wall, two coaxial vertical cylinders (and an
   optional lid) bounding the annulus, each with its own restitution and
   stiffness, through a LAMMPS granular contact model.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(annulus/wall,FixAnnulusWall);
// clang-format on
#else

#ifndef LMP_FIX_ANNULUS_WALL_H
#define LMP_FIX_ANNULUS_WALL_H

#include "fix_annulus_boundary.h"

#include "annulus_geometry.h"

namespace LAMMPS_NS {

class FixAnnulusWall : public FixAnnulusBoundary {
 public:
  FixAnnulusWall(class LAMMPS *, int, char **);
  void init() override;
  void post_force(int) override;
  double compute_vector(int) override;

  const annulus::AnnulusGeometry &get_geometry() const { return geometry; }
  // Restitution of a wall; 0 for an absent inner wall.
  double get_restitution(annulus::Wall wall) const;

 protected:
  bool may_touch(int i, double margin) const override;
  std::string geometry_description() const override;

 private:
  annulus::AnnulusGeometry geometry;
  int inner_index, outer_index, lid_index;    // into surfaces, -1 when absent
  double lid_height;
  bool impact_speed_set;
  std::string base_id;    // keyword base: the fix annulus/base whose impact speed is taken

  void contact_with_wall(annulus::Wall wall, int surface_index, int i);
};

}    // namespace LAMMPS_NS

#endif
#endif
