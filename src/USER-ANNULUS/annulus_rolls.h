// Convection rolls: the Stokes stream function of the azimuthally averaged
// number flux on the (r, z) grid, and the roll classification of PHYSICS.md
// section 6 (r to the right, z up; clockwise = down at the outer wall).
// LAMMPS-free: used by fix annulus/ave and the reference engine.
//
// Convention: j_r = -(1/r) dpsi/dz, j_z = (1/r) dpsi/dr, psi = 0 at the inner
// edge r_lo of the grid. With j_z constant in each bin, psi on the radial bin
// edges is exact: psi(r_{i+1}, z) = psi(r_i, z) + j_z (r_{i+1}^2 - r_i^2) / 2.
// For a binned (volume-averaged) j_z it is exact too: the value on edge i of
// row iz is the average of the true psi(r_i, z) over the row's height.
// A clockwise roll (up near the inner wall, down at the outer one) has
// psi > 0 inside, a counterclockwise one psi < 0, a double roll (down at both
// walls, up in between) a psi < 0 cell nearer the inner wall and a psi > 0
// cell nearer the outer one.
#ifndef ANNULUS_ROLLS_H
#define ANNULUS_ROLLS_H

#include "annulus_binning.h"

#include <vector>

namespace annulus {

struct StreamFunction {
  int nr_edges = 0;             // nr + 1 radial edges
  int nz = 0;                   // z bin centres
  std::vector<double> psi;      // psi[iz * nr_edges + ir_edge]
  std::vector<double> error;    // standard error, same layout (0 when unknown)
  double at(int ir_edge, int iz) const { return psi[iz * nr_edges + ir_edge]; }
  double error_at(int ir_edge, int iz) const { return error[iz * nr_edges + ir_edge]; }
};

// psi from one j_z field (per bin, CylindricalGrid numbering); errors 0.
StreamFunction stream_function(const CylindricalGrid &grid, const std::vector<double> &jz);
// psi as the mean over blocks of each block's psi, with the standard error
// over blocks (needs >= 2 blocks for errors; NaN otherwise). Both overloads
// throw std::invalid_argument on a field whose size is not grid.nbins() (or
// no blocks).
StreamFunction stream_function(const CylindricalGrid &grid,
                               const std::vector<std::vector<double>> &block_jz);

enum class RollClass : int { Unclear = 0, Clockwise = 1, Counterclockwise = 2, Double = 3 };
const char *roll_class_name(RollClass roll_class);

struct RollCell {
  bool significant = false;
  double psi = 0.0, error = 0.0;    // the extremum and its standard error
  double r = 0.0, z = 0.0;          // where it is
};

struct RollClassification {
  RollClass roll_class = RollClass::Unclear;
  RollCell positive, negative;    // the largest and the smallest psi
  // Signed strength: psi of the clockwise cell (> 0), of the counterclockwise
  // cell (< 0), or for a double roll the smaller magnitude of the two, > 0;
  // 0 when unclear.
  double strength = 0.0, strength_error = 0.0;
  // Radius of the largest upward flux through the grid: the bin centre with
  // the largest sum over z of j_z dz.
  double upflow_radius = 0.0;
  double significance = 0.0;    // the multiple of the error used
};

// The cells are searched over the interior edges (ir_edge = 1..nr-1; r_lo
// has psi = 0 by definition and r_hi only the net flux, ~0 by mass
// conservation), and only where both bins beside the edge are usable (all
// of them when `usable` is empty; fix annulus/ave passes the bins'
// reliability, so that sparse bins, whose few blocks give untrustworthy
// errors, cannot make or hide a cell). The positive cell is the largest psi
// and the negative cell the smallest over those edges. A cell counts when
// psi there has the cell's sign and |psi| exceeds `significance` times its
// standard error, the error being finite and > 0. (Testing every point for
// significance instead of the extremes would multiply the false rolls of
// noise several times: measured 0.8% instead of 0.15% below.) The
// classifier needs block errors: a stream function with errors all 0 (the
// single-field overload) or NaN (one block) is always unclear.
// Clockwise: only the positive cell counts; counterclockwise: only the
// negative; double: both, the negative one at smaller r; otherwise unclear.
// The default of 5 keeps noise alone from passing over grids of hundreds to
// thousands of points (the largest of 1000 independent unit normals exceeds
// 3 about 3 times in 4, 5 about 1 in 3500). With errors from few blocks the
// ratio has Student-t tails: for noise alone on a 22 x 20 grid the measured
// rate of a class other than unclear is 0.5% with 20 blocks, 0.15% with 30
// and 0.06% with 50 (tests/core/test_rolls.cpp). Throws
// std::invalid_argument when psi, jz or usable does not match the grid.
RollClassification classify_rolls(const CylindricalGrid &grid, const StreamFunction &psi,
                                  const std::vector<double> &jz, double significance = 5.0,
                                  const std::vector<bool> &usable = {});

}    // namespace annulus

#endif
