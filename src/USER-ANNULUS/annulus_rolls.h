// Convection rolls: the Stokes stream function of the azimuthally averaged
// number flux on the (r, z) grid, its cells, the down-flux carried along each
// wall, the roll class and the order parameter (docs/fix_annulus_ave.rst,
// "Convection rolls"; r to the right, z up; clockwise = down at the outer
// wall). LAMMPS-free: the one roll analysis of fix annulus/ave, the reference
// engine and tools/annulus-rolls.
//
// Stream function. j_r = -(1/r) dpsi/dz, j_z = (1/r) dpsi/dr. On the radial
// bin edges of each row, the cumulative flux from the inner edge r_lo,
//   P(r_{k+1}, z) = P(r_k, z) + j_z (r_{k+1}^2 - r_k^2) / 2,   P(r_lo) = 0,
// is exact (the row-height average of the true value) for bin-averaged j_z.
// Its value at r_hi is the row's net vertical flux N(z), 0 in a steady state
// up to noise and the bed's breathing. The package's psi removes it, spread
// uniformly over the row's area:
//   psi(r, z) = P(r, z) - N(z) (r^2 - r_lo^2) / (r_hi^2 - r_lo^2),
// so that psi = 0 at both walls and neither wall is privileged (the noise of
// N does not pile up at the outer wall).
// A clockwise roll (up near the inner wall, down at the outer one) has psi > 0
// inside, a counterclockwise one psi < 0.
#ifndef ANNULUS_ROLLS_H
#define ANNULUS_ROLLS_H

#include "annulus_binning.h"

#include <limits>
#include <string>
#include <vector>

