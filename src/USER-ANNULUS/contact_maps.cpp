#include "contact_maps.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace annulus {

namespace {
  constexpr double kPi = 3.14159265358979323846264338327950288;

  // For Hooke, alpha = -2 ln e / sqrt(pi^2 + ln^2 e); the Hertz form carries
  // the factor sqrt(5)/2 of the linearised Hertz spring (LAMMPS's prefactor).
  double law_prefactor(NormalLaw law)
  {
    return law == NormalLaw::Hooke ? 2.0 : std::sqrt(5.0);
  }
}    // namespace

double damping_coefficient_from_restitution(NormalLaw law, double restitution)
{
  const double log_e = std::log(restitution);
  return -law_prefactor(law) * log_e / std::sqrt(kPi * kPi + log_e * log_e);
}

double restitution_from_damping_coefficient(NormalLaw law, double alpha)
{
  // alpha / c = -ln e / sqrt(pi^2 + ln^2 e)  =>  ln e = -pi b / sqrt(1 - b^2)
  const double b = alpha / law_prefactor(law);
  if (b >= 1.0) return 0.0;
  if (b <= -1.0) return std::numeric_limits<double>::infinity();
  return std::exp(-kPi * b / std::sqrt(1.0 - b * b));
}

double hooke_contact_time(double stiffness, double effective_mass, double gamma_n)
{
  const double omega_sq = stiffness / effective_mass - 0.25 * gamma_n * gamma_n;
  if (omega_sq <= 0.0) return std::numeric_limits<double>::infinity();
  return kPi / std::sqrt(omega_sq);
}

double hooke_restitution(double stiffness, double effective_mass, double gamma_n)
{
  const double t_c = hooke_contact_time(stiffness, effective_mass, gamma_n);
  if (!std::isfinite(t_c)) return 0.0;
  return std::exp(-0.5 * gamma_n * t_c);
}

double hooke_gamma_n(double restitution, double stiffness, double effective_mass)
{
  return damping_coefficient_from_restitution(NormalLaw::Hooke, restitution) *
         std::sqrt(stiffness / effective_mass);
}

double hooke_stiffness_for_contact_time(double restitution, double contact_time,
                                        double effective_mass)
{
  const double log_e = std::log(restitution);
  return effective_mass * (kPi * kPi + log_e * log_e) / (contact_time * contact_time);
}

double hooke_gamma_n_for_contact_time(double restitution, double contact_time)
{
  return -2.0 * std::log(restitution) / contact_time;
}

ScaledHertzImpact integrate_hertz_impact(double alpha)
{
  // Classical RK4 on (x, x'); the step is small against the elastic contact
  // time (about 3.22), and the exit is located by linear interpolation.
  // Strongly damped contacts (e -> 0, alpha -> sqrt 5) end ever more slowly
  // (s = 60 at e = 1e-6, 152 at 1e-8, 3.7e3 at 1e-15): after s = 8 the step
  // grows in proportion to s, which keeps its relative size, so that such
  // contacts are followed to their end (issue 15, item 14).
  constexpr double h0 = 2.0e-5, h_grows_from = 8.0;
  auto accel = [alpha](double x, double v) {
    if (x <= 0.0) return 0.0;
    return -x * std::sqrt(x) - alpha * std::sqrt(std::sqrt(x)) * v;
  };
  ScaledHertzImpact out;
  double x = 0.0, v = 1.0, t = 0.0;
  // A contact still open at s = 1e9 counts as no rebound.
  constexpr double max_time = 1.0e9;
  for (long step = 0; t < max_time; ++step) {
    const double h = h0 * std::max(1.0, t / h_grows_from);
    const double k1x = v, k1v = accel(x, v);
    const double k2x = v + 0.5 * h * k1v, k2v = accel(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
    const double k3x = v + 0.5 * h * k2v, k3v = accel(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
    const double k4x = v + h * k3v, k4v = accel(x + h * k3x, v + h * k3v);
    const double xn = x + h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
    const double vn = v + h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
    if (xn > out.max_overlap) out.max_overlap = xn;
    if (step > 0 && xn <= 0.0) {
      const double frac = x / (x - xn);
      out.contact_time = t + frac * h;
      out.restitution = -(v + frac * (vn - v));
      return out;
    }
    x = xn;
    v = vn;
    t += h;
  }
  out.contact_time = std::numeric_limits<double>::infinity();
  out.restitution = 0.0;
  return out;
}

double hertz_contact_time(double hertz_stiffness, double effective_mass, double impact_speed,
                          double restitution)
{
  const double alpha = damping_coefficient_from_restitution(NormalLaw::Hertz, restitution);
  const ScaledHertzImpact scaled = integrate_hertz_impact(alpha);
  const double length =
      std::pow(effective_mass * impact_speed * impact_speed / hertz_stiffness, 0.4);
  return scaled.contact_time * length / impact_speed;
}

}    // namespace annulus
