// Stress cases of the engine (docs/annulus_edmd.rst, "Stress runs and failure
// modes"): each either keeps working correctly (energy balance closed to
// round-off, overlaps at round-off, every grain inside) or stops with a
// RunFailure naming the grains and the time, before a result goes wrong.
#include "engine_test_support.h"

#include <gtest/gtest.h>

#include <optional>
#include <string>

namespace annulus::edmd::testing {
namespace {

  // The energy balance closes to 1e-11 of the energies involved over these
  // runs (measured: below 1e-11 over 6e6 events of the four-layer bed).
  constexpr double kBalance = 1e-11;
  // Round-off overlaps: measured up to 4e-10 sigma only in the runaway
  // heating below; 1e-13 to 1e-14 sigma otherwise.
  constexpr double kOverlap = 1e-10;

  bool contains(const std::string &text, const std::string &part)
  {
    return text.find(part) != std::string::npos;
  }

  std::vector<ParticleState> bed(const EngineConfig &c, std::size_t count)
  {
    return lattice_in_annulus(c, count, 0.1, 7);
  }

  // The state after a failure (or a chunk) is still the correct one.
  void expect_consistent(const Engine &engine)
  {
    EXPECT_NO_THROW(engine.check());
    EXPECT_LT(std::fabs(engine.energy_residual()), kBalance);
    EXPECT_LT(engine.max_overlap_seen(), kOverlap);
    EXPECT_GT(min_gap(engine.config(), engine.state_now(), engine.time()), -kOverlap);
  }

  // Runs chunks of events, checking the state after each; false if a
  // RunFailure stopped it (stored in `failure`).
  bool run_checked(Engine &engine, int chunks, std::uint64_t events, std::string *failure = nullptr)
  {
    for (int k = 0; k < chunks; ++k) {
      try {
        engine.run_until(kInf, events);
      } catch (const RunFailure &f) {
        if (failure) *failure = f.what();
        return false;
      }
      EXPECT_NO_THROW(engine.check()) << "chunk " << k;
      EXPECT_LT(std::fabs(engine.energy_residual()), kBalance) << "chunk " << k;
    }
    return true;
  }

  // Runs up to `events` events expecting a RunFailure, and returns it; the
  // test fails, with the time reached, when the run goes through.
  std::optional<RunFailure> run_expecting_failure(Engine &engine, std::uint64_t events)
  {
    try {
      engine.run_until(kInf, events);
    } catch (const RunFailure &f) {
      return f;
    }
    ADD_FAILURE() << "no failure reported, t = " << engine.time();
    return std::nullopt;
  }

  // --------------------------------------------------- inelastic collapse --

  class Collapse : public ::testing::TestWithParam<double> {};

  // Four layers settling on a static base with e = 0.1 .. 0.5 and no TC: the
  // grains that come to rest on the base bounce ever faster (a single grain's
  // inelastic collapse; the engine's floor on the rebound speed then leaves
  // 4.5e-14 s per bounce), and the clock stalls. The run must stop with the
  // message naming the grain and the time, from a state that is still right.
  TEST_P(Collapse, TcOffStaticBedIsReported)
  {
    EngineConfig c = reference_annulus(0.6, 0.6);
    c.drive = BaseDrive(DriveShape::Sawtooth, 0.0, 50.0);
    c.e_grain = GetParam();
    c.tc = 0.0;
    Engine engine(c, bed(c, 2644));
    const std::optional<RunFailure> failure = run_expecting_failure(engine, 10000000);
    ASSERT_TRUE(failure);
    const RunFailure &f = *failure;
    const std::string what = f.what();
    EXPECT_TRUE(contains(what, "the clock has stalled at t = ")) << what;
    EXPECT_TRUE(contains(what, "inelastic collapse: the TC model is off")) << what;
    ASSERT_FALSE(f.particles().empty());
    EXPECT_TRUE(contains(what, "particle " + std::to_string(f.particles()[0]) + " (")) << what;
    EXPECT_EQ(f.time(), engine.time());
    EXPECT_LT(f.time(), 0.5);
    expect_consistent(engine);
  }