namespace annulus {

struct StreamFunction {
  int nr_edges = 0;                 // nr + 1 radial edges
  int nz = 0;                       // z bin centres
  std::vector<double> psi;          // psi[iz * nr_edges + ir_edge]
  std::vector<double> error;        // standard error, same layout (0 when unknown)
  std::vector<double> net;          // net vertical flux N(z) of each row (psi units)
  std::vector<double> net_error;    // its standard error
  double at(int ir_edge, int iz) const { return psi[iz * nr_edges + ir_edge]; }
  double error_at(int ir_edge, int iz) const { return error[iz * nr_edges + ir_edge]; }
};

// psi of one j_z field (per bin, CylindricalGrid numbering); errors 0.
StreamFunction stream_function(const CylindricalGrid &grid, const std::vector<double> &jz);
// psi as the mean over blocks of each block's psi, with the standard error
// over blocks (NaN with fewer than 2 blocks). Both overloads throw
// std::invalid_argument on a field whose size is not grid.nbins() (or no
// blocks).
StreamFunction stream_function(const CylindricalGrid &grid,
                               const std::vector<std::vector<double>> &block_jz);

enum class RollClass : int { Unclear = 0, Clockwise = 1, Counterclockwise = 2, Double = 3 };
const char *roll_class_name(RollClass roll_class);

// The free parameters of the roll analysis, with their defaults; the reasons
// for each are in docs/fix_annulus_ave.rst.
struct RollCriterion {
  // Width of the band next to each wall whose vertical flux is the wall's
  // down-flux, in grain diameters (rounded to whole bins, at least one).
  double wall_band = 2.0;
  // The bulk of the bed ends at the height below which this fraction of the
  // grains lie; the bulk rows are the roll rows (above the base's stroke)
  // up to it.
  double bulk_fraction = 0.9;
  // A wall carries a roll's down-flow when its band flows down in at least
  // this fraction of the bulk rows.
  double height_fraction = 0.5;
  // A row counts as flowing down at a wall when its down-flux exceeds this
  // fraction of the larger of the walls' mean down-fluxes.
  double flux_fraction = 0.2;
  // psi belongs to a cell when it is more than this many standard errors
  // from 0; a wall's verdict holds when all but the one-sided normal tail
  // beyond this many standard deviations of the bootstrap resamples agree.
  double significance = 3.0;
  // A cell is listed when |psi| at its extreme exceeds this many errors (roll
  // cells are always listed).
  double cell_significance = 5.0;
};
// The criterion's keys, one per field: the keywords of fix annulus/ave, the
// keys of the engine's rolls section and (with '-' for '_') the options of
// annulus-rolls.
struct CriterionKey {
  const char *name;
  double RollCriterion::*field;
};
constexpr CriterionKey kCriterionKeys[] = {
    {"wall_band", &RollCriterion::wall_band},
    {"bulk_fraction", &RollCriterion::bulk_fraction},
    {"height_fraction", &RollCriterion::height_fraction},
    {"flux_fraction", &RollCriterion::flux_fraction},
    {"significance", &RollCriterion::significance},
    {"cell_significance", &RollCriterion::cell_significance}};
// The key named so, or nullptr.
const CriterionKey *criterion_key(const std::string &name);
// Empty when the criterion is valid, else "KEY must ..., got VALUE".
std::string criterion_error(const RollCriterion &criterion);
// The radial edges of the two wall bands on a grid (in bins from each wall),
// or 0 when the bands would overlap: 2 b wider than the grid's radial range.
int wall_band_bins(const CylindricalGrid &grid, const RollCriterion &criterion, double diameter);
// Empty when the criterion is valid and suits the grid, else the reason.
std::string criterion_error(const RollCriterion &criterion, const CylindricalGrid &grid,
                            double diameter);

enum class CellKind : int { Roll = 0, Eddy = 1, Cell = 2 };
const char *cell_kind_name(CellKind kind);

// A cell: a 4-connected region of radial edges (of the roll rows, with both
// neighbouring bins reliable) where psi has one sign and |psi| exceeds
// `significance` errors.
struct RollCell {
  int sign = 0;    // +1 clockwise (psi > 0), -1 counterclockwise
  CellKind kind = CellKind::Cell;
  double psi = 0.0, error = 0.0;    // psi at the extreme (largest |psi|) and its error
  double r = 0.0, z = 0.0;          // where the extreme is (edge radius, row centre)
  double r_min = 0.0, r_max = 0.0, z_min = 0.0, z_max = 0.0;    // extent (edges, row centres)
  double r_centre = 0.0, z_centre = 0.0;                        // |psi|-weighted centre
  int edges = 0;
  double height_share = 0.0;    // fraction of the bulk rows the cell reaches
  bool touches_inner = false, touches_outer = false;    // has an edge in a wall's band
  bool touches_base = false;    // reaches within a diameter of the lowest roll row
};

enum class WallVerdict : int { Undecided = 0, Carries = 1, Free = 2 };
// A wall's verdict needs at least this many complete blocks: resampling
// fewer says little about the spread of their mean (the walls stay
// undecided, the class unclear).
constexpr int kVerdictBlocks = 10;
const char *wall_verdict_name(WallVerdict verdict);

// The down-flux along one wall: D(z) = -psi(r_lo + b, z) at the inner wall,
// psi(r_hi - b, z) at the outer one (the flux through the band between the
// wall and b, down counted positive), on each bulk row.
struct WallFlux {
  int band_edge = 0;       // radial edge index of r_lo + b (inner) or r_hi - b (outer)
  int rows = 0;            // bulk rows examined (band bins reliable or empty)
  int down = 0, up = 0;    // rows above / below the flux threshold
  // The fraction of the bootstrap resamples of the blocks in which at least
  // height_fraction of the rows are above the flux threshold (NaN with
  // fewer than kVerdictBlocks blocks).
  double confidence = std::numeric_limits<double>::quiet_NaN();
  WallVerdict verdict = WallVerdict::Undecided;
  double mean_flux = 0.0, mean_flux_error = 0.0;    // mean of D over the rows examined
  // Per grid row (nz entries; NaN, state 0 outside the rows examined): D, its
  // error and its side of the flux threshold: +1 above (down), -1 below.
  std::vector<double> flux, flux_error;
  std::vector<int> state;
};

// The roll series of one complete block (time series of the window).
struct BlockRolls {
  double psi_positive = 0.0, psi_negative = 0.0;    // the block's psi at the window's extremes
  double inner_flux = 0.0, outer_flux = 0.0;        // the walls' mean down-fluxes in the block
  double order = 0.0;                               // order parameter of the block alone
};

struct RollAnalysis {
  RollClass roll_class = RollClass::Unclear;
  // Signed strength: psi at the extreme of the clockwise roll cell (> 0), of
  // the counterclockwise one (< 0), or for a double roll the smaller |psi| of
  // the two (> 0); 0 when unclear.
  double strength = 0.0, strength_error = 0.0;
  // The inner wall's share of the walls' down-flux, m_i / (m_i + m_o), m the
  // mean over the bulk rows of max(D, 0): 0 for a pure clockwise roll, 1 for
  // a pure counterclockwise one; NaN when neither wall carries any down-flux.
  // Error: jackknife over the complete blocks.
  double order = std::numeric_limits<double>::quiet_NaN();
  double order_error = std::numeric_limits<double>::quiet_NaN();
  // Radius of the largest upward flux: the bin column with the largest sum
  // over the roll rows of j_z dz.
  double upflow_radius = 0.0;
  // The bulk rows: centres from z_lo (the first roll row) to z_top.
  double bulk_z_lo = 0.0, bulk_z_top = 0.0;
  int bulk_rows = 0;
  double flux_threshold = 0.0;    // flux_fraction x the larger mean down-flux
  WallFlux inner, outer;
  std::vector<RollCell> cells;    // listed cells, by decreasing |psi| / error
  // The largest and the smallest psi over the cell edges (whether
  // significant or not), and where they are: the block series follow them.
  RollCell positive, negative;
  std::vector<BlockRolls> blocks;
  // Lag-1 autocorrelation of the block series of psi_positive, psi_negative
  // and order (NaN with fewer than 3 blocks): blocks much longer than the
  // flow's correlation time give values near 0.
  double autocorrelation[3] = {std::numeric_limits<double>::quiet_NaN(),
                               std::numeric_limits<double>::quiet_NaN(),
                               std::numeric_limits<double>::quiet_NaN()};
  RollCriterion criterion;
  StreamFunction psi;    // of the window, with the complete blocks' errors
  // Why there is no roll analysis (the wall bands do not fit the grid);
  // empty when there is one.
  std::string skipped;
};

// What the analysis needs of a window of averages (CylindricalGrid bin
// numbering; lengths in the grid's units).
struct RollInput {
  std::vector<double> jz;                       // window mean j_z of every bin
  std::vector<std::vector<double>> block_jz;    // j_z of each complete block
  std::vector<bool> reliable;                   // per bin
  std::vector<double> count;                    // mean grains per sample of every bin
  double diameter = 1.0;                        // grain diameter (for the wall band)
  // Rows whose centre lies below this height are left out: the layer the
  // base sweeps (its highest position plus one diameter). -inf: every row.
  double z_min = -std::numeric_limits<double>::infinity();
};

// Throws std::invalid_argument when the input does not match the grid or the
// criterion is invalid. When the wall bands do not fit the grid (2 b wider
// than its radial range) there is no analysis: the class is unclear and
// `skipped` says why (psi is still computed).
RollAnalysis analyse_rolls(const CylindricalGrid &grid, const RollInput &input,
                           const RollCriterion &criterion = {});

}    // namespace annulus

#endif
