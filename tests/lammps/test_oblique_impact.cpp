// Issue 16, item 1: friction and rotation at the boundaries. One grain hits
// the base (static and moving), the inner wall and the outer wall obliquely
// (along the axis and round the cylinder), with and without spin, through
// fix annulus/base and fix annulus/wall with LAMMPS's tangential models
// linear_history and mindlin, at the package's recommended timestep (t_c/20
// of the grain-grain contact). Measured: the normal restitution and the
// tangential restitution of the contact point,
//   beta = -(g_t' . t) / (g_t . t),  g_t = v_t - a omega x n,
// (n from the surface to the centre, a the radius, velocities relative to
// the surface), against
//  - an independent integration of the same contact law (RK4 at t_c/32000,
//    written here from LAMMPS's equations: normal force with coeff_restitution
//    damping, tangential spring, dashpot and Coulomb limit mu |F_n|), at every
//    angle;
//  - Walton's three-parameter model (normal restitution e, friction mu,
//    tangential restitution at sticking beta0), beta = min(beta0, -1 + mu
//    (1 + e)(1 + 1/q) |g_n| / |g_t|) with q = 2/5: exact for a contact that
//    slides throughout, and with the matched settings k_t = 2/7 k_n,
//    x_gamma_t = 2/7 exact at every angle with beta0 = e (the sticking slip's
//    oscillator is then the normal one times 2/7 tan psi: F_t / F_n is
//    constant while the contact sticks); the map from the soft parameters
//    to Walton's, against the Walton parameters fitted to the impacts;
// and the spin change against the tangential impulse, I dw = -a n x J_t.
// Tolerances are the measured timestep errors, with the error at dt/2
// required to be smaller (stated at each check); docs/contact_models.rst,
// "Friction and rotation at the boundaries", has the tables (set
// ANNULUS_OBLIQUE_TABLES=1 to print every impact).
//
// Also: rolling on the vibrating base (the no-slip condition v = a w reached
// at the velocity angular momentum conservation predicts, and the
// deceleration of rolling sds), and the energy books closed with rotation
// (the fixes' work and dissipation tallies against the translational plus
// rotational kinetic energy of nve/sphere).
#include "lammps_session.h"

#include "contact_maps.h"
#include "small_vectors.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

using annulus_test::LammpsSession;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDiameter = 0.005;    // m, the study's glass beads
constexpr double kRadius = 0.5 * kDiameter;
constexpr double kMass = 1.874e-4;                             // kg
constexpr double kQ = 0.4;                                     // I = q m a^2: LAMMPS's solid sphere
constexpr double kInertia = kQ * kMass * kRadius * kRadius;    // kg m^2
constexpr double kInner = 0.0175, kOuter = 0.0725;             // m, wall radii
constexpr double kSpeed = 0.3;        // m/s, |g| of the contact point before the impact
constexpr double kBaseSpeed = 0.1;    // m/s, the moving base (ramp 0.05 m at 1 Hz)

std::string format(const char *pattern, ...)
{
  char buffer[4096];
  va_list args;
  va_start(args, pattern);
  std::vsnprintf(buffer, sizeof(buffer), pattern, args);
  va_end(args);
  return buffer;
}

// Positions and velocities (3) and the reference's state (4).
using namespace annulus::test_vectors;

/* ----------------------------------------------------------------------
   The contact models
------------------------------------------------------------------------- */

enum class Normal { Hooke, Hertz, HertzMaterial };
enum class Tangential { LinearHistory, Mindlin };

struct Model {
  const char *name;
  Normal normal;
  double stiffness;    // hooke N/m; hertz N/m^2 (F = k sqrt(R_eff d) d); hertz/material: E, Pa
  double poisson;      // hertz/material only
  double restitution;
  Tangential tangential;
  double k_t;    // linear_history N/m; mindlin N/m^2 (F_t = k_t sqrt(R_eff d) xi); < 0: NULL
  double x_gamma_t;
  double mu;
};

// The recommended Hooke stiffness (potentials/hooke_2pct.lmp): grain-grain
// contacts of t_c = 0.1 ms with e = 0.91; dt = t_c/20.
const double kHookeStiffness = annulus::hooke_stiffness_for_contact_time(0.91, 1.0e-4, 0.5 * kMass);
constexpr double kHertzStiffness = 2.0e8;    // N/m^2, the soft Hertz law of the docs
constexpr double kGlassModulus = 6.3e10, kGlassPoisson = 0.23;

// k_t = 2/7 k_n and x_gamma_t = 2/7: the tangential oscillator of a
// sticking contact (effective mass q m / (1 + q) = 2/7 m) is then the normal
// one, and Walton's model holds with beta0 = e.
const Model kHookeMatched{"hooke_linear_history_matched",
                          Normal::Hooke,
                          kHookeStiffness,
                          0.0,
                          0.91,
                          Tangential::LinearHistory,
                          2.0 / 7.0 * kHookeStiffness,
                          2.0 / 7.0,
                          0.3};
// The classic choice k_t = 2/7 k_n with x_gamma_t = 1/2 (Silbert et al.'s
// gamma_t = gamma_n / 2): more tangential damping, a smaller beta0.
const Model kHookeSilbert{"hooke_linear_history_silbert",
                          Normal::Hooke,
                          kHookeStiffness,
                          0.0,
                          0.91,
                          Tangential::LinearHistory,
                          2.0 / 7.0 * kHookeStiffness,
                          0.5,
                          0.3};
const Model kHertzMatched{"hertz_mindlin_matched",
                          Normal::Hertz,
                          kHertzStiffness,
                          0.0,
                          0.91,
                          Tangential::Mindlin,
                          2.0 / 7.0 * kHertzStiffness,
                          2.0 / 7.0,
                          0.3};
// The same without the tangential dashpot: the recommended Hertz setting
// (with a dashpot the start of a contact is ill-posed, see ill_posed()).
const Model kHertzUndamped{"hertz_mindlin_undamped",
                           Normal::Hertz,
                           kHertzStiffness,
                           0.0,
                           0.91,
                           Tangential::Mindlin,
                           2.0 / 7.0 * kHertzStiffness,
                           0.0,
                           0.3};
// Glass with Mindlin's own stiffness (k_t = 8 G_eff from E and nu), the
// example of docs/fix_annulus_base.rst.
const Model kGlassMindlin{"hertz_material_mindlin_glass",
                          Normal::HertzMaterial,
                          kGlassModulus,
                          kGlassPoisson,
                          0.91,
                          Tangential::Mindlin,
                          -1.0,
                          1.0,
                          0.3};

