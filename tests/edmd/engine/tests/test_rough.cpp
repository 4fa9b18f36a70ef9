// Rough hard spheres (docs/physics.rst section 8): Walton's collision rule in
// single collisions, exact to rounding, and homogeneous cooling against the
// kinetic theory of rough spheres.
#include "engine_test_support.h"
#include "small_vectors.h"

#include <gtest/gtest.h>

#include <array>

namespace annulus::edmd::testing {
namespace {

  using namespace annulus::test_vectors;

  Vec position(const ParticleState &s)
  {
    return {s.x, s.y, s.z};
  }
  Vec velocity(const ParticleState &s)
  {
    return {s.vx, s.vy, s.vz};
  }
  Vec spin(const ParticleState &s)
  {
    return {s.wx, s.wy, s.wz};
  }
  Vec tangential(const Vec &g, const Vec &n)
  {
    return g - dot(g, n) * n;
  }

  // Walton's tangential restitution for a normal velocity change dv_n of
  // grain i and a contact-point speed |g_t|: sticking below the Coulomb limit.
  // share = q / (1 + q) at a boundary, half of it between two grains.
  double walton_beta(const Roughness &r, double dv_n, double gt, double share)
  {
    return std::min(r.tangential_restitution, -1.0 + r.friction * dv_n / (share * gt));
  }

  // Runs one event at a time until the tally `kind` has `count` collisions.
  void run_until_collisions(Engine &engine, const ContactTally &kind, std::uint64_t count)
  {
    for (int k = 0; k < 100000 && kind.collisions < count; ++k) engine.run_until(kInf, 1);
    ASSERT_EQ(kind.collisions, count);
  }

  struct PairCase {
    const char *name;
    Roughness roughness;
    double tangential_speed;    // of grain b across the line of centres
    bool sliding;
  };

  class RoughPair : public ::testing::TestWithParam<PairCase> {};

  // Two spinning grains meet obliquely in a periodic box: the normal
  // relative velocity is reversed by e, the tangential one of the contact
  // points by Walton's beta; momentum, angular momentum (orbital and spin)
  // are conserved and the lost energy is what the tallies report.
  TEST_P(RoughPair, WaltonRuleConservesMomentaAndAccountsEnergy)
  {
    const PairCase &pc = GetParam();
    EngineConfig c = elastic_box();
    c.box[0] = c.box[1] = c.box[2] = 10.0;    // no wrap before the collision
    c.e_grain = 0.8;
    c.rough_grain = pc.roughness;
    std::vector<ParticleState> start(2);
    start[0] = ParticleState{2.0, 3.0, 3.0, 1.0, 0.1, -0.2};
    start[1] = ParticleState{3.1, 3.4, 2.9, -0.5, pc.tangential_speed, 0.3};
    start[0].wx = 0.7, start[0].wy = -1.3, start[0].wz = 2.1;
    start[1].wx = -0.4, start[1].wy = 0.9, start[1].wz = -3.0;
    Engine engine(c, start);
    const double e0 = engine.kinetic_energy();
    run_until_collisions(engine, engine.tallies().grain, 1);
    const std::vector<ParticleState> after = engine.state_now();
    const double h = 0.5, q = c.inertia;
    const Vec n = (1.0 / norm(position(after[1]) - position(after[0]))) *
                  (position(after[1]) - position(after[0]));
    auto contact_velocity = [&](const std::vector<ParticleState> &s) {
      return velocity(s[0]) - velocity(s[1]) + h * cross(spin(s[0]) + spin(s[1]), n);
    };
    const Vec g0 = contact_velocity(start), g1 = contact_velocity(after);
    const Vec gt0 = tangential(g0, n), gt1 = tangential(g1, n);
    const double dv_n = 0.5 * (1.0 + c.e_grain) * dot(g0, n);
    const double beta = walton_beta(pc.roughness, dv_n, norm(gt0), 0.5 * q / (1.0 + q));
    EXPECT_NEAR(dot(g1, n), -c.e_grain * dot(g0, n), 1e-12);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(gt1[k], -beta * gt0[k], 1e-12) << "axis " << k;
    EXPECT_EQ(engine.tallies().grain.sliding, pc.sliding ? 1u : 0u);
    EXPECT_EQ(engine.tallies().grain.rough, 1u);

    const Vec p0 = velocity(start[0]) + velocity(start[1]),
              p1 = velocity(after[0]) + velocity(after[1]);
    auto angular = [&](const std::vector<ParticleState> &s) {
      return cross(position(s[0]), velocity(s[0])) + cross(position(s[1]), velocity(s[1])) +
             (q * h * h) * (spin(s[0]) + spin(s[1]));
    };
    const Vec l0 = angular(start), l1 = angular(after);
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(p1[k], p0[k], 1e-13);
      EXPECT_NEAR(l1[k], l0[k], 1e-12);
    }
    // Energy: the normal and the tangential losses, each in closed form.
    const double normal_loss = 0.25 * (1.0 - c.e_grain * c.e_grain) * dot(g0, n) * dot(g0, n);
    const double tangential_loss =
        0.5 * (0.5 * q / (1.0 + q)) * (1.0 - beta * beta) * dot(gt0, gt0);
    const ContactTally &t = engine.tallies().grain;
    EXPECT_NEAR(t.tangential_dissipated, tangential_loss, 1e-13);
    EXPECT_NEAR(t.dissipated, normal_loss + tangential_loss, 1e-13);
    EXPECT_NEAR(e0 - engine.kinetic_energy(), t.dissipated, 1e-13);
    EXPECT_LT(std::fabs(engine.energy_residual()), 1e-14);
  }

