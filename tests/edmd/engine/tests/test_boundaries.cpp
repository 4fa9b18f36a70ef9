// Single contacts with each boundary, the TC model on a resting grain, and
// the rejection of invalid input.
#include "engine_test_support.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace annulus::edmd::testing {
namespace {

  ParticleState grain(double x, double y, double z, double vx, double vy, double vz)
  {
    ParticleState p;
    p.x = x;
    p.y = y;
    p.z = z;
    p.vx = vx;
    p.vy = vy;
    p.vz = vz;
    return p;
  }

  // Steps one event at a time until `count` of the tally reaches 1.
  template <class Count> void run_to_first(Engine &engine, Count count)
  {
    for (int k = 0; k < 100000 && count(engine.tallies()) == 0; ++k) engine.run_until(kInf, 1);
    ASSERT_EQ(count(engine.tallies()), 1u);
  }

  class BoundaryRestitution : public ::testing::TestWithParam<double> {};

  // Normal incidence on the static base: the rebound speed is e times the
  // impact speed (from the free fall: v = v0 - g t at the impact time).
  TEST_P(BoundaryRestitution, Base)
  {
    const double e = GetParam();
    EngineConfig c = reference_annulus(1.0, 1.0);
    c.drive = BaseDrive(DriveShape::Sawtooth, 0.0, 50.0);
    c.e_base = e;
    c.tc = 0.0;
    const double v0 = -0.3;
    Engine engine(c, {grain(9 * kSigma, 0.0, 2.0 * kSigma, 0.0, 0.0, v0)});
    run_to_first(engine, [](const Tallies &t) { return t.base.collisions; });
    const double before = v0 - kGravity * engine.time();
    const double after = engine.state_now()[0].vz;
    EXPECT_NEAR(after / -before, e, 1e-13 * e);
    EXPECT_NEAR(engine.state_now()[0].z, 0.5 * kSigma, 1e-15);
  }

  // On the rising sawtooth the rebound is e times the impact speed relative
  // to the base, whose velocity is that of the drive at the impact instant.
  TEST_P(BoundaryRestitution, MovingBase)
  {
    const double e = GetParam();
    EngineConfig c = reference_annulus(1.0, 1.0);
    c.e_base = e;
    c.tc = 0.0;
    const double v0 = -0.3;
    Engine engine(c, {grain(9 * kSigma, 0.0, 2.0 * kSigma, 0.0, 0.0, v0)});
    run_to_first(engine, [](const Tallies &t) { return t.base.collisions; });
    const double vb = c.drive.velocity(engine.time());
    const double before = v0 - kGravity * engine.time();
    const double after = engine.state_now()[0].vz;
    EXPECT_NEAR((after - vb) / (vb - before), e, 1e-12 * e);
    EXPECT_NEAR(engine.state_now()[0].z, c.drive.position(engine.time()) + 0.5 * kSigma, 1e-15);
  }

  // Radial motion onto the convex inner and the concave outer wall, and
  // vertical motion onto the lid (no gravity, so the speed is constant).
  TEST_P(BoundaryRestitution, InnerOuterLid)
  {
    const double e = GetParam();
    EngineConfig c = reference_annulus(e, e);
    c.gravity = 0.0;
    c.e_lid = e;
    c.lid_height = 6 * kSigma;
    c.tc = 0.0;
    const double v = 0.25, s = std::sqrt(0.5);
    const double r0 = 9 * kSigma;
    {
      Engine engine(c, {grain(r0 * s, r0 * s, 2 * kSigma, -v * s, -v * s, 0.0)});
      run_to_first(engine, [](const Tallies &t) { return t.inner.collisions; });
      const ParticleState p = engine.state_now()[0];
      EXPECT_NEAR((p.vx * s + p.vy * s) / v, e, 1e-13 * e);
      EXPECT_NEAR(std::fabs(p.vx * s - p.vy * s), 0.0, 1e-15);
      EXPECT_NEAR(std::hypot(p.x, p.y), c.geometry.inner_radius() + 0.5 * kSigma, 1e-15);
    }
    {
      Engine engine(c, {grain(0.0, r0, 2 * kSigma, 0.0, v, 0.0)});
      run_to_first(engine, [](const Tallies &t) { return t.outer.collisions; });
      const ParticleState p = engine.state_now()[0];
      EXPECT_NEAR(-p.vy / v, e, 1e-13 * e);
      EXPECT_NEAR(p.y, c.geometry.outer_radius() - 0.5 * kSigma, 1e-15);
    }
    {
      Engine engine(c, {grain(r0, 0.0, 2 * kSigma, 0.0, 0.0, v)});
      run_to_first(engine, [](const Tallies &t) { return t.lid.collisions; });
      const ParticleState p = engine.state_now()[0];
      EXPECT_NEAR(-p.vz / v, e, 1e-13 * e);
      EXPECT_NEAR(p.z, c.lid_height - 0.5 * kSigma, 1e-15);
    }
  }