bool is_hertz(const Model &m)
{
  return m.normal != Normal::Hooke;
}

// The words after "granular".
std::string model_words(const Model &m)
{
  std::string normal;
  if (m.normal == Normal::Hooke) normal = format("hooke %.17g %.17g", m.stiffness, m.restitution);
  if (m.normal == Normal::Hertz) normal = format("hertz %.17g %.17g", m.stiffness, m.restitution);
  if (m.normal == Normal::HertzMaterial)
    normal = format("hertz/material %.17g %.17g %.17g", m.stiffness, m.restitution, m.poisson);
  const std::string k_t = m.k_t < 0.0 ? std::string("NULL") : format("%.17g", m.k_t);
  return normal + " damping coeff_restitution tangential " +
         (m.tangential == Tangential::LinearHistory ? "linear_history " : "mindlin ") + k_t +
         format(" %.17g %.17g", m.x_gamma_t, m.mu);
}

// F_el = kappa d (hooke) or kappa sqrt(R_eff d) d (hertz): LAMMPS's wall
// coefficient (hertz/material: 4/3 E/(2(1 - nu^2)), a grain and a surface
// of the same material; the same value LAMMPS takes for two equal grains).
double normal_coefficient(const Model &m)
{
  if (m.normal != Normal::HertzMaterial) return m.stiffness;
  return 4.0 / 3.0 * m.stiffness / (2.0 * (1.0 - m.poisson * m.poisson));
}

// Mindlin's NULL stiffness for a wall: 8 G_eff = 8 E / (4 (2 - nu)(1 + nu)).
double tangential_coefficient(const Model &m)
{
  if (m.k_t >= 0.0) return m.k_t;
  return 8.0 * m.stiffness / (4.0 * (2.0 - m.poisson) * (1.0 + m.poisson));
}

double grain_grain_contact_time(const Model &m)
{
  const double meff = 0.5 * kMass;
  if (!is_hertz(m))
    return annulus::hooke_contact_time(m.stiffness, meff,
                                       annulus::hooke_gamma_n(m.restitution, m.stiffness, meff));
  return annulus::hertz_contact_time(normal_coefficient(m) * std::sqrt(0.5 * kRadius), meff, kSpeed,
                                     m.restitution);
}

// The package's recommended timestep: t_c/20 of the grain-grain contact
// (docs/contact_models.rst, "Choosing the timestep"), at kSpeed for Hertz.
double recommended_timestep(const Model &m)
{
  return grain_grain_contact_time(m) / 20.0;
}

/* ----------------------------------------------------------------------
   The reference: the same contact law, integrated at a tiny step. A plane
   impact: overlap d, its rate d' (approach), the tangential spring xi and the
   slip u of the contact point. LAMMPS (GranularModel with contact_type WALL):
     F_n = F_el(d) + c(d) d',  c = alpha sqrt(m F_el / d)   (coeff_restitution)
     F_t = -k_s xi - x_gamma_t c u,  clipped to mu |F_n|, the spring then
           reset to the clipped force; xi' = u
     k_s = k_t (linear_history) or k_t sqrt(R_eff d) (mindlin)
     m d'' = -F_n,  m u' = (1 + 1/q) F_t   (translation and rotation)
------------------------------------------------------------------------- */

struct Rebound {
  double e_n;         // -d'(end) / d'(0): the normal restitution
  double beta;        // -u(end) / u(0): the tangential restitution
  double duration;    // s
};

class ReferenceContact {
 public:
  ReferenceContact(const Model &m, double reff) :
      model(m), reff(reff), kappa(normal_coefficient(m)), k_t(tangential_coefficient(m)),
      alpha(annulus::damping_coefficient_from_restitution(
          is_hertz(m) ? annulus::NormalLaw::Hertz : annulus::NormalLaw::Hooke, m.restitution))
  {}

  double elastic_time(double g_n) const
  {
    if (!is_hertz(model)) return kPi * std::sqrt(kMass / kappa);
    return annulus::hertz_contact_time(kappa * std::sqrt(reff), kMass, g_n, 1.0);
  }

  Rebound impact(double g_n, double g_t, int steps_per_contact) const
  {
    const double h = elastic_time(g_n) / steps_per_contact;
    State s{0.0, g_n, 0.0, g_t};
    double t = 0.0;
    for (int step = 0; step < 100 * steps_per_contact; ++step) {
      const State k1 = rate(s);
      const State k2 = rate(s + 0.5 * h * k1);
      const State k3 = rate(s + 0.5 * h * k2);
      const State k4 = rate(s + h * k3);
      State next = s + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
      if (next[0] < 0.0) {
        const double f = s[0] / (s[0] - next[0]);
        const State end = s + f * (next - s);
        return {-end[1] / g_n, -end[3] / g_t, t + f * h};
      }
      s = clip_spring(next);
      t += h;
    }
    return {NAN, NAN, NAN};
  }

 private:
  using State = std::array<double, 4>;    // d, d', xi, u

  double damping(double d) const
  {
    if (!is_hertz(model)) return alpha * std::sqrt(kMass * kappa);
    return alpha * std::sqrt(kMass * kappa * std::sqrt(reff)) * std::pow(std::max(d, 0.0), 0.25);
  }
  double elastic(double d) const
  {
    return is_hertz(model) ? kappa * std::sqrt(reff * d) * d : kappa * d;
  }
  double spring(double d) const
  {
    return model.tangential == Tangential::Mindlin ? k_t * std::sqrt(reff * d) : k_t;
  }
  // Normal force, tangential force (clipped) and the trial force.
  void forces(const State &s, double &f_n, double &f_t, double &trial) const
  {
    const double d = std::max(s[0], 0.0);
    const double c = damping(d);
    f_n = elastic(d) + c * s[1];
    trial = -spring(d) * s[2] - model.x_gamma_t * c * s[3];
    const double limit = model.mu * std::fabs(f_n);
    f_t = std::fabs(trial) > limit ? std::copysign(limit, trial) : trial;
  }
  State rate(const State &s) const
  {
    double f_n, f_t, trial;
    forces(s, f_n, f_t, trial);
    return {s[1], -f_n / kMass, s[3], (1.0 + 1.0 / kQ) * f_t / kMass};
  }
  // After each step, as LAMMPS: a clipped force resets the spring to it.
  State clip_spring(State s) const
  {
    double f_n, f_t, trial;
    forces(s, f_n, f_t, trial);
    const double k = spring(std::max(s[0], 0.0));
    if (f_t != trial && k > 0.0) s[2] = -(f_t + model.x_gamma_t * damping(s[0]) * s[3]) / k;
    return s;
  }

