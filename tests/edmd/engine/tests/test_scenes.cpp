// Whole scenes in the annulus: conservation and balance of energy, overlaps,
// robustness of a dense dissipative bed, and restarts.
#include "engine_test_support.h"

#include <gtest/gtest.h>

namespace annulus::edmd::testing {
namespace {

  std::vector<ParticleState> placed(const EngineConfig &c, std::size_t count, std::uint64_t seed)
  {
    return lattice_in_annulus(c, count, 0.1, seed);
  }

  // Everything elastic, static base, gravity on: the energy is constant (to
  // round-off: 1.3e-15 measured) over a million events.
  TEST(Annulus, EnergyConservedWhenElastic)
  {
    EngineConfig c = reference_annulus(1.0, 1.0);
    c.e_grain = c.e_base = 1.0;
    c.drive = BaseDrive(DriveShape::Sawtooth, 0.0, 50.0);
    Engine engine(c, placed(c, 400, 3));
    const double e0 = total_energy(engine);
    for (int chunk = 0; chunk < 10; ++chunk) {
      engine.run_until(kInf, 100000);
      EXPECT_NEAR(total_energy(engine) / e0, 1.0, 1e-10);
    }
    EXPECT_EQ(engine.tallies().events, 1000000u);
    EXPECT_GT(engine.tallies().grain.collisions, 100000u);
    EXPECT_GT(engine.tallies().base.collisions, 10000u);
    EXPECT_EQ(engine.tallies().work_base, 0.0);
    EXPECT_LT(engine.max_overlap_seen(), 1e-9);
    EXPECT_GT(min_gap(c, engine.state_now(), engine.time()), -1e-9);
  }

  // Driven, dissipative, and with an outer wall that injects energy
  // (e_ow = 1.1): E(t) - E(0) = work of the base - dissipation, to round-off
  // (7e-15 of the energies involved, measured).
  TEST(Annulus, EnergyBalance)
  {
    const EngineConfig c = reference_annulus(0.2, 1.1);
    Engine engine(c, placed(c, 2644, 4));
    const double e0 = total_energy(engine);
    for (int k = 1; k <= 4; ++k) {
      engine.run_until(0.05 * k);
      const Tallies &t = engine.tallies();
      const double scale = e0 + t.work_base + std::fabs(total_dissipated(t));
      EXPECT_NEAR((total_energy(engine) - e0 - (t.work_base - total_dissipated(t))) / scale, 0.0,
                  1e-11);
      EXPECT_GT(t.work_base, 0.0);
      EXPECT_LT(t.outer.dissipated, 0.0);    // injected
      EXPECT_GT(t.inner.dissipated, 0.0);
      EXPECT_GT(t.grain.dissipated, 0.0);
    }
  }

  // No overlap beyond round-off in the reference scenes, at the processed
  // events and (brute force) in the states reached.
  void expect_no_overlaps(const EngineConfig &c, std::size_t count, double duration)
  {
    Engine engine(c, placed(c, count, 6));
    for (int k = 1; k <= 5; ++k) {
      engine.run_until(duration * k / 5.0);
      EXPECT_GT(min_gap(c, engine.state_now(), engine.time()), -1e-9);
    }
    EXPECT_LT(engine.max_overlap_seen(), 1e-9);
    EXPECT_GT(engine.tallies().grain.collisions, 20000u);
  }

  TEST(Annulus, NoOverlapsMonolayer)
  {
    EngineConfig c = reference_annulus(0.79, 0.79);
    c.drive = BaseDrive(DriveShape::Sawtooth, 1.12e-3, 50.0);
    expect_no_overlaps(c, 661, 2.0);
  }

  TEST(Annulus, NoOverlapsFourLayers)
  {
    expect_no_overlaps(reference_annulus(0.2, 0.6), 2644, 0.3);
  }

  TEST(Annulus, NoOverlapsSineAndLid)
  {
    EngineConfig c = reference_annulus(0.62, 0.9);
    c.drive = BaseDrive(DriveShape::Sine, 1.24e-3, 50.0);
    c.lid_height = 6 * kSigma;
    expect_no_overlaps(c, 1000, 0.5);
  }