  // A grain meeting the concave outer wall with e_ow = 0 is left sliding along
  // it; round-off may leave it a hair outside, from where a chord that never
  // re-enters would let it escape. It must stay in.
  TEST(OuterWall, ZeroRestitutionKeepsGrainInside)
  {
    EngineConfig c = reference_annulus(0.5, 0.0);
    c.gravity = 0.0;
    c.tc = 1e-5;
    const double r0 = 14.0 * kSigma - 1e-6;
    Engine engine(c, {grain(r0, 0.0, 2 * kSigma, 0.01, 0.3, 0.0)});
    for (int k = 1; k <= 10; ++k) {
      engine.run_until(0.002 * k, 200000);
      const ParticleState p = engine.state_now()[0];
      ASSERT_LE(std::hypot(p.x, p.y), c.geometry.outer_radius() - 0.5 * kSigma + 1e-12 * kSigma)
          << "t = " << engine.time();
    }
    EXPECT_GT(engine.tallies().outer.collisions, 100u);
    EXPECT_LT(engine.max_overlap_seen(), 1e-12);
  }

  // A grain meeting the outer wall at a small angle, no gravity, TC off,
  // e_ow = 0.2: each impact flattens the next chord five-fold until the floor
  // of the sliding chords (docs/annulus_edmd.rst, "Grains sliding along the
  // outer wall"): sin(alpha) = sqrt(2 delta / R_c), delta = 1e-6 sigma. From
  // then on the grain slides: it stays within delta of the wall, keeps its
  // energy (a chord ends at the normal speed it started with), and makes
  // v / (2 R_c alpha) chords per second.
  TEST(OuterWall, SlidingGrainKeepsItsEnergyOnChordsOfTheLeastAngle)
  {
    EngineConfig c = reference_annulus(1.0, 0.2);
    c.gravity = 0.0;
    c.drive = BaseDrive(DriveShape::Sawtooth, 0.0, 50.0);
    c.tc = 0.0;
    const double contact = c.geometry.outer_radius() - 0.5 * kSigma;
    const double v = 0.3, angle = 0.05;    // speed (m/s), angle of the path to the wall
    // At (contact - 1e-3 sigma, 0), heading out along +y at `angle` to the wall.
    Engine engine(c, {grain(contact - 1e-3 * kSigma, 0.0, 2 * kSigma, v * std::sin(angle),
                            v * std::cos(angle), 0.0)});
    engine.run_until(0.05);    // ~ 2 turns: collapsed onto the wall
    const double energy = engine.kinetic_energy();
    const std::uint64_t chords0 = engine.tallies().outer.collisions;
    const double t0 = engine.time(), duration = 0.1;
    double deepest = 0.0;
    for (int k = 1; k <= 100; ++k) {
      engine.run_until(t0 + duration * k / 100.0);
      const ParticleState p = engine.state_now()[0];
      const double r = std::hypot(p.x, p.y);
      ASSERT_LE(r, contact + 1e-12 * kSigma) << "t = " << engine.time();
      deepest = std::max(deepest, contact - r);
    }
    const double sine = std::sqrt(2.0 * 1e-6 * kSigma / contact);
    EXPECT_LE(deepest, 1.0e-6 * kSigma * (1.0 + 1e-3));
    EXPECT_GT(deepest, 0.5e-6 * kSigma);
    // Energy kept to rounding over ~600 chords.
    EXPECT_NEAR(engine.kinetic_energy() / energy, 1.0, 1e-12);
    const double chords = static_cast<double>(engine.tallies().outer.collisions - chords0);
    const double expected = duration * v / (2.0 * contact * std::asin(sine));
    EXPECT_NEAR(chords / expected, 1.0, 0.01) << chords << " chords, " << expected << " expected";
    EXPECT_GT(engine.tallies().outer.grazes, 0.9 * engine.tallies().outer.collisions);
  }

  INSTANTIATE_TEST_SUITE_P(Restitutions, BoundaryRestitution,
                           ::testing::Values(0.2, 0.79, 0.91, 1.0, 1.1));

  // A grain bouncing on a static base with e_b < 1 would make infinitely many
  // impacts in a finite time (flight times shrink geometrically). With the TC
  // model an impact is elastic once the flight is shorter than t_c, so the
  // impact rate stays below 1 / (e_b t_c).
  TEST(TcModel, GrainOnStaticBaseDoesNotCollapse)
  {
    EngineConfig c = reference_annulus(1.0, 1.0);
    c.drive = BaseDrive(DriveShape::Sawtooth, 0.0, 50.0);
    c.e_base = 0.5;
    c.tc = Engine::default_tc(c);
    ASSERT_GT(c.tc, 0.0);
    const std::vector<ParticleState> start = {grain(9 * kSigma, 0.0, 2 * kSigma, 0.0, 0.0, 0.0)};
    Engine engine(c, start);
    const double duration = 0.5;    // at most 1e6 impacts at the default t_c
    ASSERT_TRUE(engine.run_until(duration, 2000000));
    const Tallies &t = engine.tallies();
    EXPECT_GT(t.tc_elastic(), 0u);
    EXPECT_LE(t.base.collisions, duration / (c.e_base * c.tc) + 100);
    EXPECT_GT(engine.state_now()[0].z, 0.5 * kSigma - 1e-12);

    // Without it the same run collapses: the clock stalls, which the engine
    // reports at a stall check (every 1e6 events).
    c.tc = 0.0;
    Engine collapsing(c, start);
    EXPECT_THROW(collapsing.run_until(duration, 2000000), RunFailure);
    EXPECT_LT(collapsing.time(), 1.0);
    EXPECT_EQ(collapsing.tallies().events % 1000000, 0u);
  }