  Model model;
  double reff, kappa, k_t, alpha;
};

// Walton's model: sliding branch and the sticking plateau beta0.
double walton_beta(double e, double mu, double beta0, double g_n, double g_t)
{
  return std::min(beta0, -1.0 + mu * (1.0 + e) * (1.0 + 1.0 / kQ) * g_n / g_t);
}

/* ----------------------------------------------------------------------
   LAMMPS: a volley of grains, each hitting the surface once at its own
   angle, far enough apart never to meet; no gravity, so that each impact is
   a two-body collision with a known incoming state.
------------------------------------------------------------------------- */

enum class Surface {
  StaticBase,
  MovingBase,
  InnerWall,
  OuterWall,
  InnerWallAzimuthal,
  OuterWallAzimuthal
};

const char *surface_name(Surface s)
{
  switch (s) {
  case Surface::StaticBase:
    return "StaticBase";
  case Surface::MovingBase:
    return "MovingBase";
  case Surface::InnerWall:
    return "InnerWall";
  case Surface::OuterWall:
    return "OuterWall";
  case Surface::InnerWallAzimuthal:
    return "InnerWallAzimuthal";
  case Surface::OuterWallAzimuthal:
    return "OuterWallAzimuthal";
  }
  return "";
}

bool on_base(Surface s)
{
  return s == Surface::StaticBase || s == Surface::MovingBase;
}
bool on_inner(Surface s)
{
  return s == Surface::InnerWall || s == Surface::InnerWallAzimuthal;
}
bool azimuthal(Surface s)
{
  return s == Surface::InnerWallAzimuthal || s == Surface::OuterWallAzimuthal;
}

// Effective radius of the contact, as LAMMPS forms it from the curvature
// radius the fixes pass (docs/contact_models.rst).
double effective_radius(Surface s)
{
  if (on_base(s)) return kRadius;
  if (on_inner(s)) return kRadius * kInner / (kRadius + kInner);
  return kRadius * kOuter / (kOuter - kRadius);
}

// Radius of the circle the centre touches the wall on.
double contact_circle(Surface s)
{
  return on_inner(s) ? kInner + kRadius : kOuter - kRadius;
}

struct Shot {
  double angle;     // impact angle psi, degrees: tan psi = |g_t| / |g_n|
  double offset;    // where the contact starts between two steps (0 to 1)
};

struct Measured {
  double g_n, g_t;    // incoming normal approach speed and slip, m/s
  double e_n, beta;
  double spin_error;    // |I dw + a n x m dv_t| / |a m dv|: torque against force
};

struct Volley {
  std::vector<Measured> shots;
  double kinetic_before, kinetic_after;    // translational + rotational
  double work, dissipated;                 // the fixes' tallies
  int contacts_left;
};

// Unit normal (surface to centre) and tangent of shot k at its contact point.
void contact_frame(Surface s, Vec &n, Vec &t)
{
  if (on_base(s)) {
    n = {0.0, 0.0, 1.0};
    t = {1.0, 0.0, 0.0};
    return;
  }
  n = {on_inner(s) ? 1.0 : -1.0, 0.0, 0.0};
  t = azimuthal(s) ? Vec{0.0, 1.0, 0.0} : Vec{0.0, 0.0, 1.0};
}

Vec shot_origin(Surface s, int k)
{
  // Base: a grid in the plane; walls: a column along the axis (z).
  if (on_base(s)) return {0.012 * (k % 6) - 0.03, 0.012 * (k / 6) - 0.03, 0.0};
  return {contact_circle(s), 0.0, 0.01 + 0.008 * k};
}