  // The four-layer bed with strongly dissipative walls (e_iw = e_ow = 0.2)
  // keeps advancing over 1e7 events: with TC no inelastic collapse freezes
  // the clock. A healthy run covers 0.6 s or more per 1e6 events (measured); a
  // collapse would cover next to nothing, so 0.1 s per 1e6 events is the bound.
  // Over the long run the energy balance stays closed to round-off (below
  // 1e-12 measured, 1e-11 asked), every grain stays inside and overlaps stay
  // at round-off.
  TEST(Annulus, DissipativeFourLayersDoNotStall)
  {
    const EngineConfig c = reference_annulus(0.2, 0.2);
    Engine engine(c, placed(c, 2644, 7));
    engine.run_until(0.2);    // settle
    for (int chunk = 0; chunk < 10; ++chunk) {
      const double before = engine.time();
      EXPECT_FALSE(engine.run_until(kInf, 1000000));
      EXPECT_GT(engine.time() - before, 0.1) << "chunk " << chunk;
      EXPECT_LT(std::fabs(engine.energy_residual()), 1e-11) << "chunk " << chunk;
      EXPECT_NO_THROW(engine.check()) << "chunk " << chunk;
    }
    EXPECT_LT(engine.max_overlap_seen(), 1e-10);
    EXPECT_GT(engine.tallies().tc_elastic(), 0u);
  }

  void expect_identical(const Engine &a, const Engine &b)
  {
    ASSERT_EQ(a.time(), b.time());
    const std::vector<ParticleState> sa = a.state_now(), sb = b.state_now();
    ASSERT_EQ(sa.size(), sb.size());
    for (std::size_t i = 0; i < sa.size(); ++i) {
      ASSERT_EQ(sa[i].x, sb[i].x) << i;
      ASSERT_EQ(sa[i].y, sb[i].y) << i;
      ASSERT_EQ(sa[i].z, sb[i].z) << i;
      ASSERT_EQ(sa[i].vx, sb[i].vx) << i;
      ASSERT_EQ(sa[i].vy, sb[i].vy) << i;
      ASSERT_EQ(sa[i].vz, sb[i].vz) << i;
      ASSERT_EQ(sa[i].collisions, sb[i].collisions) << i;
      ASSERT_EQ(sa[i].t_last_collision, sb[i].t_last_collision) << i;
    }
    const Tallies &ta = a.tallies(), &tb = b.tallies();
    EXPECT_EQ(ta.events, tb.events);
    EXPECT_EQ(ta.cell_crossings, tb.cell_crossings);
    EXPECT_EQ(ta.grain.collisions, tb.grain.collisions);
    EXPECT_EQ(ta.base.collisions, tb.base.collisions);
    EXPECT_EQ(ta.inner.collisions, tb.inner.collisions);
    EXPECT_EQ(ta.outer.collisions, tb.outer.collisions);
    EXPECT_EQ(ta.tc_elastic(), tb.tc_elastic());
    EXPECT_EQ(ta.work_base, tb.work_base);
    EXPECT_EQ(ta.grain.dissipated, tb.grain.dissipated);
    EXPECT_EQ(a.max_overlap_seen(), b.max_overlap_seen());
  }

  // A restart from a snapshot continues bit for bit like the run that wrote it.
  TEST(Restart, AnnulusContinuesIdentically)
  {
    const EngineConfig c = reference_annulus(0.2, 0.6);
    Engine original(c, placed(c, 2644, 8));
    original.run_until(0.1);
    const Snapshot snapshot = original.snapshot();
    original.run_until(0.2);
    Engine restarted(c, snapshot);
    EXPECT_EQ(restarted.time(), 0.1);
    restarted.run_until(0.2);
    expect_identical(original, restarted);
    EXPECT_GT(original.tallies().events, snapshot.tallies.events + 50000);
  }

  // The other drives, with a lid: the ramp's pieces are exact like the
  // sawtooth's; the sine's impacts are bisected to adjacent doubles, which
  // does not depend on where the search started.
  class RestartDrives : public ::testing::TestWithParam<DriveShape> {};

  TEST_P(RestartDrives, ContinuesIdentically)
  {
    EngineConfig c = reference_annulus(0.62, 0.9);
    c.drive = BaseDrive(GetParam(), 1.24e-3, 50.0);
    c.lid_height = 8 * kSigma;
    Engine original(c, placed(c, 1500, 3));
    original.run_until(0.1);
    const Snapshot snapshot = original.snapshot();
    original.run_until(0.3);
    Engine restarted(c, snapshot);
    restarted.run_until(0.3);
    expect_identical(original, restarted);
    EXPECT_GT(original.tallies().lid.collisions, 0u);
  }

  INSTANTIATE_TEST_SUITE_P(Drives, RestartDrives,
                           ::testing::Values(DriveShape::Ramp, DriveShape::Sine));

  TEST(Restart, PeriodicBoxContinuesIdentically)
  {
    EngineConfig c = elastic_box();
    c.e_grain = 0.91;
    c.tc = 1e-4;
    Engine original(c, fcc_in_box(c, 5, 0.6, 1.0, 9));
    original.run_until(2.0);
    const Snapshot snapshot = original.snapshot();
    original.run_until(4.0);
    Engine restarted(c, snapshot);
    restarted.run_until(4.0);
    expect_identical(original, restarted);
  }

}    // namespace
}    // namespace annulus::edmd::testing