  // The same beds with the TC model on keep going: at the default tc (1e-6 s)
  // the clock advances by 0.022 s or more per 1e6 events (measured: 0.045 to
  // 0.074 s in these 2e6 events), a thousand times stall_time (2.3e-5 s).
  TEST_P(Collapse, TcOnStaticBedKeepsWorking)
  {
    EngineConfig c = reference_annulus(0.6, 0.6);
    c.drive = BaseDrive(DriveShape::Sawtooth, 0.0, 50.0);
    c.e_grain = GetParam();
    c.tc = -1.0;    // the default
    Engine engine(c, bed(c, 2644));
    std::string failure;
    EXPECT_TRUE(run_checked(engine, 4, 500000, &failure)) << failure;
    EXPECT_GT(engine.time(), 0.03);
    EXPECT_GT(engine.tallies().tc_elastic(), 0u);
    expect_consistent(engine);
  }

  INSTANTIATE_TEST_SUITE_P(GrainRestitutions, Collapse, ::testing::Values(0.1, 0.3, 0.5));

  // On the driven base with e = 0.1 and no TC, grains collapse onto each
  // other: the clock stops dead (measured: 1e6 grain-grain collisions at one
  // instant), and the message names the pair.
  TEST(Collapse, TcOffGrainGrainIsReported)
  {
    EngineConfig c = reference_annulus(0.6, 0.6);
    c.e_grain = 0.1;
    c.tc = 0.0;
    Engine engine(c, bed(c, 2644));
    const std::optional<RunFailure> failure = run_expecting_failure(engine, 10000000);
    ASSERT_TRUE(failure);
    const RunFailure &f = *failure;
    const std::string what = f.what();
    EXPECT_TRUE(contains(what, "inelastic collapse")) << what;
    EXPECT_FALSE(contains(what, " 0 grain-grain")) << what;
    ASSERT_GE(f.particles().size(), 2u) << what;
    EXPECT_TRUE(contains(what, "next with particle ")) << what;
    expect_consistent(engine);
  }

  // A stall with the TC model on is reported as such (a jammed or overdriven
  // bed), not as collapse: here a stall_time no run can meet.
  TEST(Collapse, StallWithTcOnNamesTheTcModel)
  {
    EngineConfig c = reference_annulus(0.6, 0.6);
    c.stall_events = 100000;
    c.stall_time = 1e3;
    Engine engine(c, bed(c, 661));
    const std::optional<RunFailure> failure = run_expecting_failure(engine, 1000000);
    ASSERT_TRUE(failure);
    const RunFailure &f = *failure;
    EXPECT_TRUE(contains(f.what(), "the collisions come faster than the TC model")) << f.what();
    EXPECT_EQ(engine.tallies().events, 100000u);
  }

  // ---------------------------------------- extreme boundary restitutions --

  struct Restitutions {
    double inner, outer, base;
  };

  void PrintTo(const Restitutions &r, std::ostream *os)
  {
    *os << "inner " << r.inner << " outer " << r.outer << " base " << r.base;
  }

  class ExtremeRestitution : public ::testing::TestWithParam<Restitutions> {};

  // Walls or base at 0.1, 1.2, 1.5 (1.5 at the base only: gravity brings the
  // energy back), four layers driven: 1e6 events, the balance closes, no grain
  // is beyond a boundary, no NaN; energy is injected where e > 1.
  TEST_P(ExtremeRestitution, KeepsTheBalanceAndTheGrains)
  {
    const Restitutions r = GetParam();
    EngineConfig c = reference_annulus(r.inner, r.outer);
    c.e_base = r.base;
    Engine engine(c, bed(c, 2644));
    std::string failure;
    EXPECT_TRUE(run_checked(engine, 4, 250000, &failure)) << failure;
    expect_consistent(engine);
    const Tallies &t = engine.tallies();
    if (r.outer > 1.0) {
      EXPECT_LT(t.outer.dissipated, 0.0);
    }
    if (r.base > 1.0) {
      EXPECT_LT(t.base.dissipated, 0.0);
    }
    EXPECT_TRUE(std::isfinite(engine.kinetic_energy()));
  }

  INSTANTIATE_TEST_SUITE_P(Boundaries, ExtremeRestitution,
                           ::testing::Values(Restitutions{0.1, 0.1, 0.91},
                                             Restitutions{1.2, 1.2, 0.91},
                                             Restitutions{0.6, 0.6, 0.1},
                                             Restitutions{0.6, 0.6, 1.5}));

