// Maps between the restitution coefficient of one normal contact and the
// parameters of the soft-sphere contact law (docs/physics.rst section 5).
// LAMMPS-free: used by the fixes' stability checks, the tests and the tools.
//
// Conventions follow LAMMPS:
//   gran/hooke:           F = k delta - m_eff gamma_n v_n
//   granular hooke + damping coeff_restitution:
//                         F = k delta - alpha sqrt(m_eff k) v_n
//   granular hertz + damping coeff_restitution (k_H = k sqrt(R_eff)):
//                         F = k_H delta^{3/2} - alpha sqrt(m_eff k_H) delta^{1/4} v_n
// with the dimensionless damping coefficient alpha of the restitution e.
#ifndef ANNULUS_CONTACT_MAPS_H
#define ANNULUS_CONTACT_MAPS_H

namespace annulus {

enum class NormalLaw { Hooke, Hertz };

// alpha(e) as LAMMPS's damping coeff_restitution computes it, for e > 0
// (e > 1 gives alpha < 0: an energy-injecting contact).
double damping_coefficient_from_restitution(NormalLaw law, double restitution);
// The inverse of damping_coefficient_from_restitution.
double restitution_from_damping_coefficient(NormalLaw law, double alpha);

// --- Hooke: closed forms --------------------------------------------------
// Duration of a contact that ends at zero overlap; infinite when overdamped.
double hooke_contact_time(double stiffness, double effective_mass, double gamma_n);
// Restitution exp(-gamma_n t_c / 2); 0 when overdamped.
double hooke_restitution(double stiffness, double effective_mass, double gamma_n);
// gamma_n giving restitution e with the given stiffness.
double hooke_gamma_n(double restitution, double stiffness, double effective_mass);
// Inverse maps from (e, t_c): k = m_eff (pi^2 + ln^2 e) / t_c^2, gamma_n = -2 ln(e) / t_c.
double hooke_stiffness_for_contact_time(double restitution, double contact_time,
                                        double effective_mass);
double hooke_gamma_n_for_contact_time(double restitution, double contact_time);

// --- Hertz: from the scale-free impact equation ----------------------------
// In units delta = L x, t = (L / v0) s with L = (m_eff v0^2 / k_H)^{2/5} the
// impact obeys x'' = -x^{3/2} - alpha x^{1/4} x', x(0) = 0, x'(0) = 1, so the
// restitution, the contact time and the maximum overlap in those units depend
// on alpha alone.
struct ScaledHertzImpact {
  double restitution = 0.0;
  double contact_time = 0.0;    // in units of L / v0
  double max_overlap = 0.0;     // in units of L
};
// Followed to the end of the contact however strongly damped (the scaled
// time grows without bound as e -> 0: 60 at e = 1e-6, 3.7e3 at 1e-15); a
// contact still open at s = 1e9 gives an infinite contact time.
ScaledHertzImpact integrate_hertz_impact(double alpha);

// Hertz contact time for an impact at speed v0 with restitution e.
double hertz_contact_time(double hertz_stiffness, double effective_mass, double impact_speed,
                          double restitution);

}    // namespace annulus

#endif
