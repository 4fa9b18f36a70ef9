// Restitution <-> contact-law maps (docs/physics.rst section 5): Hooke closed forms,
// the damping coefficient alpha(e) of LAMMPS's damping coeff_restitution for
// Hooke and Hertz, and the scale-free Hertz impact integration.
//
// The independent checks integrate the contact ODEs here, with a separate
// RK4 integrator that locates the end of the contact by bisection on the
// length of the last step (so no interpolation error); their tolerances
// come from the error bounds stated at each test.
#include "contact_maps.h"

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <functional>
#include <limits>
#include <vector>

using annulus::NormalLaw;

namespace {

constexpr double kPi = 3.14159265358979323846264338327950288;
const std::vector<double> kRestitutions = {0.1, 0.2, 0.62, 0.79, 0.91, 1.0, 1.2};

// Reference grain (docs/physics.rst section 2) and stiffnesses of the style tests.
constexpr double kMass = 1.874e-4;           // kg; m_eff for a wall or the base
constexpr double kPairMass = 0.5 * kMass;    // m_eff of two equal grains
constexpr double kHookeK = 1.0e5;            // N/m
constexpr double kHertzK = 1.0e7;            // N/m^{3/2}: F = k_H delta^{3/2}

// Elastic Hertz impact in the scaled units of contact_maps.h: energy
// x'^2/2 + (2/5) x^{5/2} = 1/2, x_max = (5/4)^{2/5}, and
// t_c = 2 x_max int_0^1 du / sqrt(1 - u^{5/2}) = 2 x_max (2/5) B(2/5, 1/2).
double exact_elastic_hertz_time()
{
  const double x_max = std::pow(1.25, 0.4);
  const double beta = std::tgamma(0.4) * std::tgamma(0.5) / std::tgamma(0.9);
  return 2.0 * x_max * 0.4 * beta;
}

struct Impact {
  double rebound_ratio = 0.0;    // -v_exit / v_0
  double contact_time = 0.0;
};

// Impact at overlap 0 with closing speed v0 under x'' = accel(x, v); the
// contact ends when x returns to 0. Classical RK4 with step h; the last step
// is shortened by bisection until it ends at x = 0 (to round-off).
Impact integrate_impact(const std::function<double(double, double)> &accel, double v0, double h)
{
  struct State {
    double x, v;
  };
  auto step = [&accel](const State &s, double dt) {
    const double k1x = s.v, k1v = accel(s.x, s.v);
    const double k2x = s.v + 0.5 * dt * k1v, k2v = accel(s.x + 0.5 * dt * k1x, k2x);
    const double k3x = s.v + 0.5 * dt * k2v, k3v = accel(s.x + 0.5 * dt * k2x, k3x);
    const double k4x = s.v + dt * k3v, k4v = accel(s.x + dt * k3x, k4x);
    return State{s.x + dt / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x),
                 s.v + dt / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v)};
  };
  State s{0.0, v0};
  double t = 0.0;
  for (long n = 0; n < 100000000L; ++n) {
    const State next = step(s, h);
    if (n > 0 && next.x <= 0.0) {
      double lo = 0.0, hi = h;    // x(lo) > 0, x(hi) <= 0
      for (int i = 0; i < 200 && hi - lo > 0.0; ++i) {
        const double mid = 0.5 * (lo + hi);
        if (mid <= lo || mid >= hi) break;
        (step(s, mid).x > 0.0 ? lo : hi) = mid;
      }
      return Impact{-step(s, hi).v / v0, t + hi};
    }
    s = next;
    t += h;
  }
  return Impact{0.0, std::numeric_limits<double>::infinity()};
}

// Hooke with m_eff x'' = -k x - m_eff gamma_n x' (LAMMPS gran/hooke).
Impact integrate_hooke(double k, double m, double gamma_n, double v0)
{
  const double omega0 = std::sqrt(k / m);
  auto accel = [k, m, gamma_n](double x, double v) { return -(k / m) * x - gamma_n * v; };
  return integrate_impact(accel, v0, 1.0e-4 / omega0);
}

}    // namespace

// --- alpha(e) ---------------------------------------------------------------