  // Walls at 1.5 inject energy faster than four layers dissipate it: the
  // speeds grow without bound (9e3 m/s within 0.8 s, measured). The run stops
  // once a grain passes 1e4 times the speed scale, naming it and the heating
  // walls, with the balance still closed and every grain inside.
  TEST(ExtremeRestitution, RunawayHeatingStopsWithAMessage)
  {
    const EngineConfig c = reference_annulus(1.5, 1.5);
    Engine engine(c, bed(c, 2644));
    const std::optional<RunFailure> failure = run_expecting_failure(engine, 5000000);
    ASSERT_TRUE(failure);
    const RunFailure &f = *failure;
    const std::string what = f.what();
    EXPECT_TRUE(contains(what, "faster than the speed limit 3020")) << what;
    EXPECT_TRUE(
        contains(what, "runaway heating by the restitutions above 1 (inner 1.5, outer 1.5)"))
        << what;
    ASSERT_FALSE(f.particles().empty());
    EXPECT_TRUE(contains(what, "particle " + std::to_string(f.particles()[0]))) << what;
    EXPECT_NO_THROW(engine.check());
    EXPECT_LT(std::fabs(engine.energy_residual()), kBalance);
    EXPECT_LT(engine.max_overlap_seen(), 1e-8);
  }

  // An absurd restitution (1e200) would overflow the speed to infinity at the
  // next wall: the first impact already stops the run, before any NaN.
  TEST(ExtremeRestitution, OverflowIsCaughtBeforeNaN)
  {
    EngineConfig c = reference_annulus(0.6, 1e200);
    c.gravity = 0.0;
    ParticleState p{};
    p.x = 9 * kSigma;
    p.z = 2 * kSigma;
    p.vx = 0.3;
    Engine engine(c, {p});
    EXPECT_THROW(engine.run_until(kInf, 100), RunFailure);
    EXPECT_EQ(engine.tallies().outer.collisions, 1u);
    const ParticleState s = engine.state_now()[0];
    EXPECT_TRUE(std::isfinite(s.vx) && std::isfinite(s.x));
  }

  // ---------------------------------------------------------- dense beds --

  // Ten layers (6610 grains) settling on a static base, packed towards random
  // close packing at the bottom: overlaps stay at round-off (below 1e-13
  // sigma measured, also with twenty layers) and the clock keeps moving.
  TEST(Dense, DeepBedSettles)
  {
    EngineConfig c = reference_annulus(0.6, 0.6);
    c.drive = BaseDrive(DriveShape::Sawtooth, 0.0, 50.0);
    Engine engine(c, bed(c, 6610));
    std::string failure;
    EXPECT_TRUE(run_checked(engine, 3, 500000, &failure)) << failure;
    EXPECT_GT(engine.time(), 0.03);
    expect_consistent(engine);
  }

  // A lid 5.6 sigma above the base's mean height over five layers (2500
  // grains, the lattice start just fits): the rising base presses the bed
  // against it.
  TEST(Dense, LidPressingTheBed)
  {
    EngineConfig c = reference_annulus(0.6, 0.6);
    c.lid_height = 5.6 * kSigma;
    Engine engine(c, bed(c, 2500));
    std::string failure;
    EXPECT_TRUE(run_checked(engine, 4, 500000, &failure)) << failure;
    EXPECT_GT(engine.tallies().lid.collisions, 1000u);
    expect_consistent(engine);
  }

  // ---------------------------------------------- long flights in a box --

  // A dilute elastic gas (phi = 0.05): grains fly more than half the box
  // between collisions. The pair prediction must take the periodic image
  // nearest at the time of prediction (with the one nearest at the older
  // local clock, pairs met 0.44 sigma deep within 1e6 events).
  TEST(PeriodicBox, LongFlightsDoNotOverlap)
  {
    EngineConfig c = elastic_box();
    Engine engine(c, fcc_in_box(c, 5, 6.0 * 0.05 / 3.14159265358979, 1.0, 17));
    std::string failure;
    EXPECT_TRUE(run_checked(engine, 4, 500000, &failure)) << failure;
    EXPECT_LT(engine.max_overlap_seen(), 1e-12);
    EXPECT_GT(engine.tallies().grain.collisions, 100000u);
  }

}    // namespace
}    // namespace annulus::edmd::testing