Volley fire(const Model &m, Surface s, bool spinning, const std::vector<Shot> &shots, double dt)
{
  LammpsSession lmp;
  lmp.run(annulus_test::granular_box(0.1, -0.06, 0.02 + 0.008 * shots.size(), kHookeStiffness, 0.91,
                                     dt, false));
  Vec n, t;
  contact_frame(s, n, t);
  const Vec b = cross(n, t);
  const double base_speed = (s == Surface::MovingBase) ? kBaseSpeed : 0.0;
  const Vec wall_velocity{0.0, 0.0, base_speed};
  const ReferenceContact reference(m, effective_radius(s));
  double longest = 0.0, kinetic_before = 0.0;
  std::vector<Vec> v0(shots.size()), w0(shots.size());
  std::vector<double> g_n(shots.size()), g_t(shots.size());
  for (size_t k = 0; k < shots.size(); ++k) {
    const double psi = shots[k].angle * kPi / 180.0;
    g_n[k] = kSpeed * std::cos(psi);
    g_t[k] = kSpeed * std::sin(psi);
    // Non-spinning: the centre slides at g_t. Spinning: the centre moves
    // backwards at g_t/2 and the spin gives the contact point 1.5 g_t:
    // v_t - a w x n = g_t t with w = -1.5 g_t / a (n x t).
    const double v_t = spinning ? -0.5 * g_t[k] : g_t[k];
    w0[k] = spinning ? (-1.5 * g_t[k] / kRadius) * b : Vec{0.0, 0.0, 0.0};
    v0[k] = wall_velocity + (-g_n[k]) * n + v_t * t;
    // The contact starts after 2 + offset steps.
    const double approach = (2.0 + shots[k].offset) * dt;
    const Vec start = shot_origin(s, k) + (on_base(s) ? kRadius : 0.0) * n +
                      approach * (-1.0 * v0[k]) + approach * wall_velocity;
    lmp.run(format("create_atoms 1 single %.17g %.17g %.17g units box\n"
                   "set atom %d diameter %.17g mass %.17g vx %.17g vy %.17g vz %.17g "
                   "omega %.17g %.17g %.17g\n",
                   start[0], start[1], start[2], static_cast<int>(k + 1), kDiameter, kMass,
                   v0[k][0], v0[k][1], v0[k][2], w0[k][0], w0[k][1], w0[k][2]));
    longest = std::max(longest, approach + reference.impact(g_n[k], g_t[k], 2000).duration);
    kinetic_before += 0.5 * kMass * dot(v0[k], v0[k]) + 0.5 * kInertia * dot(w0[k], w0[k]);
  }
  if (on_base(s))
    lmp.run("fix surface all annulus/base granular " + model_words(m) +
            (s == Surface::MovingBase ? " drive ramp 0.05 1" : " drive sawtooth 0 1") +
            format(" impact_speed %.17g", kSpeed));
  else
    lmp.run("fix surface all annulus/wall granular " + model_words(m) +
            format(" inner %.17g outer %.17g impact_speed %.17g", kInner, kOuter, kSpeed));
  lmp.run(format("run %ld", static_cast<long>(longest / dt) + 5));

  Volley volley;
  const std::vector<double> x = lmp.gather("x", 3), v = lmp.gather("v", 3),
                            w = lmp.gather("omega", 3);
  volley.kinetic_before = kinetic_before;
  volley.kinetic_after = 0.0;
  for (size_t k = 0; k < shots.size(); ++k) {
    const Vec xk{x[3 * k], x[3 * k + 1], x[3 * k + 2]};
    const Vec vk{v[3 * k], v[3 * k + 1], v[3 * k + 2]};
    const Vec wk{w[3 * k], w[3 * k + 1], w[3 * k + 2]};
    volley.kinetic_after += 0.5 * kMass * dot(vk, vk) + 0.5 * kInertia * dot(wk, wk);
    // The frame where the contact ended: on a wall, where the centre's
    // straight free flight since then crosses back onto the contact circle.
    Vec n1 = n, t1 = t;
    if (!on_base(s)) {
      const double rc = contact_circle(s);
      const double px = xk[0], py = xk[1], vx = vk[0], vy = vk[1];
      // |p - v tau|^2 = rc^2, smallest tau > 0
      const double qa = vx * vx + vy * vy, qb = -2.0 * (px * vx + py * vy),
                   qc = px * px + py * py - rc * rc;
      const double root = std::sqrt(std::max(qb * qb - 4.0 * qa * qc, 0.0));
      const double tau1 = (-qb - root) / (2.0 * qa), tau2 = (-qb + root) / (2.0 * qa);
      const double tau = (tau1 > 0.0) ? tau1 : tau2;
      const double ex = px - vx * tau, ey = py - vy * tau, er = std::hypot(ex, ey);
      const double sign = on_inner(s) ? 1.0 : -1.0;
      n1 = {sign * ex / er, sign * ey / er, 0.0};
      // The tangent turned with the normal about z.
      const double c = dot(n, n1), sn = cross(n, n1)[2];
      t1 = {c * t[0] - sn * t[1], sn * t[0] + c * t[1], t[2]};
    }
    const Vec rel = vk - wall_velocity;
    const Vec g1 = rel - dot(rel, n1) * n1 - kRadius * cross(wk, n1);
    Measured r;
    r.g_n = g_n[k];
    r.g_t = g_t[k];
    r.e_n = dot(rel, n1) / g_n[k];
    r.beta = -dot(g1, t1) / g_t[k];
    // The contact's torque is that of its tangential force at -a n.
    const Vec dv = vk - v0[k], dw = wk - w0[k];
    const Vec dv_t = dv - dot(dv, n) * n;
    const Vec torque_impulse = kInertia * dw;
    const Vec expected = cross((-kRadius) * n, kMass * dv_t);
    r.spin_error = norm(torque_impulse - expected) / (kRadius * kMass * norm(dv));
    volley.shots.push_back(r);
  }
  if (on_base(s)) {
    volley.work = lmp.fix_vector("surface", 2);
    volley.dissipated = lmp.fix_vector("surface", 3);
    volley.contacts_left = static_cast<int>(lmp.fix_vector("surface", 4));
  } else {
    volley.work = 0.0;
    volley.dissipated = lmp.fix_vector("surface", 0) + lmp.fix_vector("surface", 1);
    volley.contacts_left =
        static_cast<int>(lmp.fix_vector("surface", 3) + lmp.fix_vector("surface", 4));
  }
  return volley;
}

std::vector<Shot> sweep(const std::vector<double> &angles)
{
  std::vector<Shot> shots;
  for (size_t k = 0; k < angles.size(); ++k)
    shots.push_back({angles[k], std::fmod(0.618033988749895 * (k + 1), 1.0)});
  return shots;
}

const std::vector<double> kAngles{5, 15, 25, 35, 40, 45, 50, 55, 60, 65, 70, 75, 80, 85};

/* ----------------------------------------------------------------------
   Walton's model from the soft-sphere parameters (the map): e is the
   normal restitution, mu the friction coefficient, and beta0 the tangential
   restitution of a contact that sticks throughout. For Hooke with
   linear_history, beta0 is that of the tangential oscillator (mass
   q/(1+q) m, spring k_t, dashpot x_gamma_t c with c = alpha sqrt(m k_n))
   over the normal contact's duration t_c, in closed form; for Mindlin, the
   reference integration at a grazing slip (psi -> 0).
------------------------------------------------------------------------- */

double sticking_beta0(const Model &m, double reff)
{
  if (m.normal != Normal::Hooke || m.tangential != Tangential::LinearHistory)
    return ReferenceContact(m, reff).impact(kSpeed, 1e-6 * kSpeed, 20000).beta;
  const double c =
      annulus::damping_coefficient_from_restitution(annulus::NormalLaw::Hooke, m.restitution) *
      std::sqrt(kMass * m.stiffness);
  const double t_c = annulus::hooke_contact_time(m.stiffness, kMass, c / kMass);
  const double mass_t = kQ / (1.0 + kQ) * kMass;
  const double w0 = std::sqrt(m.k_t / mass_t);
  const double zeta = m.x_gamma_t * c / (2.0 * std::sqrt(m.k_t * mass_t));
  if (zeta >= 1.0) return NAN;    // overdamped: not used here
  const double wd = w0 * std::sqrt(1.0 - zeta * zeta);
  return -std::exp(-zeta * w0 * t_c) *
         (std::cos(wd * t_c) - zeta / std::sqrt(1.0 - zeta * zeta) * std::sin(wd * t_c));
}

// The inverse for Hooke with k_t = 2/7 k_n: the x_gamma_t that gives beta0.
double x_gamma_t_for(double beta0, const Model &m)
{
  double lo = 0.0, hi = 60.0;
  for (int k = 0; k < 200; ++k) {
    Model trial = m;
    trial.x_gamma_t = 0.5 * (lo + hi);
    (sticking_beta0(trial, kRadius) > beta0 ? lo : hi) = trial.x_gamma_t;
  }
  return 0.5 * (lo + hi);
}

