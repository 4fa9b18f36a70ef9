// Time-averaged fields of grains on a CylindricalGrid, with standard errors
// from block averaging (docs/physics.rst section 6).
// LAMMPS-free: used by compute annulus/bin, fix annulus/ave and the engine.
//
// Definitions (per (r, z) bin, over the whole averaging window):
//   w_i          weight of grain i in the bin: 1 (centre counting), or the
//                fraction of its volume inside the bin (overlap weighting)
//   count        mean over samples of sum_i w_i
//   eta          mean over samples of sum_i w_i V_i / V_bin
//   v_k          sum w v_k / sum w, k = r, theta, z (window-weighted mean)
//   T2_k         (1/2) sum w m v_k^2 / sum w        (second moment, the study's)
//   Tf_k         T2_k - (1/2) (sum w m v_k)^2 / (sum w m sum w), k = r, theta, z
//                (fluctuation about the window's local mean velocity)
//   T2_x         (1/2) sum w m v_x^2 / sum w (the Cartesian horizontal x of the
//                study, the second moment taken as it is)
//   Tf_x         (Tf_r + Tf_theta) / 2: the fluctuation of v_x about the local
//                mean velocity, averaged round the ring. (The ring mean of v_x
//                itself vanishes, so subtracting it would leave the mean
//                flow's energy in Tf_x.)
//   T_iso        2 T_x + T_z (the study's isotropic combination), both forms
// Samples are grouped into blocks of `samples_per_block`; each block gives
// its own value of every field, and the standard error of a field is the
// standard deviation of its complete-block values over sqrt(#blocks).
// v_k, T2_k, Tf_k and T_iso are NaN in a bin without grains, and their errors
// come from the complete blocks with grains in the bin (NaN with fewer than
// two); count, eta and j_k are 0 without grains and their errors come from
// all complete blocks. Before any sample every value is NaN.
#ifndef ANNULUS_FIELDS_H
#define ANNULUS_FIELDS_H

#include "annulus_binning.h"

#include <string>
#include <vector>

namespace annulus {

enum Component { COMP_R = 0, COMP_THETA, COMP_Z, COMP_X, NUM_COMPONENTS };

struct Grain {
  double x, y, z;       // position
  double vx, vy, vz;    // velocity
  double mass, radius;
};

// Per-bin sums of one sample, in a flat array that an MPI adapter can reduce
// with MPI_SUM before handing it back (values per bin, bin-major).
struct SampleSums {
  static constexpr int kWeight = 0;      // sum w
  static constexpr int kVolume = 1;      // sum w V_grain
  static constexpr int kMass = 2;        // sum w m
  static constexpr int kMomentum = 3;    // 3 values: sum w m v_k, k = r, theta, z
  static constexpr int kVelocity = 6;    // 3 values: sum w v_k, k = r, theta, z
  static constexpr int kEnergy = 9;      // 4 values: sum w m v_k^2, k = r, theta, z, x
  static constexpr int kPerBin = 13;
  std::vector<double> values;    // nbins * kPerBin
};

struct BinField {
  double value = 0.0;
  double error = 0.0;    // standard error from block averaging; NaN with < 2 blocks
};

struct BinStatistics {
  double weight_per_sample = 0.0;                 // mean count of grains
  BinField eta;                                   // packing fraction
  BinField velocity[3];                           // r, theta, z
  BinField second_moment[NUM_COMPONENTS];         // T2_k
  BinField fluctuation[NUM_COMPONENTS];           // Tf_k
  BinField second_moment_iso, fluctuation_iso;    // 2 T_x + T_z
  BinField number_flux[3];    // j_k = n v_k = (sum w v_k) / (samples V_bin), k = r, theta, z
  bool reliable = false;      // enough samples with grains (see min_weight)
};

// T2_k and Tf_k (k = r, theta, z, x) of one bin from its SampleSums values
// (kPerBin of them, summed over any number of samples); NaN without grains.
struct BinTemperatures {
  double second_moment[NUM_COMPONENTS];
  double fluctuation[NUM_COMPONENTS];
};
BinTemperatures bin_temperatures(const double *sums);

class FieldAccumulator {
 public:
  // overlap_weighting: weights from sphere_overlaps() instead of centre
  // counting. samples_per_block >= 1.
  FieldAccumulator(const CylindricalGrid &grid, bool overlap_weighting, int samples_per_block);

  // One sample: add this rank's grains into sums (zeroed first), reduce the
  // sums across ranks if needed, then commit them.
  void add_grains(const std::vector<Grain> &grains, SampleSums &sums) const;
  void add_grain(const Grain &grain, SampleSums &sums) const;
  SampleSums empty_sums() const;
  void commit_sample(const SampleSums &sums);

  long samples() const { return samples_; }
  int complete_blocks() const;
  const CylindricalGrid &grid() const { return grid_; }
  bool overlap_weighting() const { return overlap_weighting_; }
  int samples_per_block() const { return samples_per_block_; }
  // The SampleSums values summed over the window and over each complete block
  // (nbins * SampleSums::kPerBin each), e.g. for combining bins.
  const std::vector<double> &window_sums() const { return window_; }
  const std::vector<std::vector<double>> &block_sums() const { return blocks_; }

  // Statistics over all committed samples. A bin is reliable when it holds
  // at least min_weight grains in total over the window and at least two
  // complete blocks have grains in it.
  std::vector<BinStatistics> statistics(double min_weight = 10.0) const;

  // Per-block mean count (grains, or weights, per sample) of every bin:
  // complete blocks x bins.
  std::vector<std::vector<double>> block_counts() const;

  // Per-block time averages of the number flux density j_k = n v_k of every
  // bin (k = COMP_R, COMP_THETA or COMP_Z): complete blocks x bins. The
  // stream function's errors come from these.
  std::vector<std::vector<double>> block_number_flux(Component component) const;

  void reset();

 private:
  CylindricalGrid grid_;
  bool overlap_weighting_;
  int samples_per_block_;
  long samples_ = 0;
  std::vector<double> window_;           // sums over all samples
  std::vector<double> current_block_;    // sums of the block being filled
  int samples_in_block_ = 0;
  std::vector<std::vector<double>> blocks_;    // sums of each complete block
};

// The reliability rule of a bin: at least min_weight grains (weights) in
// total over the window, and grains in at least two complete blocks (so that
// its block errors mean something).
inline bool bin_reliable(double total_weight, int blocks_with_grains, double min_weight)
{
  return total_weight >= min_weight && blocks_with_grains >= 2;
}

// Adds to counts[k] the grains whose centre lies inside the grid in azimuthal
// sector k (counts has grid.ntheta() entries): the density whose azimuthal
// modes analyse_fields() reports (always centre counting).
void add_sector_counts(const CylindricalGrid &grid, const std::vector<Grain> &grains,
                       std::vector<double> &counts);

// 1D reductions of the time-averaged fields.
// eta(z): packing fraction of each height slab over the whole cross-section
// (volume-weighted mean of the bins' eta), with its error.
std::vector<BinField> packing_fraction_profile(const FieldAccumulator &acc);
// Radial profile of a temperature component over the height band
// [z_from, z_to] (bins whose centre lies in it): the mean of the bins' own
// temperatures weighted by their grain counts, fluctuation (true) or second
// moment (false). Each bin's fluctuation is about its own mean velocity, so a
// mean flow that changes with height inside the band is not counted as
// temperature.
std::vector<BinField> temperature_profile(const FieldAccumulator &acc, Component component,
                                          bool fluctuation, double z_from, double z_to);

}    // namespace annulus

#endif
