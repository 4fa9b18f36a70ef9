#include "annulus_stability.h"

#include <algorithm>
#include <cmath>

namespace annulus {

namespace {
  struct LimitPoint {
    double restitution;
    double steps;    // per contact, for a 1% restitution error
  };

  // Worst surface of bench/stress/stability_limits.py (14 Dec 2026): the
  // coarsest step of its sweep (t_c/100 ... t_c/0.6) up to which every
  // error stays below 1%, so each value is on the safe side of the true
  // limit. Hooke e = 0.2 and Hertz e = 0.2 are from
  // bench/restitution/restitution_table.py (base): Hooke 1.29% at
  // t_c/20.3, falling as dt^2; Hertz 1.03% at t_c/50.7. Below e = 0.1 (issue
  // 15, item 14): the same measurement (12 offsets, all three surfaces, 0.3
  // m/s) on a sweep of steps per contact falling by 1.25 from 1e5, the
  // coarsest step of it below 1% (16 Dec 2026); the Hooke limits are the
  // same on the three surfaces, the Hertz ones the worst of them. The error
  // stays of order 2 (Hooke) and 1.0 to 1.5 (Hertz) there.
  constexpr LimitPoint kHookeLimits[] = {
      {1e-8, 1808.1}, {1e-6, 925.7}, {1e-5, 592.5}, {1e-4, 379.2}, {1e-3, 155.3},
      {0.01, 63.6},   {0.02, 50.9},  {0.05, 40.7},  {0.1, 35.4},   {0.2, 23.1},
      {0.5, 13.1},    {0.91, 13.1},  {1.2, 13.1}};
  constexpr LimitPoint kHertzLimits[] = {
      {1e-8, 5650.3}, {1e-6, 1851.5}, {1e-5, 1185.0}, {1e-4, 606.7}, {1e-3, 361.6},
      {0.01, 159.0},  {0.02, 159.0},  {0.05, 101.8},  {0.1, 100.4},  {0.2, 52.0},
      {0.5, 35.4},    {0.91, 9.3},    {1.2, 9.3}};

  // Between two measured restitutions linear in ln e; above the largest the
  // value there (the limit no longer changes with e); below the smallest
  // (1e-8, where the rebound speed, 1e-8 of the impact, starts to drown in
  // round-off) a power of e with the exponent of the last two points, which
  // falls as e -> 0, so that the extrapolation asks for more steps than the
  // trend.
  template <size_t N> double interpolate(const LimitPoint (&points)[N], double restitution)
  {
    if (!(restitution > 0.0)) return HUGE_VAL;
    if (restitution < points[0].restitution) {
      const double slope = std::log(points[1].steps / points[0].steps) /
                           std::log(points[1].restitution / points[0].restitution);
      return points[0].steps * std::pow(restitution / points[0].restitution, slope);
    }
    if (restitution >= points[N - 1].restitution) return points[N - 1].steps;
    for (size_t k = 1; k < N; ++k)
      if (restitution <= points[k].restitution) {
        const double a = std::log(points[k - 1].restitution), b = std::log(points[k].restitution);
        const double w = (std::log(restitution) - a) / (b - a);
        return points[k - 1].steps + w * (points[k].steps - points[k - 1].steps);
      }
    return points[N - 1].steps;
  }

  double error_order(NormalLaw law)
  {
    return law == NormalLaw::Hooke ? 2.0 : 1.0;
  }
}    // namespace

double steps_for_one_percent_error(NormalLaw law, double restitution)
{
  return law == NormalLaw::Hooke ? interpolate(kHookeLimits, restitution)
                                 : interpolate(kHertzLimits, restitution);
}

double restitution_error_estimate(NormalLaw law, double restitution, double steps)
{
  return 0.01 * std::pow(steps_for_one_percent_error(law, restitution) / steps, error_order(law));
}

double steps_for_restitution_error(NormalLaw law, double restitution, double error)
{
  return steps_for_one_percent_error(law, restitution) *
         std::pow(0.01 / error, 1.0 / error_order(law));
}

/* ---------------------------------------------------------------------- */

EnergyBudget::EnergyBudget(double throughput_fraction, double scale_fraction) :
    throughput_fraction_(throughput_fraction), scale_fraction_(scale_fraction)
{}

void EnergyBudget::start(double energy, double work, double dissipated)
{
  started_ = true;
  energy0_ = energy;
  work0_ = last_work_ = work;
  dissipated0_ = last_dissipated_ = dissipated;
  throughput_ = lowest_ = residual_ = excess_ = tolerance_ = 0.0;
  energy_change_ = net_supplied_ = 0.0;
}

double EnergyBudget::check(double energy, double work, double dissipated, double scale)
{
  throughput_ += std::fabs(work - last_work_) + std::fabs(dissipated - last_dissipated_);
  last_work_ = work;
  last_dissipated_ = dissipated;
  energy_change_ = energy - energy0_;
  net_supplied_ = (work - work0_) - (dissipated - dissipated0_);
  residual_ = energy_change_ - net_supplied_;
  const double reduced = residual_ - throughput_fraction_ * throughput_;
  excess_ = std::max(0.0, reduced - lowest_);
  lowest_ = std::min(lowest_, reduced);
  tolerance_ = scale_fraction_ * scale;
  if (tolerance_ <= 0.0) return excess_ > 0.0 ? HUGE_VAL : 0.0;
  return excess_ / tolerance_;
}

}    // namespace annulus