// Soda-lime glass beads in Walton's model (Foerster, Louge, Chang and
// Allia, Phys. Fluids 6, 1108 (1994): e = 0.97, mu = 0.092, beta0 = 0.21),
// mapped onto a Hooke contact with k_t = 2/7 k_n.
Model glass_walton_hooke()
{
  Model m{"hooke_linear_history_glass",
          Normal::Hooke,
          kHookeStiffness,
          0.0,
          0.97,
          Tangential::LinearHistory,
          2.0 / 7.0 * kHookeStiffness,
          0.0,
          0.092};
  m.x_gamma_t = x_gamma_t_for(0.21, m);
  return m;
}
const Model kGlassHooke = glass_walton_hooke();

bool print_tables()
{
  return std::getenv("ANNULUS_OBLIQUE_TABLES") != nullptr;
}

/* ----------------------------------------------------------------------
   The sweep: every angle on every surface, with and without spin, against
   the integration of the same law, at dt and dt/2.
------------------------------------------------------------------------- */

struct Case {
  const Model *model;
  Surface surface;
  bool spinning;
};

// Resolution of the reference (steps per elastic contact time); a result
// counts as converged when it agrees with 4 times that within kConverged.
constexpr int kReferenceSteps = 8000;
constexpr double kConverged = 2e-4;

// Mindlin with a tangential dashpot: when the dashpot alone exceeds the
// Coulomb limit as the contact starts (x_gamma_t tan psi > mu), LAMMPS
// resets the spring to (mu |F_n| - x_gamma_t c u) / k_s, and with the Hertz
// damping c ~ d^(1/4) against the spring k_s ~ d^(1/2) that grows without
// bound as the first overlap goes to 0: the law has no limit as dt -> 0.
bool ill_posed(const Model &m, const Measured &r)
{
  return m.tangential == Tangential::Mindlin && m.x_gamma_t * r.g_t > m.mu * r.g_n;
}

// Tolerances at the recommended dt: the worst errors measured over the
// sweep (all surfaces, 14 angles, contacts starting anywhere between two
// steps), rounded up by 20-30%; at dt/2 the errors must shrink (the mean
// over the sweep: the worst depends on where each contact starts).
// Measured worst |beta - beta_ref| at dt, dt/2: Hooke linear_history
// 0.0111, 0.0058 (first order: the Coulomb limit takes LAMMPS's half-step
// normal force); Mindlin without dashpot 0.0081, 0.0050; Mindlin with a
// dashpot 0.0233, 0.0150 (slower, see ill_posed()); |e_n - e| 0.0019,
// 0.0015; energy books (dK - (W - D)) / D 1.8e-3, 3.8e-4 (second order).
double beta_tolerance(const Model &m)
{
  if (m.tangential == Tangential::LinearHistory) return 0.014;
  return m.x_gamma_t > 0.0 ? 0.03 : 0.01;
}
constexpr double kRestitutionTolerance = 0.0025;
constexpr double kEnergyTolerance = 2.5e-3;

class ObliqueImpact : public ::testing::TestWithParam<Case> {};

TEST_P(ObliqueImpact, MatchesTheContactLaw)
{
  const Case c = GetParam();
  const Model &m = *c.model;
  const double dt = recommended_timestep(m);
  const std::vector<Shot> shots = sweep(kAngles);
  const Volley coarse = fire(m, c.surface, c.spinning, shots, dt);
  const Volley fine = fire(m, c.surface, c.spinning, shots, 0.5 * dt);
  const ReferenceContact reference(m, effective_radius(c.surface));
  const double beta0 = sticking_beta0(m, effective_radius(c.surface));
  ASSERT_EQ(coarse.contacts_left, 0) << "a grain is still in contact";
  ASSERT_EQ(fine.contacts_left, 0) << "a grain is still in contact";

  double worst_e[2] = {0, 0}, worst_beta[2] = {0, 0}, mean_beta[2] = {0, 0};
  for (size_t k = 0; k < shots.size(); ++k) {
    const Measured &a = coarse.shots[k], &b = fine.shots[k];
    const Rebound r = reference.impact(a.g_n, a.g_t, kReferenceSteps);
    const Rebound r4 = reference.impact(a.g_n, a.g_t, 4 * kReferenceSteps);
    const bool converged = std::fabs(r.beta - r4.beta) < kConverged;
    const std::string where = std::string(surface_name(c.surface)) +
                              " at psi = " + std::to_string(shots[k].angle) + " deg";
    // The normal impact is the restitution's (docs/contact_models.rst).
    EXPECT_NEAR(a.e_n, m.restitution, kRestitutionTolerance) << where;
    EXPECT_NEAR(r4.e_n, m.restitution, 1e-5) << where;
    worst_e[0] = std::max(worst_e[0], std::fabs(a.e_n - m.restitution));
    worst_e[1] = std::max(worst_e[1], std::fabs(b.e_n - m.restitution));
    if (converged) {
      EXPECT_NEAR(a.beta, r4.beta, beta_tolerance(m)) << where << " (dt/2: " << b.beta << ")";
      worst_beta[0] = std::max(worst_beta[0], std::fabs(a.beta - r4.beta));
      worst_beta[1] = std::max(worst_beta[1], std::fabs(b.beta - r4.beta));
      mean_beta[0] += std::fabs(a.beta - r4.beta) / shots.size();
      mean_beta[1] += std::fabs(b.beta - r4.beta) / shots.size();
    } else {
      EXPECT_TRUE(ill_posed(m, a)) << "the reference does not converge " << where;
    }
    // The torque is that of the tangential force at the contact point: on
    // the base and along the walls' axis exactly; around a wall the normal
    // turns by the arc slid over the contact circle during the contact.
    const double turn =
        azimuthal(c.surface) ? 2.0 * kSpeed * r4.duration / contact_circle(c.surface) : 1e-12;
    EXPECT_LT(a.spin_error, turn) << where;
    if (print_tables())
      std::printf("%-30s %-18s %-6s %4.1f e %.5f %.5f beta %8.5f %8.5f ref %8.5f%s walton "
                  "%8.5f\n",
                  m.name, surface_name(c.surface), c.spinning ? "spin" : "nospin", shots[k].angle,
                  a.e_n, b.e_n, a.beta, b.beta, r4.beta, converged ? "  " : " *",
                  walton_beta(m.restitution, m.mu, beta0, a.g_n, a.g_t));
  }
  // Converging: the mean error over the sweep falls with dt (the worst
  // need not: it depends on where each contact starts between steps).
  EXPECT_LT(mean_beta[1], mean_beta[0]) << "the error does not fall with dt";
  // The energy books: the grains' kinetic energy, with rotation, changed by
  // the surface's work less its dissipation (all contacts over).
  double residual[2];
  const Volley *volleys[2] = {&coarse, &fine};
  for (int k = 0; k < 2; ++k) {
    const Volley &v = *volleys[k];
    residual[k] = (v.kinetic_after - v.kinetic_before - (v.work - v.dissipated)) / v.dissipated;
    EXPECT_GT(v.dissipated, 0.0);
  }
  EXPECT_LT(std::fabs(residual[0]), kEnergyTolerance);
  EXPECT_LT(std::fabs(residual[1]), 0.5 * std::fabs(residual[0]));
  std::printf("%-30s %-18s %-8s worst |e_n - e| %.1e %.1e, |beta - beta_ref| %.1e %.1e, "
              "energy books %.1e %.1e of D (dt, dt/2)\n",
              m.name, surface_name(c.surface), c.spinning ? "spinning" : "not", worst_e[0],
              worst_e[1], worst_beta[0], worst_beta[1], residual[0], residual[1]);
}

