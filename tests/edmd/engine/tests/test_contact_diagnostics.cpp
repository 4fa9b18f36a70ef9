// The per-kind collision statistics (docs/annulus_edmd.rst, "Per-boundary
// diagnostics"): with no TC activity every kind reports the restitution the
// scene sets, to rounding; with heavy TC activity the report says by how
// much the restitution the grains met exceeds it.
#include "engine_test_support.h"

#include <gtest/gtest.h>

namespace annulus::edmd::testing {
namespace {

  // A dilute gas in the annulus, elastic static base, dissipative walls and
  // grains, TC off: every impact's rebound ratio is the configured
  // restitution to one rounding. (The collisions whose rebound a floor sets,
  // the grazes of grains sliding along the outer wall, are counted apart.)
  TEST(ContactDiagnostics, KnownRestitutionWithoutTcActivity)
  {
    EngineConfig c = reference_annulus(0.5, 0.7);
    c.drive = BaseDrive(DriveShape::Sawtooth, 0.0, 50.0);
    c.e_base = 1.0;
    c.e_grain = 0.9;
    c.lid_height = 8 * kSigma;
    c.e_lid = 0.8;
    c.tc = 0.0;
    Engine engine(c, lattice_in_annulus(c, 300, 1.0, 11));
    ASSERT_TRUE(engine.run_until(0.2, 20000000));
    const Tallies &t = engine.tallies();
    EXPECT_EQ(t.tc_elastic(), 0u);
    for (const ContactKind &k : kContactKinds) {
      const ContactTally &s = t.*k.tally;
      const double e = c.*k.restitution;
      SCOPED_TRACE(k.name);
      ASSERT_GT(s.collisions, 100u);
      EXPECT_EQ(s.impacts + s.grazes, s.collisions);
      EXPECT_EQ(s.tc_elastic_share(), 0.0);
      EXPECT_NEAR(s.energy_weighted_restitution(-1.0), e, 1e-12);
      EXPECT_NEAR(s.collision_weighted_restitution(e), e, 1e-12);
      // The dissipation is what the impacts lost: the grazes (grains sliding
      // along the outer wall on chords whose rebound the floor sets) cost
      // next to nothing.
      EXPECT_NEAR(s.impact_energy - s.rebound_energy, s.dissipated, 1e-6 * s.impact_energy);
    }
    // The summaries of the log and the field files carry the same values.
    const auto summaries = contact_summaries(t, c);
    ASSERT_EQ(summaries.size(), 5u);
    EXPECT_EQ(summaries[3].name, "outer");
    EXPECT_NEAR(summaries[3].energy_weighted, 0.7, 1e-12);
    EXPECT_NEAR(summaries[3].collision_weighted, 0.7, 1e-12);
    EXPECT_EQ(summaries[3].collisions, t.outer.collisions);
  }

  // A settled, driven bed with a TC time of 1 ms, against ~1e2-1e3 collisions
  // per grain per second: a large share of the impacts is made elastic. The
  // collision-weighted restitution is then e + s (1 - e), s the TC-elastic
  // share of the impacts (up to the speed floors, which add ~1e-7 of a
  // rebound at most), and the energy-weighted one lies above e.
  TEST(ContactDiagnostics, HeavyTcActivityIsReported)
  {
    EngineConfig c = reference_annulus(0.2, 0.2);
    c.tc = 1e-3;
    Engine engine(c, lattice_in_annulus(c, 1000, 0.1, 5));
    ASSERT_TRUE(engine.run_until(0.3, 50000000));
    const Tallies &t = engine.tallies();
    for (const ContactKind &k : kContactKinds) {
      if (k.tally == &Tallies::lid) continue;    // no lid
      const ContactTally &s = t.*k.tally;
      const double e = c.*k.restitution;
      SCOPED_TRACE(k.name);
      ASSERT_GT(s.impacts, 200u);
      const double share = s.tc_elastic_share();
      EXPECT_GT(share, 0.05);
      EXPECT_NEAR(s.collision_weighted_restitution(e), e + share * (1.0 - e), 1e-6);
      EXPECT_GT(s.energy_weighted_restitution(e), e + 0.01);
    }
    EXPECT_EQ(t.lid.collisions, 0u);
    EXPECT_EQ(contact_summaries(t, c).size(), 4u);    // no lid line
  }

}    // namespace
}    // namespace annulus::edmd::testing