// docs/physics.rst section 5: alpha = c (-ln e) / sqrt(pi^2 + ln^2 e), c = 2 for
// Hooke (from t_c and e of the linear oscillator) and sqrt(5) for Hertz.
// Tolerance: a few ulp of alpha (< 2.3).
TEST(ContactMaps, DampingCoefficientFormula)
{
  for (double e : kRestitutions) {
    const double l = std::log(e);
    const double hooke = -2.0 * l / std::sqrt(kPi * kPi + l * l);
    const double hertz = -std::sqrt(5.0) * l / std::sqrt(kPi * kPi + l * l);
    EXPECT_NEAR(annulus::damping_coefficient_from_restitution(NormalLaw::Hooke, e), hooke,
                8.0 * DBL_EPSILON);
    EXPECT_NEAR(annulus::damping_coefficient_from_restitution(NormalLaw::Hertz, e), hertz,
                8.0 * DBL_EPSILON);
  }
  // e = exp(-pi): alpha = c / sqrt(2).
  EXPECT_NEAR(annulus::damping_coefficient_from_restitution(NormalLaw::Hooke, std::exp(-kPi)),
              std::sqrt(2.0), 8.0 * DBL_EPSILON);
  EXPECT_NEAR(annulus::damping_coefficient_from_restitution(NormalLaw::Hertz, std::exp(-kPi)),
              std::sqrt(2.5), 8.0 * DBL_EPSILON);
  EXPECT_EQ(annulus::damping_coefficient_from_restitution(NormalLaw::Hooke, 1.0), 0.0);
  EXPECT_EQ(annulus::damping_coefficient_from_restitution(NormalLaw::Hertz, 1.0), 0.0);
}

TEST(ContactMaps, DampingCoefficientRoundTripBothLaws)
{
  for (NormalLaw law : {NormalLaw::Hooke, NormalLaw::Hertz}) {
    for (double e : kRestitutions) {
      const double alpha = annulus::damping_coefficient_from_restitution(law, e);
      EXPECT_NEAR(annulus::restitution_from_damping_coefficient(law, alpha), e, 1e-12)
          << (law == NormalLaw::Hooke ? "Hooke" : "Hertz") << " e " << e;
    }
    for (double alpha : {-0.5, -0.1, 0.0, 0.05, 0.3, 1.0, 1.9}) {
      const double e = annulus::restitution_from_damping_coefficient(law, alpha);
      EXPECT_NEAR(annulus::damping_coefficient_from_restitution(law, e), alpha, 1e-12)
          << (law == NormalLaw::Hooke ? "Hooke" : "Hertz") << " alpha " << alpha;
    }
  }
}

// alpha decreases with e, tends to c as e -> 0 (no rebound at alpha >= c) and
// to -c as e -> infinity.
TEST(ContactMaps, DampingCoefficientLimits)
{
  for (NormalLaw law : {NormalLaw::Hooke, NormalLaw::Hertz}) {
    const double c = law == NormalLaw::Hooke ? 2.0 : std::sqrt(5.0);
    double previous = std::numeric_limits<double>::infinity();
    for (double e : {1e-300, 1e-6, 0.1, 0.5, 0.9, 1.0, 1.1, 2.0, 1e6, 1e300}) {
      const double alpha = annulus::damping_coefficient_from_restitution(law, e);
      EXPECT_LT(alpha, previous);
      EXPECT_LT(std::fabs(alpha), c);
      previous = alpha;
    }
    EXPECT_EQ(annulus::restitution_from_damping_coefficient(law, c), 0.0);
    EXPECT_EQ(annulus::restitution_from_damping_coefficient(law, 1.5 * c), 0.0);
    EXPECT_EQ(annulus::restitution_from_damping_coefficient(law, -c),
              std::numeric_limits<double>::infinity());
    EXPECT_EQ(annulus::restitution_from_damping_coefficient(law, 0.0), 1.0);
  }
}

// --- Hooke closed forms -------------------------------------------------------