std::vector<Case> all_cases()
{
  std::vector<Case> cases;
  for (const Model *m : {&kHookeMatched, &kHookeSilbert, &kGlassHooke, &kHertzUndamped,
                         &kHertzMatched, &kGlassMindlin})
    for (Surface s : {Surface::StaticBase, Surface::MovingBase, Surface::InnerWall,
                      Surface::OuterWall, Surface::InnerWallAzimuthal, Surface::OuterWallAzimuthal})
      for (bool spin : {false, true}) cases.push_back({m, s, spin});
  return cases;
}

std::string camel_case(const std::string &name)
{
  std::string out;
  bool up = true;
  for (char ch : name) {
    if (ch == '_' || ch == '/') {
      up = true;
      continue;
    }
    out += up ? static_cast<char>(std::toupper(static_cast<unsigned char>(ch))) : ch;
    up = false;
  }
  return out;
}

std::string case_name(const ::testing::TestParamInfo<Case> &info)
{
  const Case &c = info.param;
  return camel_case(c.model->name) + surface_name(c.surface) +
         (c.spinning ? "Spinning" : "NotSpinning");
}

INSTANTIATE_TEST_SUITE_P(Sweep, ObliqueImpact, ::testing::ValuesIn(all_cases()), case_name);

/* ----------------------------------------------------------------------
   Walton's model: the map against the measured impacts.
------------------------------------------------------------------------- */

struct MapCase {
  const Model *model;
  double worst;    // allowed |beta - Walton| anywhere in the sweep
};

class WaltonMap : public ::testing::TestWithParam<MapCase> {};

struct WaltonFit {
  double e, mu, beta0, psi_c;    // fitted to the measured impacts
  double worst, worst_angle;     // largest |beta - Walton(map)|
};

// On the static base at the recommended dt, psi from 2 to 86 degrees: the
// Walton parameters fitted to the measured impacts (e the mean, beta0 the
// mean beta below a third of the map's transition angle, mu from the
// sliding impacts whose map beta is below -0.3, which slide throughout),
// and the largest departure of the measured beta from the map's curve.
WaltonFit fit_walton(const Model &m, double beta0_map)
{
  const double psi_map =
      std::atan(m.mu * (1.0 + m.restitution) * (1.0 + 1.0 / kQ) / (1.0 + beta0_map)) * 180.0 / kPi;
  std::vector<double> angles;
  for (double psi = 2.0; psi < 88.0; psi += 2.0) angles.push_back(psi);
  const std::vector<Shot> shots = sweep(angles);
  const Volley v = fire(m, Surface::StaticBase, false, shots, recommended_timestep(m));
  double e_sum = 0.0, beta0_sum = 0.0, mu_sum = 0.0;
  int n_stick = 0, n_slide = 0;
  WaltonFit fit{0, 0, 0, 0, 0, 0};
  for (size_t k = 0; k < shots.size(); ++k) {
    const Measured &r = v.shots[k];
    e_sum += r.e_n;
    const double walton = walton_beta(m.restitution, m.mu, beta0_map, r.g_n, r.g_t);
    if (shots[k].angle < psi_map / 3.0) {
      beta0_sum += r.beta;
      ++n_stick;
    }
    if (walton < -0.3) {
      mu_sum += (1.0 + r.beta) * r.g_t / (r.g_n * (1.0 + r.e_n) * (1.0 + 1.0 / kQ));
      ++n_slide;
    }
    if (std::fabs(r.beta - walton) > fit.worst) {
      fit.worst = std::fabs(r.beta - walton);
      fit.worst_angle = shots[k].angle;
    }
    if (print_tables())
      std::printf("%-30s %4.1f beta %8.5f walton %8.5f\n", m.name, shots[k].angle, r.beta, walton);
  }
  EXPECT_GT(n_stick, 0);
  EXPECT_GT(n_slide, 2);
  fit.e = e_sum / shots.size();
  fit.beta0 = beta0_sum / std::max(n_stick, 1);
  fit.mu = mu_sum / std::max(n_slide, 1);
  fit.psi_c =
      std::atan(fit.mu * (1.0 + fit.e) * (1.0 + 1.0 / kQ) / (1.0 + fit.beta0)) * 180.0 / kPi;
  std::printf("%-30s k_t/k_n %.4f x_gamma_t %.4f mu %.3f: map e %.4f mu %.4f beta0 %.4f "
              "psi_c %.2f | fitted e %.4f mu %.4f beta0 %.4f psi_c %.2f | worst |beta - "
              "walton| %.4f at %.0f deg\n",
              m.name, m.k_t < 0 ? NAN : m.k_t / m.stiffness, m.x_gamma_t, m.mu, m.restitution, m.mu,
              beta0_map, psi_map, fit.e, fit.mu, fit.beta0, fit.psi_c, fit.worst, fit.worst_angle);
  return fit;
}

TEST_P(WaltonMap, FittedParametersMatchTheMap)
{
  const Model &m = *GetParam().model;
  const double beta0_map = sticking_beta0(m, kRadius);
  const double psi_map =
      std::atan(m.mu * (1.0 + m.restitution) * (1.0 + 1.0 / kQ) / (1.0 + beta0_map)) * 180.0 / kPi;
  const WaltonFit fit = fit_walton(m, beta0_map);
  // e to the restitution error at this dt; mu to the first-order error of
  // LAMMPS's Coulomb limit (it takes the half-step normal force) and to the
  // |F_n| it takes where the damped force is attractive (+0.17% at e =
  // 0.91); beta0 and the transition angle to the sweep's errors.
  EXPECT_NEAR(fit.e, m.restitution, 0.001);
  EXPECT_NEAR(fit.mu / m.mu, 1.0, 0.01);
  EXPECT_NEAR(fit.beta0, beta0_map, 0.01);
  EXPECT_NEAR(fit.psi_c, psi_map, 1.0);
  // Walton's curve itself: exact for the matched settings (timestep error
  // only), otherwise off near the transition, where the contact slips over
  // part of its duration.
  EXPECT_LT(fit.worst, GetParam().worst) << "at " << fit.worst_angle << " deg";
}

