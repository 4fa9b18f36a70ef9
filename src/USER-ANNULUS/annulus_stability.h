// Numerical-stability checks of the boundary fixes, LAMMPS-free:
// - the restitution error of a boundary contact resolved with a given
//   number of timesteps, from the measured stability limits
//   (bench/stress/stability_limits.py, docs/contact_models.rst);
// - the energy budget of a whole scene: the grains' mechanical energy can
//   change by no more than the boundaries supply, since grain-grain
//   contacts with e <= 1 only dissipate.
#ifndef ANNULUS_STABILITY_H
#define ANNULUS_STABILITY_H

#include "contact_maps.h"

namespace annulus {

// Timesteps per contact at which the worst restitution error of a boundary
// contact (any surface, any start offset) reaches 1%: measured for e = 1e-8,
// 1e-6, 1e-5, 1e-4, 1e-3, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 0.91, 1.2 and
// interpolated in ln e between them; above 1.2 the value at 1.2, below 1e-8
// extrapolated as a power of e (see docs/contact_models.rst); infinite for
// e <= 0.
double steps_for_one_percent_error(NormalLaw law, double restitution);
// Estimated worst restitution error (a fraction, 0.01 = 1%) at `steps`
// timesteps per contact: 1% x (n_1 / steps)^p with n_1 as above and the
// measured order p (2 for Hooke, 1 for Hertz, whose error falls more slowly).
double restitution_error_estimate(NormalLaw law, double restitution, double steps);
// Steps per contact that bring the estimated error down to `error`.
double steps_for_restitution_error(NormalLaw law, double restitution, double error);

// Energy budget of a scene, checked at a sequence of times t_0 < t_1 < ...
// With E the mechanical energy of the grains (kinetic, rotational,
// gravitational, and the elastic energy of every contact, grain-grain and
// boundary), W the work the boundaries did on them and D what the
// boundaries dissipated (both cumulative), the residual
//   R_k = (E_k - E_0) - [(W_k - W_0) - (D_k - D_0)]
// is minus the grain-grain dissipation: it can only fall. Numerically it
// may rise by the first-order error of the boundary tallies, a fraction of
// the energy they passed (|dW| + |dD| summed over the intervals), and by
// the timestep error of the contacts in progress, a fraction of the
// energy scale. The excess
//   X_k = max_{j<k} [R_k - R_j - throughput_fraction (T_k - T_j)]
// is the rise of R over any earlier check beyond the tally error; it is
// too large when X_k > scale_fraction * S_k, S_k the energy scale given.
class EnergyBudget {
 public:
  EnergyBudget(double throughput_fraction, double scale_fraction);
  // Starts the budget (a run's setup) from this energy and these tallies.
  void start(double energy, double work, double dissipated);
  // A check: returns X_k / (scale_fraction * scale), > 1 when energy was
  // created beyond the tolerance.
  double check(double energy, double work, double dissipated, double scale);

  bool started() const { return started_; }
  double residual() const { return residual_; }        // R_k
  double excess() const { return excess_; }            // X_k
  double tolerance() const { return tolerance_; }      // scale_fraction * S_k
  double throughput() const { return throughput_; }    // T_k
  double energy_change() const { return energy_change_; }
  double net_supplied() const { return net_supplied_; }

 private:
  double throughput_fraction_, scale_fraction_;
  bool started_ = false;
  double energy0_ = 0.0, work0_ = 0.0, dissipated0_ = 0.0;
  double last_work_ = 0.0, last_dissipated_ = 0.0;
  double throughput_ = 0.0;
  double lowest_ = 0.0;    // min_j (R_j - throughput_fraction T_j)
  double residual_ = 0.0, excess_ = 0.0, tolerance_ = 0.0;
  double energy_change_ = 0.0, net_supplied_ = 0.0;
};

}    // namespace annulus

#endif