// t_c = pi / sqrt(k/m - gamma^2/4) and e = exp(-gamma t_c / 2). k/m = 4 and
// gamma = 2 sqrt(3) give omega = 1: t_c = pi, e = exp(-sqrt(3) pi).
TEST(ContactMaps, HookeContactTimeFormula)
{
  const double g = 2.0 * std::sqrt(3.0);
  EXPECT_NEAR(annulus::hooke_contact_time(4.0, 1.0, g), kPi, 16.0 * DBL_EPSILON);
  EXPECT_NEAR(annulus::hooke_restitution(4.0, 1.0, g), std::exp(-std::sqrt(3.0) * kPi),
              16.0 * DBL_EPSILON);
  // Elastic: half a period of the undamped spring.
  EXPECT_NEAR(annulus::hooke_contact_time(kHookeK, kMass, 0.0), kPi * std::sqrt(kMass / kHookeK),
              1e-12 * kPi * std::sqrt(kMass / kHookeK));
  EXPECT_DOUBLE_EQ(annulus::hooke_restitution(kHookeK, kMass, 0.0), 1.0);
  for (double gamma : {-5000.0, 100.0, 3000.0, 25000.0}) {
    for (double m : {kMass, kPairMass}) {
      const double tc = kPi / std::sqrt(kHookeK / m - 0.25 * gamma * gamma);
      EXPECT_NEAR(annulus::hooke_contact_time(kHookeK, m, gamma), tc, 1e-12 * tc);
      EXPECT_NEAR(annulus::hooke_restitution(kHookeK, m, gamma), std::exp(-0.5 * gamma * tc),
                  1e-12);
    }
  }
  // Critically damped and overdamped: the contact never ends, no rebound.
  for (double ratio : {1.0, 1.5, 10.0}) {
    const double gamma = ratio * 2.0 * std::sqrt(4.0);
    EXPECT_EQ(annulus::hooke_contact_time(4.0, 1.0, gamma),
              std::numeric_limits<double>::infinity());
    EXPECT_EQ(annulus::hooke_restitution(4.0, 1.0, gamma), 0.0);
  }
}

// e -> gamma_n -> e for the study's restitutions, to round-off (1e-12).
TEST(ContactMaps, HookeRoundTripRestitutionGammaRestitution)
{
  for (double m : {kMass, kPairMass}) {
    for (double k : {kHookeK, 7.35e4, 1.0}) {
      for (double e : kRestitutions) {
        const double gamma = annulus::hooke_gamma_n(e, k, m);
        EXPECT_NEAR(annulus::hooke_restitution(k, m, gamma), e, 1e-12)
            << "e " << e << " k " << k << " m " << m;
        // LAMMPS conventions: gran/hooke's gamma_n = alpha sqrt(k / m_eff).
        EXPECT_NEAR(gamma,
                    annulus::damping_coefficient_from_restitution(NormalLaw::Hooke, e) *
                        std::sqrt(k / m),
                    1e-14 * std::sqrt(k / m));
      }
    }
  }
}

// k = m (pi^2 + ln^2 e) / t_c^2 and gamma_n = -2 ln e / t_c, and back.
TEST(ContactMaps, HookeInverseMapFromContactTime)
{
  for (double tc : {1.0e-4, 2.0e-5, 1.0}) {
    for (double m : {kMass, kPairMass}) {
      for (double e : kRestitutions) {
        const double l = std::log(e);
        const double k = annulus::hooke_stiffness_for_contact_time(e, tc, m);
        const double gamma = annulus::hooke_gamma_n_for_contact_time(e, tc);
        EXPECT_NEAR(k, m * (kPi * kPi + l * l) / (tc * tc), 1e-14 * k);
        EXPECT_NEAR(gamma, -2.0 * l / tc, 1e-14 / tc);
        EXPECT_NEAR(annulus::hooke_contact_time(k, m, gamma), tc, 1e-12 * tc) << "e " << e;
        EXPECT_NEAR(annulus::hooke_restitution(k, m, gamma), e, 1e-12) << "e " << e;
        // Both ways to gamma_n agree: from (e, t_c) and from (e, k).
        EXPECT_NEAR(annulus::hooke_gamma_n(e, k, m), gamma, 1e-12 / tc);
      }
    }
  }
  // ln e = -pi: k = 2 pi^2 m / t_c^2, gamma_n = 2 pi / t_c.
  EXPECT_NEAR(annulus::hooke_stiffness_for_contact_time(std::exp(-kPi), 0.5, 3.0),
              2.0 * kPi * kPi * 3.0 / 0.25, 1e-13);
  EXPECT_NEAR(annulus::hooke_gamma_n_for_contact_time(std::exp(-kPi), 0.5), 4.0 * kPi, 1e-14);
}