  INSTANTIATE_TEST_SUITE_P(
      Regimes, RoughPair,
      ::testing::Values(PairCase{"sticking", {1.0, 0.4}, 0.2, false},
                        PairCase{"sticking_reversed", {5.0, -0.6}, 0.2, false},
                        PairCase{"sliding", {0.1, 0.4}, -2.5, true},
                        PairCase{"perfectly_rough_elastic", {1e9, 1.0}, -1.0, false}),
      [](const auto &info) { return std::string(info.param.name); });

  // A perfectly rough, elastic pair loses nothing: beta = 1 and e = 1
  // conserve the energy, which moves between translation and rotation.
  TEST(RoughPair, PerfectlyRoughElasticConservesEnergy)
  {
    EngineConfig c = elastic_box();
    c.box[0] = c.box[1] = c.box[2] = 6.0;
    c.rough_grain = {1e9, 1.0};
    std::vector<ParticleState> start(2);
    start[0] = ParticleState{2.0, 3.0, 3.0, 1.0, 0.0, 0.0};
    start[1] = ParticleState{3.5, 3.5, 3.0, 0.0, 0.0, 0.0};
    Engine engine(c, start);
    const double e0 = engine.kinetic_energy();
    run_until_collisions(engine, engine.tallies().grain, 1);
    EXPECT_GT(engine.rotational_energy(), 0.01 * e0);
    EXPECT_NEAR(engine.kinetic_energy(), e0, 1e-15);
    EXPECT_NEAR(engine.tallies().grain.dissipated, 0.0, 1e-15);
  }

  enum class Surface { StaticBase, MovingBase, Inner, Outer };

  struct BoundaryCase {
    const char *name;
    Surface surface;
    Roughness roughness;
    double tangential_speed;    // m/s along the surface, before the impact
    bool sliding;
  };

  class RoughBoundary : public ::testing::TestWithParam<BoundaryCase> {};