std::string map_case_name(const ::testing::TestParamInfo<MapCase> &info)
{
  return camel_case(info.param.model->name);
}

// Measured worst departures: 0.0093 (matched, Silbert), 0.0098 (Hertz
// matched), 0.045 (Hertz undamped, at the transition).
INSTANTIATE_TEST_SUITE_P(LinearHistory, WaltonMap,
                         ::testing::Values(MapCase{&kHookeMatched, 0.015},
                                           MapCase{&kHookeSilbert, 0.015}),
                         map_case_name);
INSTANTIATE_TEST_SUITE_P(Mindlin, WaltonMap,
                         ::testing::Values(MapCase{&kHertzUndamped, 0.06},
                                           MapCase{&kHertzMatched, 0.015}),
                         map_case_name);

// Glass in Walton's model (e = 0.97, mu = 0.092, beta0 = 0.21) asks for a
// tangential dashpot (x_gamma_t = 16.3 with k_t = 2/7 k_n) that alone
// exceeds the Coulomb limit as nearly every impact starts (x_gamma_t tan psi
// > mu from psi = 0.3 deg): the contact slips first, and the sticking
// plateau falls well below the map's beta0, as the reference integration
// of the same law says (the sweep checks the values); the sliding branch
// keeps Walton's.
TEST(WaltonMapLimits, StickingBelowTheFrictionLimitIsOutOfReachForGlass)
{
  const Model &m = kGlassHooke;
  EXPECT_NEAR(m.x_gamma_t, 16.35, 0.01);
  const double beta0_map = sticking_beta0(m, kRadius);
  EXPECT_NEAR(beta0_map, 0.21, 1e-9);
  const WaltonFit fit = fit_walton(m, beta0_map);
  const ReferenceContact reference(m, kRadius);
  const double psi = 6.0 * kPi / 180.0;
  const double plateau =
      reference.impact(kSpeed * std::cos(psi), kSpeed * std::sin(psi), 32000).beta;
  EXPECT_LT(plateau, beta0_map - 0.08);
  EXPECT_NEAR(fit.beta0, plateau, 0.02);
  EXPECT_NEAR(fit.e, m.restitution, 0.001);
  EXPECT_NEAR(fit.mu / m.mu, 1.0, 0.01);
}

/* ----------------------------------------------------------------------
   A moving base is a Galilean change of frame.
------------------------------------------------------------------------- */

TEST(ObliqueImpactFrames, MovingBaseGivesTheStaticBasesRebound)
{
  const std::vector<Shot> shots = sweep(kAngles);
  const double dt = recommended_timestep(kHookeMatched);
  const Volley still = fire(kHookeMatched, Surface::StaticBase, true, shots, dt);
  const Volley moving = fire(kHookeMatched, Surface::MovingBase, true, shots, dt);
  for (size_t k = 0; k < shots.size(); ++k) {
    EXPECT_NEAR(moving.shots[k].e_n, still.shots[k].e_n, 1e-9) << shots[k].angle;
    EXPECT_NEAR(moving.shots[k].beta, still.shots[k].beta, 1e-9) << shots[k].angle;
  }
  EXPECT_GT(moving.work, 0.0);
  EXPECT_EQ(still.work, 0.0);
}

}    // namespace

/* ----------------------------------------------------------------------
   Rolling on the vibrating base, and the energy books over many contacts.
   With gravity: granular_box defines fix gravity (ID gravity) first.
------------------------------------------------------------------------- */

