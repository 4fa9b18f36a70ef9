/* -*- c++ -*- ----------------------------------------------------------
   USER-ANNULUS: compute annulus/bin, cylindrical (r, z) bins about the
   annulus axis, integrated over the azimuth (optionally split in sectors).
   Its global array holds the instantaneous per-bin fields; fix annulus/ave
   time-averages them with the same grid.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(annulus/bin,ComputeAnnulusBin);
// clang-format on
#else

#ifndef LMP_COMPUTE_ANNULUS_BIN_H
#define LMP_COMPUTE_ANNULUS_BIN_H

#include "compute.h"

#include "annulus_fields.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class ComputeAnnulusBin : public Compute {
 public:
  ComputeAnnulusBin(class LAMMPS *, int, char **);
  ~ComputeAnnulusBin() override;
  void init() override;
  void compute_array() override;
  double memory_usage() override;

  // The grid, made when the compute is defined: the wall and base fixes it
  // refers to must exist by then, and so must the grains unless the
  // diameter is given.
  const annulus::CylindricalGrid &get_grid() const { return grid; }
  bool overlap_weighting() const { return overlap; }
  double grain_diameter() const { return diameter; }
  // Local grains of the group, in the core's form.
  void local_grains(std::vector<annulus::Grain> &grains) const;
  // The fix annulus/wall the radii come from, or nullptr.
  class FixAnnulusWall *wall_fix() const;

 private:
  struct Arguments;
  int parse_keyword(int narg, char **arg, int iarg, Arguments &a);

  std::string wall_id;
  double diameter;    // sigma: given, or the largest in the group
  bool overlap;
  annulus::CylindricalGrid grid;
  double **table;    // the global array, nbins x NUM_COLUMNS
  int table_rows;
};

}    // namespace LAMMPS_NS

#endif
#endif