  // A spinning grain hits the base (static or driven) or a wall obliquely,
  // without gravity so that its flight is straight: the normal velocity
  // relative to the surface is reversed by e, the contact point's tangential
  // one by Walton's beta, and the angular momentum about the contact point
  // is conserved (I dw = -h n x m dv).
  TEST_P(RoughBoundary, WaltonRuleAboutTheContactPoint)
  {
    const BoundaryCase &bc = GetParam();
    const bool base = bc.surface == Surface::StaticBase || bc.surface == Surface::MovingBase;
    EngineConfig c = annulus::edmd::reference_annulus(
        bc.surface == Surface::MovingBase ? 0.302 * kSigma : 0.0, 0.6, 0.7);
    c.gravity = 0.0;
    c.e_base = 0.85;
    c.tc = 0.0;
    Roughness &r = bc.surface == Surface::Inner   ? c.rough_inner
                   : bc.surface == Surface::Outer ? c.rough_outer
                                                  : c.rough_base;
    r = bc.roughness;
    const double h = 0.5 * kSigma, q = c.inertia;
    ParticleState s{};
    if (base) {
      s = ParticleState{0.01, 0.04, c.base_top() + h + 0.3 * kSigma, bc.tangential_speed,
                        0.05, -0.3};
    } else {
      const double gap = 0.05 * kSigma;
      const bool inner = bc.surface == Surface::Inner;
      const double x =
          inner ? c.geometry.inner_radius() + h + gap : c.geometry.outer_radius() - h - gap;
      s = ParticleState{x, 0.0, 0.03, inner ? -0.3 : 0.3, bc.tangential_speed, 0.02};
    }
    s.wx = 10.0, s.wy = -20.0, s.wz = 5.0;
    Engine engine(c, {s});
    const ContactTally &tally = bc.surface == Surface::Inner   ? engine.tallies().inner
                                : bc.surface == Surface::Outer ? engine.tallies().outer
                                                               : engine.tallies().base;
    run_until_collisions(engine, tally, 1);
    const ParticleState a = engine.state_of(0);
    const double rho = std::hypot(a.x, a.y);
    const Vec n = base                           ? Vec{0.0, 0.0, 1.0}
                  : bc.surface == Surface::Inner ? Vec{a.x / rho, a.y / rho, 0.0}
                                                 : Vec{-a.x / rho, -a.y / rho, 0.0};
    const double surface_speed = base ? c.drive.velocity(engine.time()) : 0.0;
    const double e = base ? c.e_base : bc.surface == Surface::Inner ? c.e_inner : c.e_outer;
    auto contact_velocity = [&](const ParticleState &p) {
      return velocity(p) - surface_speed * n - h * cross(spin(p), n);
    };
    const Vec g0 = contact_velocity(s), g1 = contact_velocity(a);
    const double u = dot(g0, n);
    ASSERT_LT(u, 0.0);
    EXPECT_NEAR(dot(g1, n), -e * u, 1e-13);
    const Vec gt0 = tangential(g0, n), gt1 = tangential(g1, n);
    const double beta = walton_beta(bc.roughness, -(1.0 + e) * u, norm(gt0), q / (1.0 + q));
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(gt1[k], -beta * gt0[k], 1e-13) << "axis " << k;
    EXPECT_EQ(tally.sliding, bc.sliding ? 1u : 0u);
    const Vec dv = velocity(a) - velocity(s), dw = spin(a) - spin(s);
    const Vec moment = -h * cross(n, dv);    // per unit mass
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(q * h * h * dw[k], moment[k], 1e-16) << "axis " << k;
    const double tangential_loss =
        0.5 * kMass * (q / (1.0 + q)) * (1.0 - beta * beta) * dot(gt0, gt0);
    EXPECT_NEAR(tally.tangential_dissipated / tangential_loss, 1.0, 1e-12);
    EXPECT_LT(std::fabs(engine.energy_residual()), 1e-13);
  }