// Independent check: integrate m x'' = -k x - m gamma x' from x = 0,
// x' = v0 until x = 0 again. Error bound: in the variables (omega0 x, v) the
// RK4 step of the linear system errs by at most |h J|^5 / 120 with
// |J| <= omega0 + |gamma| < 3 omega0; with h = 1e-4 / omega0 over at most
// 4e4 steps, and error growth below 1/e = 10, the truncation error is below
// 1e-14 and the accumulated rounding below 1e-11 relative. The bisection ends
// the contact at x = 0 to round-off. Tolerance 1e-9, far above that bound.
TEST(ContactMaps, HookeRestitutionMatchesIndependentOdeIntegration)
{
  for (double m : {kMass, kPairMass}) {
    for (double e : kRestitutions) {
      const double gamma = annulus::hooke_gamma_n(e, kHookeK, m);
      const Impact impact = integrate_hooke(kHookeK, m, gamma, 0.3);
      EXPECT_NEAR(impact.rebound_ratio, annulus::hooke_restitution(kHookeK, m, gamma), 1e-9)
          << "e " << e << " m " << m;
      EXPECT_NEAR(impact.rebound_ratio, e, 1e-9) << "e " << e << " m " << m;
      const double tc = annulus::hooke_contact_time(kHookeK, m, gamma);
      EXPECT_NEAR(impact.contact_time, tc, 1e-9 * tc) << "e " << e << " m " << m;
    }
  }
  // The restitution of the linear law does not depend on the impact speed.
  const double gamma = annulus::hooke_gamma_n(0.91, kHookeK, kMass);
  for (double v0 : {1e-3, 0.3, 30.0}) {
    EXPECT_NEAR(integrate_hooke(kHookeK, kMass, gamma, v0).rebound_ratio, 0.91, 1e-9);
  }
}

// e > 1: energy-injecting contacts (walls with e_w > 1 must be accepted).
// alpha and gamma_n are negative; the Hooke map is symmetric under
// e -> 1/e, gamma -> -gamma: same t_c (only gamma^2 enters), e inverted.
TEST(ContactMaps, EnergyInjectingRestitutionGivesNegativeDamping)
{
  for (double e : {1.05, 1.2, 2.0}) {
    EXPECT_LT(annulus::damping_coefficient_from_restitution(NormalLaw::Hooke, e), 0.0);
    EXPECT_LT(annulus::damping_coefficient_from_restitution(NormalLaw::Hertz, e), 0.0);
    const double gamma = annulus::hooke_gamma_n(e, kHookeK, kMass);
    EXPECT_LT(gamma, 0.0);
    EXPECT_NEAR(gamma, -annulus::hooke_gamma_n(1.0 / e, kHookeK, kMass), 1e-12 * std::fabs(gamma));
    const double tc = annulus::hooke_contact_time(kHookeK, kMass, gamma);
    EXPECT_TRUE(std::isfinite(tc));
    EXPECT_NEAR(tc, annulus::hooke_contact_time(kHookeK, kMass, -gamma), 1e-12 * tc);
    EXPECT_GT(tc, annulus::hooke_contact_time(kHookeK, kMass, 0.0));
    EXPECT_NEAR(annulus::hooke_restitution(kHookeK, kMass, gamma), e, 1e-12 * e);
    EXPECT_NEAR(annulus::hooke_restitution(kHookeK, kMass, gamma) *
                    annulus::hooke_restitution(kHookeK, kMass, -gamma),
                1.0, 1e-12);
    const double k = annulus::hooke_stiffness_for_contact_time(e, 1e-4, kMass);
    EXPECT_LT(annulus::hooke_gamma_n_for_contact_time(e, 1e-4), 0.0);
    EXPECT_NEAR(
        annulus::hooke_restitution(k, kMass, annulus::hooke_gamma_n_for_contact_time(e, 1e-4)), e,
        1e-12 * e);
    // Hertz: the scaled impact gains energy and still ends (bound: below).
    const annulus::ScaledHertzImpact hz = annulus::integrate_hertz_impact(
        annulus::damping_coefficient_from_restitution(NormalLaw::Hertz, e));
    EXPECT_TRUE(std::isfinite(hz.contact_time));
    EXPECT_NEAR(hz.restitution, e, 1e-5 * e);
  }
}

// --- Hertz --------------------------------------------------------------------