  TEST(TcModel, DefaultFollowsTheBeadScale)
  {
    const EngineConfig c = reference_annulus(0.9, 0.9);
    // 1e-6 s for the 5 mm reference beads (docs/benchmarks.rst, "The engine
    // at dissipative walls").
    EXPECT_NEAR(Engine::default_tc(c), 1e-6, 1e-8);
    EXPECT_EQ(Engine::default_tc(elastic_box()), 0.0);
  }

  void expect_rejected(const EngineConfig &c, const std::vector<ParticleState> &s,
                       const std::string &fragment)
  {
    try {
      Engine engine(c, s);
      ADD_FAILURE() << "accepted; expected a message with \"" << fragment << "\"";
    } catch (const std::invalid_argument &error) {
      EXPECT_NE(std::string(error.what()).find(fragment), std::string::npos) << error.what();
    }
  }

  TEST(BadInput, OverlapsAndOutsideGrainsNamed)
  {
    const EngineConfig c = reference_annulus(0.9, 0.9);
    const double z = 2 * kSigma, x = 9 * kSigma;
    const ParticleState ok = grain(x, 0.0, z, 0, 0, 0);
    expect_rejected(c, {ok, grain(x, 0.0, z + 0.999 * kSigma, 0, 0, 0)},
                    "particle 0: overlaps particle 1");
    expect_rejected(c, {ok, grain(14.2 * kSigma, 0.0, z, 0, 0, 0)}, "particle 1");
    expect_rejected(c, {ok, grain(14.2 * kSigma, 0.0, z, 0, 0, 0)}, "outer wall");
    expect_rejected(c, {ok, grain(0.0, 3.9 * kSigma, z, 0, 0, 0)}, "inner wall");
    expect_rejected(c, {ok, ok, grain(-x, 0.0, 0.4 * kSigma, 0, 0, 0)}, "particle 2");
    expect_rejected(c, {grain(-x, 0.0, 0.4 * kSigma, 0, 0, 0)}, "below the base");
    EngineConfig lid = c;
    lid.lid_height = 4 * kSigma;
    expect_rejected(lid, {grain(x, 0.0, 3.7 * kSigma, 0, 0, 0)}, "above the lid");
    EngineConfig box = elastic_box();
    box.box[0] = box.box[1] = box.box[2] = 5.0;
    expect_rejected(box, {grain(1, 1, 1, 0, 0, 0), grain(5.0, 1, 1, 0, 0, 0)}, "particle 1");
    expect_rejected(box, {grain(1, 1, 1, 0, 0, 0), grain(-0.1, 1, 1, 0, 0, 0)}, "periodic box");
    // Touching grains across the periodic boundary overlap through it.
    expect_rejected(box, {grain(0.2, 1, 1, 0, 0, 0), grain(4.5, 1, 1, 0, 0, 0)}, "overlaps");
    EXPECT_NO_THROW(Engine(box, {grain(0.2, 1, 1, 0, 0, 0), grain(4.2, 1, 1, 0, 0, 0)}));
  }

  TEST(BadInput, InvalidConfigurations)
  {
    const std::vector<ParticleState> one = {grain(9 * kSigma, 0.0, 2 * kSigma, 0, 0, 0)};
    EngineConfig c = reference_annulus(0.9, 0.9);
    c.diameter = 0.0;
    expect_rejected(c, one, "diameter");
    c = reference_annulus(0.9, 0.9);
    c.mass = -1.0;
    expect_rejected(c, one, "mass");
    c = reference_annulus(0.9, 0.9);
    c.geometry =
        AnnulusGeometry(c.geometry.inner_radius(), c.geometry.inner_radius() + 0.9 * kSigma);
    expect_rejected(c, one, "outer_radius");
    c = reference_annulus(0.9, -0.1);
    expect_rejected(c, one, "e_outer = -0.1");
    c = reference_annulus(0.9, 0.9);
    c.e_grain = -0.5;
    expect_rejected(c, one, "e_grain");
    c = reference_annulus(0.9, 0.9);
    c.lid_height = 0.5 * kSigma;
    expect_rejected(c, one, "lid_height");
    EngineConfig box = elastic_box();
    box.box[0] = box.box[1] = box.box[2] = 5.0;
    box.gravity = 1.0;
    expect_rejected(box, {grain(1, 1, 1, 0, 0, 0)}, "gravity");
    box.gravity = 0.0;
    box.box[2] = 2.0;
    expect_rejected(box, {grain(1, 1, 1, 0, 0, 0)}, "box[2]");
    expect_rejected(reference_annulus(0.9, 0.9), {}, "no particles");
  }

}    // namespace
}    // namespace annulus::edmd::testing