  INSTANTIATE_TEST_SUITE_P(
      Surfaces, RoughBoundary,
      ::testing::Values(
          BoundaryCase{"static_base_sticking", Surface::StaticBase, {0.5, 0.3}, 0.1, false},
          BoundaryCase{"static_base_sliding", Surface::StaticBase, {0.1, 0.3}, 1.0, true},
          BoundaryCase{"moving_base_sticking", Surface::MovingBase, {0.5, 0.3}, 0.1, false},
          BoundaryCase{"moving_base_sliding", Surface::MovingBase, {0.1, 0.3}, 1.0, true},
          BoundaryCase{"inner_sticking", Surface::Inner, {0.5, -0.2}, 0.1, false},
          BoundaryCase{"inner_sliding", Surface::Inner, {0.1, 0.5}, 1.0, true},
          BoundaryCase{"outer_sticking", Surface::Outer, {0.5, 0.2}, 0.1, false},
          BoundaryCase{"outer_sliding", Surface::Outer, {0.1, 0.5}, 1.0, true}),
      [](const auto &info) { return std::string(info.param.name); });

  // Homogeneous cooling of rough spheres with constant tangential
  // restitution (mu so large that no collision slides). Kinetic theory
  // (Huthmann & Zippelius 1997; Luding et al. 1998), per collision per grain C:
  //   dT_tr/dC = -(4/3) (A T_tr - B T_rot),  dT_rot/dC = (4/3) (B T_tr - C T_rot)
  // with eta = q (1 + beta) / (2 (1 + q)), A = (1 - e^2)/4 + eta (1 - eta),
  // B = eta^2 / q, C = (eta / q) (1 - eta / q); the ratio R = T_rot / T_tr
  // tends to the positive root of B R^2 + (C - A) R - B = 0 from any start.
  // (The smooth limit, eta = 0, is Haff's T ~ exp(-(1 - e^2) C / 3).)
  struct CoolingTheory {
    double a, b, c;
    CoolingTheory(double e, double beta, double q)
    {
      const double eta = q * (1.0 + beta) / (2.0 * (1.0 + q));
      a = 0.25 * (1.0 - e * e) + eta * (1.0 - eta);
      b = eta * eta / q;
      c = eta / q * (1.0 - eta / q);
    }
    double ratio() const
    {
      return ((a - c) + std::sqrt((a - c) * (a - c) + 4.0 * b * b)) / (2.0 * b);
    }
    // (T_tr, T_rot) after `collisions` more collisions per grain (RK4).
    std::array<double, 2> evolve(std::array<double, 2> t, double collisions) const
    {
      auto rate = [&](const std::array<double, 2> &x) {
        return std::array<double, 2>{-(4.0 / 3.0) * (a * x[0] - b * x[1]),
                                     (4.0 / 3.0) * (b * x[0] - c * x[1])};
      };
      const int steps = 1000;
      const double h = collisions / steps;
      for (int k = 0; k < steps; ++k) {
        const auto k1 = rate(t);
        const auto k2 = rate({t[0] + 0.5 * h * k1[0], t[1] + 0.5 * h * k1[1]});
        const auto k3 = rate({t[0] + 0.5 * h * k2[0], t[1] + 0.5 * h * k2[1]});
        const auto k4 = rate({t[0] + h * k3[0], t[1] + h * k3[1]});
        for (int i = 0; i < 2; ++i) t[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
      }
      return t;
    }
  };

  struct CoolingState {
    double collisions_per_grain;
    std::array<double, 2> temperatures;    // translational, rotational
  };

  CoolingState cooling_state(const Engine &engine)
  {
    const double n = static_cast<double>(engine.size());
    const double rot = engine.rotational_energy();
    return {2.0 * engine.tallies().grain.collisions / n,
            {2.0 * (engine.kinetic_energy() - rot) / (3.0 * n), 2.0 * rot / (3.0 * n)}};
  }