namespace {

constexpr double kGravity = 9.81;
// A sine drive the grain follows without leaving the base: 0.1 mm at 40 Hz
// (peak acceleration 0.64 g).
constexpr double kDriveAmplitude = 1.0e-4, kDriveFrequency = 40.0;

struct Roll {
  double v, w;    // centre speed along x, spin about y
  double energy_change, work, dissipated;
  double audit_residual;    // fix annulus/base's energy check
};

// One grain resting on the base at x, moving at v0 along x with spin w0
// about y (rolling without slip: v = a w), for `steps` steps.
Roll roll(const std::string &model, bool vibrating, double v0, double w0, long steps, double dt)
{
  LammpsSession lmp;
  lmp.run(annulus_test::granular_box(0.1, -0.01, 0.05, kHookeStiffness, 0.91, dt));
  const double rest = kRadius - kMass * kGravity / kHookeStiffness;
  const double base_speed = vibrating ? 2.0 * kPi * kDriveFrequency * kDriveAmplitude : 0.0;
  lmp.run(format("create_atoms 1 single -0.05 0 %.17g units box\n"
                 "set atom 1 diameter %.17g mass %.17g vx %.17g vy 0 vz %.17g omega 0 %.17g 0\n",
                 rest, kDiameter, kMass, v0, base_speed, w0));
  lmp.run("fix base all annulus/base granular " + model +
          (vibrating ? format(" drive sine %.17g %.17g", kDriveAmplitude, kDriveFrequency)
                     : std::string(" drive sawtooth 0 1")) +
          " energy_check 100\n"
          "compute ke all ke\ncompute rot all erotate/sphere\n"
          "variable energy equal c_ke+c_rot+f_gravity+f_base[7]\n"
          "run 0");
  const double before = lmp.equal("v_energy");
  lmp.run(format("run %ld", steps));
  Roll r;
  const std::vector<double> v = lmp.gather("v", 3), w = lmp.gather("omega", 3);
  r.v = v[0];
  r.w = w[1];
  r.energy_change = lmp.equal("v_energy") - before;
  r.work = lmp.fix_vector("base", 2);
  r.dissipated = lmp.fix_vector("base", 3);
  r.audit_residual = lmp.fix_vector("base", 7);
  EXPECT_EQ(lmp.fix_vector("base", 4), 1.0) << "the grain left the base";
  return r;
}

// A grain sliding without spin, or sliding against a backspin, comes to
// roll without slip, v = a w, at the speed angular momentum about the
// contact point fixes: v = (v0 + q a w0) / (1 + q) (the normal force and
// gravity have no moment about it, the vibration included; the tangential
// spring's residual force decays with its dashpot).
TEST(Rolling, OnTheVibratingBaseReachesRollingWithoutSlip)
{
  const double dt = recommended_timestep(kHookeMatched);
  const double v0 = 0.2;
  for (double w0 : {0.0, -0.1 / kRadius, 0.3 / kRadius}) {
    // Sliding lasts |v0 - a w0| / (3.5 mu g) = 19 to 39 ms; run 100 ms.
    const Roll r = roll(model_words(kHookeMatched), true, v0, w0, 20000, dt);
    const double expected = (v0 + kQ * kRadius * w0) / (1.0 + kQ);
    EXPECT_NEAR(r.v, expected, 1e-3 * v0) << "w0 = " << w0;
    EXPECT_NEAR(r.v - kRadius * r.w, 0.0, 1e-3 * v0) << "w0 = " << w0;
    // Energy: the sliding dissipated the kinetic energy difference.
    EXPECT_GT(r.dissipated, 0.0);
    const double books = r.energy_change - (r.work - r.dissipated);
    EXPECT_LT(std::fabs(books), 2e-3 * r.dissipated)
        << "change " << r.energy_change << " work " << r.work << " dissipated " << r.dissipated;
    EXPECT_LT(std::fabs(r.audit_residual), 2e-3 * r.dissipated);
    std::printf("rolling from v0 = %.2f, a w0 = %.2f m/s: v = %.6f (expected %.6f), slip %.1e, "
                "books %.1e of D, audit residual %.1e of D\n",
                v0, kRadius * w0, r.v, expected, r.v - kRadius * r.w, books / r.dissipated,
                r.audit_residual / r.dissipated);
  }
}

// Rolling resistance (rolling sds, LAMMPS's spring-dashpot-slider on the
// rolling displacement, torque R_eff n x F_r with |F_r| <= mu_r |F_n|): a
// grain rolling steadily decelerates at mu_r g R_eff / (a (1 + q)) = mu_r
// g / 1.4 on the base, also on the vibrating base (the mean normal force is
// m g over whole periods), without slipping.
TEST(Rolling, RollingResistanceDeceleratesAtMuRollGOverOnePointFour)
{
  const double dt = recommended_timestep(kHookeMatched);
  const double mu_roll = 0.05, v0 = 0.2;
  const std::string model =
      model_words(kHookeMatched) + format(" rolling sds %.17g 0 %.17g", kHookeStiffness, mu_roll);
  // Two drive periods, 50 ms.
  const long steps = std::lround(2.0 / kDriveFrequency / dt);
  for (bool vibrating : {false, true}) {
    const Roll r = roll(model, vibrating, v0, v0 / kRadius, steps, dt);
    const double expected = v0 - mu_roll * kGravity / (1.0 + kQ) * steps * dt;
    EXPECT_NEAR((v0 - r.v) / (v0 - expected), 1.0, 0.01) << (vibrating ? "vibrating" : "static");
    EXPECT_NEAR(r.v - kRadius * r.w, 0.0, 1e-3 * v0);
    const double books = r.energy_change - (r.work - r.dissipated);
    EXPECT_LT(std::fabs(books), 2e-3 * r.dissipated);
    std::printf("rolling resistance mu_roll %.2f, %s base: dv = %.6f m/s (expected %.6f), slip "
                "%.1e, books %.1e of D\n",
                mu_roll, vibrating ? "vibrating" : "static", v0 - r.v, v0 - expected,
                r.v - kRadius * r.w, books / r.dissipated);
  }
}

// The energy books with rotation over many contacts: one spinning grain
// thrown into the annulus of the monolayer, driven by a sine of the
// sawtooth's peak speed (0.224 m/s at 50 Hz; the sawtooth's velocity jumps
// at its turning points, where the base's work dt F . v_base misses the
// jump within the step: 4.5e-6 J for a contact over one at t_c/28),
// frictional base and walls, 0.3 s: the change of its translational,
// rotational, gravitational and elastic energy against the base's work less
// the dissipation of every surface, and fix annulus/base's own energy check.
TEST(EnergyBooks, ClosedWithRotationOverManyContacts)
{
  const std::string model = model_words(kHookeMatched);
  double books[2], scale[2];
  for (int half = 0; half < 2; ++half) {
    const double dt = recommended_timestep(kHookeMatched) / (1 + half);
    LammpsSession lmp;
    lmp.run(annulus_test::granular_box(0.08, -0.01, 0.3, kHookeStiffness, 0.91, dt));
    lmp.run(format("create_atoms 1 single 0.05 0 0.01 units box\n"
                   "set atom 1 diameter %.17g mass %.17g vx -0.6 vy 0.1 vz 0.3 "
                   "omega 150 -200 80\n",
                   kDiameter, kMass));
    lmp.run("fix base all annulus/base granular " + model + " drive sine 7.13e-4 50\n" +
            "fix walls all annulus/wall granular " + model +
            " inner 0.0175 outer 0.0725 restitution/inner 0.79 restitution/outer 0.79\n"
            "compute ke all ke\ncompute rot all erotate/sphere\n"
            "variable energy equal c_ke+c_rot+f_gravity+f_base[7]+f_walls[8]\n"
            "run 0");
    const double before = lmp.equal("v_energy");
    lmp.run(format("run %ld", std::lround(0.3 / dt)));
    const double change = lmp.equal("v_energy") - before;
    const double work = lmp.fix_vector("base", 2);
    const double dissipated[3] = {lmp.fix_vector("base", 3), lmp.fix_vector("walls", 0),
                                  lmp.fix_vector("walls", 1)};
    for (double d : dissipated) EXPECT_GT(d, 0.0) << "a surface saw no contact";
    const double total = dissipated[0] + dissipated[1] + dissipated[2];
    books[half] = change - (work - total);
    scale[half] = work + total;
    EXPECT_LT(std::fabs(lmp.fix_vector("base", 7) - books[half]), 1e-3 * scale[half])
        << "the energy check of fix annulus/base keeps other books";
    std::printf("energy books, one spinning grain, 0.3 s at dt = %.3g: work %.4g J, dissipated "
                "%.4g (base) %.4g (inner) %.4g (outer), change %.4g, books %.2e of W + D\n",
                dt, work, dissipated[0], dissipated[1], dissipated[2], change,
                books[half] / scale[half]);
  }
  EXPECT_LT(std::fabs(books[0]), 3e-3 * scale[0]);
  EXPECT_LT(std::fabs(books[1]), 3e-3 * scale[1]);
}

}    // namespace