// The closed-form alpha(e) of LAMMPS's coeff_restitution is exact for
// x'' = -x^{3/2} - alpha x^{1/4} x': the core's RK4 (h = 2e-5) must reproduce
// it. Error bound of that integrator: away from x = 0 RK4 errs by O(h^4);
// at entry and exit the damping ~ x^{1/4} ~ t^{1/4} is not smooth, and the
// velocity change alpha (4/5) h^{5/4} over such a step bounds the error it
// makes there; a few such steps give <= 4 |alpha| h^{5/4} <= 7e-6 for
// |alpha| <= 1.33 (e >= 0.1). Tolerance 1e-5.
TEST(ContactMaps, HertzIntegrationMatchesCoeffRestitutionMap)
{
  for (double e : kRestitutions) {
    const double alpha = annulus::damping_coefficient_from_restitution(NormalLaw::Hertz, e);
    const annulus::ScaledHertzImpact impact = annulus::integrate_hertz_impact(alpha);
    EXPECT_NEAR(impact.restitution,
                annulus::restitution_from_damping_coefficient(NormalLaw::Hertz, alpha), 1e-5)
        << "e " << e;
    EXPECT_NEAR(impact.restitution, e, 1e-5) << "e " << e;
    // Damping shortens the rebound: the overlap never exceeds the elastic one,
    // and anti-damping (e > 1) exceeds it.
    const double elastic_max = std::pow(1.25, 0.4);
    if (e < 1.0) {
      EXPECT_LT(impact.max_overlap, elastic_max);
    } else if (e > 1.0) {
      EXPECT_GT(impact.max_overlap, elastic_max);
    }
  }
}

// Elastic Hertz: the scaled contact time is 2 (5/4)^{2/5} (2/5) B(2/5, 1/2)
// = 3.21806546..., quoted as 3.2181 (rounded: within 5e-5). For alpha = 0 the
// force x^{3/2} is C^1 at x = 0, so the entry error is O(h^{5/2}) ~ 2e-12,
// RK4 is O(h^4) elsewhere, and linear interpolation of the exit errs by
// |x'''| h^2 / 8 <= 1.5 h^{5/2} / 8 ~ 3e-13: tolerance 1e-9 on t_c, on
// e = 1, and on x_max = (5/4)^{2/5} (sampled on the step grid: error
// |x''| h^2 / 8 ~ 6e-11).
TEST(ContactMaps, HertzElasticScaledContactTime)
{
  const double exact = exact_elastic_hertz_time();
  EXPECT_NEAR(exact, 3.2181, 5e-5);
  const annulus::ScaledHertzImpact impact = annulus::integrate_hertz_impact(0.0);
  EXPECT_NEAR(impact.contact_time, exact, 1e-9);
  EXPECT_NEAR(impact.contact_time, 3.2181, 5e-5 + 1e-9);
  EXPECT_NEAR(impact.restitution, 1.0, 1e-9);
  EXPECT_NEAR(impact.max_overlap, std::pow(1.25, 0.4), 1e-9);
}

// t_c = t_c* (m/k_H)^{2/5} v^{-1/5}. Absolute: against the exact elastic
// constant (1e-9 relative, as above). Scaling: multiplying v by 32 halves t_c,
// m by 32 multiplies it by 4, k_H by 32 divides it by 4; the same scaled
// integration enters both sides, so only the rounding of pow remains (1e-12).
TEST(ContactMaps, HertzContactTimeScaling)
{
  for (double v : {0.03, 0.3, 3.0}) {
    const double tc = annulus::hertz_contact_time(kHertzK, kMass, v, 1.0);
    const double expected =
        exact_elastic_hertz_time() * std::pow(kMass / kHertzK, 0.4) * std::pow(v, -0.2);
    EXPECT_NEAR(tc, expected, 1e-9 * expected) << "v " << v;
  }
  for (double e : {1.0, 0.91, 0.2, 1.2}) {
    const double base = annulus::hertz_contact_time(kHertzK, kMass, 0.3, e);
    EXPECT_TRUE(std::isfinite(base));
    EXPECT_NEAR(annulus::hertz_contact_time(kHertzK, kMass, 9.6, e), 0.5 * base, 1e-12 * base);
    EXPECT_NEAR(annulus::hertz_contact_time(kHertzK, 32.0 * kMass, 0.3, e), 4.0 * base,
                1e-12 * base);
    EXPECT_NEAR(annulus::hertz_contact_time(32.0 * kHertzK, kMass, 0.3, e), 0.25 * base,
                1e-12 * base);
    // Pair contact: m_eff = m/2 shortens it by 2^{-2/5}.
    EXPECT_NEAR(annulus::hertz_contact_time(kHertzK, kPairMass, 0.3, e), std::pow(0.5, 0.4) * base,
                1e-12 * base);
  }
  // Damping lengthens the contact (e < 1), anti-damping shortens it.
  const double elastic = annulus::hertz_contact_time(kHertzK, kMass, 0.3, 1.0);
  EXPECT_GT(annulus::hertz_contact_time(kHertzK, kMass, 0.3, 0.5), elastic);
  EXPECT_LT(annulus::hertz_contact_time(kHertzK, kMass, 0.3, 1.2), elastic);
}