  // Tolerances: the theory assumes molecular chaos, Gaussian velocities
  // and spins uncorrelated with the velocities. Over seeds 11-14 the mean
  // of R / R_theory (from 20 collisions per grain on) came out 0.998-1.001
  // (e 0.98, beta 0.9), 0.979-0.983 (beta -0.8), 0.959-0.980 (beta 0,
  // spins started at twice T_tr) and 0.976-0.983 (e 0.9, beta 0.5): a
  // systematic shortfall of up to 4% beyond a scatter of ~0.5%, largest at
  // intermediate roughness, where translation and rotation correlate most.
  // The worst single point of T_tr / T_theory was 2.4%, 2.6%, 7.3% and 5.8%.
  struct CoolingCase {
    double e, beta, spin_temperature;    // initial T_rot / T_tr
    double ratio_tolerance, temperature_tolerance;
  };

  class RoughCooling : public ::testing::TestWithParam<CoolingCase> {};

  // 4000 grains at phi = 0.05 (molecular chaos holds best in a dilute
  // gas), from spins at rest or hotter than the translation: at eight points
  // up to 80 collisions per grain, T_rot / T_tr and T_tr against the theory
  // integrated from the same start.
  TEST_P(RoughCooling, TemperaturesFollowKineticTheory)
  {
    const CoolingCase cc = GetParam();
    const double phi = 0.05;
    EngineConfig c = elastic_box();
    c.e_grain = cc.e;
    c.rough_grain = {1e9, cc.beta};
    std::vector<ParticleState> start = fcc_in_box(c, 10, 6.0 * phi / 3.14159265358979, 1.0, 11);
    // Spins of temperature spin_temperature: I <w_x^2> = T_rot, from the
    // velocities of other grains (Gaussian, zero mean), so no new generator.
    const double scale = std::sqrt(cc.spin_temperature / (c.inertia * 0.25));
    for (std::size_t i = 0; i < start.size(); ++i) {
      const ParticleState &o = start[(i + 7) % start.size()];
      start[i].wx = scale * o.vy, start[i].wy = scale * o.vz, start[i].wz = scale * o.vx;
    }
    Engine engine(c, start);
    const CoolingTheory theory(cc.e, cc.beta, c.inertia);
    const CoolingState first = cooling_state(engine);
    double worst_ratio = 0.0, worst_temperature = 0.0, sum = 0.0;
    int late = 0;
    for (int k = 1; k <= 8; ++k) {
      while (cooling_state(engine).collisions_per_grain < 10.0 * k) engine.run_until(kInf, 20000);
      const CoolingState now = cooling_state(engine);
      const auto expected =
          theory.evolve(first.temperatures, now.collisions_per_grain - first.collisions_per_grain);
      const double ratio =
          (now.temperatures[1] / now.temperatures[0]) / (expected[1] / expected[0]);
      const double temperature = now.temperatures[0] / expected[0];
      worst_ratio = std::max(worst_ratio, std::fabs(ratio - 1.0));
      worst_temperature = std::max(worst_temperature, std::fabs(temperature - 1.0));
      if (k >= 2) sum += ratio, ++late;
    }
    EXPECT_NEAR(sum / late, 1.0, cc.ratio_tolerance) << "T_rot / T_tr against the theory";
    EXPECT_LT(worst_temperature, cc.temperature_tolerance) << "T_tr against the theory";
    EXPECT_LT(worst_ratio, cc.ratio_tolerance + 0.04) << "T_rot / T_tr at one point (noise ~1.6%)";
    EXPECT_EQ(engine.tallies().grain.sliding, 0u);
  }

  INSTANTIATE_TEST_SUITE_P(Coefficients, RoughCooling,
                           ::testing::Values(CoolingCase{0.98, 0.9, 0.0, 0.02, 0.05},
                                             CoolingCase{0.98, -0.8, 0.0, 0.03, 0.05},
                                             CoolingCase{0.98, 0.0, 2.0, 0.06, 0.10},
                                             CoolingCase{0.9, 0.5, 0.0, 0.04, 0.08}));
}    // namespace
}    // namespace annulus::edmd::testing