// Independent check in physical units of the convention in contact_maps.h:
// m x'' = -k_H x^{3/2} - alpha sqrt(m k_H) x^{1/4} x' rebounds with e(alpha)
// at every impact speed, with t_c = hertz_contact_time. Own RK4 with step
// 2e-6 L/v0 (L = (m v0^2/k_H)^{2/5}): by the bound above the error is below
// 4 |alpha| (2e-6)^{5/4} ~ 4e-7 (this bound is conservative: the error
// observed is ~2e-9); tolerance 1e-6 on e, and 1e-6 relative on t_c (the
// exit-time error is the position error over v_exit >= 0.2 v0).
TEST(ContactMaps, HertzRestitutionIsSpeedIndependentInPhysicalUnits)
{
  for (double e : {0.2, 0.91, 1.2}) {
    const double alpha = annulus::damping_coefficient_from_restitution(NormalLaw::Hertz, e);
    for (double v0 : {0.03, 3.0}) {
      const double length = std::pow(kMass * v0 * v0 / kHertzK, 0.4);
      auto accel = [alpha](double x, double v) {
        if (x <= 0.0) return 0.0;
        return -(kHertzK / kMass) * x * std::sqrt(x) -
               alpha * std::sqrt(kHertzK / kMass) * std::sqrt(std::sqrt(x)) * v;
      };
      const Impact impact = integrate_impact(accel, v0, 2.0e-6 * length / v0);
      EXPECT_NEAR(impact.rebound_ratio, e, 1e-6) << "e " << e << " v0 " << v0;
      const double tc = annulus::hertz_contact_time(kHertzK, kMass, v0, e);
      EXPECT_NEAR(impact.contact_time, tc, 1e-6 * tc) << "e " << e << " v0 " << v0;
    }
  }
}

// Issue 15, item 14: strongly damped Hertz contacts (e -> 0) last ever longer
// in scaled units; the integration stopped at s = 200 (e below about 5e-9)
// and gave an infinite contact time, which made the fixes skip their
// timestep check. The step now grows with s past s = 8. Reference: the same
// equation by RK4 with the fixed step 1e-4 (its error at these durations is
// far below the tolerance, 1e-4 relative).
TEST(ContactMaps, StronglyDampedHertzContactsAreFollowedToTheirEnd)
{
  auto fixed_step_time = [](double alpha) {
    const double h = 1.0e-4;
    auto accel = [alpha](double x, double v) {
      return x <= 0.0 ? 0.0 : -x * std::sqrt(x) - alpha * std::sqrt(std::sqrt(x)) * v;
    };
    double x = 0.0, v = 1.0, t = 0.0;
    for (long step = 0; step < 100000000L; ++step) {
      const double k1x = v, k1v = accel(x, v);
      const double k2x = v + 0.5 * h * k1v, k2v = accel(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
      const double k3x = v + 0.5 * h * k2v, k3v = accel(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
      const double k4x = v + h * k3v, k4v = accel(x + h * k3x, v + h * k3v);
      const double xn = x + h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
      const double vn = v + h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
      if (step > 0 && xn <= 0.0) return t + h * x / (x - xn);
      x = xn;
      v = vn;
      t += h;
    }
    return HUGE_VAL;
  };
  for (double e : {0.01, 1e-6, 1e-9}) {
    const double alpha = annulus::damping_coefficient_from_restitution(NormalLaw::Hertz, e);
    const double s = annulus::integrate_hertz_impact(alpha).contact_time;
    const double reference = fixed_step_time(alpha);
    EXPECT_NEAR(s, reference, 1e-4 * reference) << "e " << e;
  }
  // Far beyond, still finite and growing as e falls.
  double last = 0.0;
  for (double e : {1e-6, 1e-9, 1e-12, 1e-15}) {
    const double t_c = annulus::hertz_contact_time(kHertzK, kMass, 0.3, e);
    EXPECT_TRUE(std::isfinite(t_c)) << "e " << e;
    EXPECT_GT(t_c, last) << "e " << e;
    last = t_c;
  }
  EXPECT_GT(annulus::integrate_hertz_impact(
                annulus::damping_coefficient_from_restitution(NormalLaw::Hertz, 1e-15))
                .contact_time,
            3000.0);
}
