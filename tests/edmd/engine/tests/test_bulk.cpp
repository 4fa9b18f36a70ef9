// Hard spheres in a periodic box against kinetic theory (docs/physics.rst section 7).
#include "engine_test_support.h"

#include <gtest/gtest.h>

namespace annulus::edmd::testing {
namespace {

  constexpr double kPi = 3.14159265358979323846;

  // Runs `collisions_per_grain` collisions per grain (counted on the tally).
  void run_collisions(Engine &engine, double collisions_per_grain)
  {
    const std::uint64_t target =
        engine.tallies().grain.collisions +
        static_cast<std::uint64_t>(0.5 * collisions_per_grain * engine.size());
    while (engine.tallies().grain.collisions < target) engine.run_until(kInf, 100000);
  }

  struct ContactValue {
    double from_rate, from_virial;
  };

  // chi = g(sigma) of elastic spheres at packing fraction phi, from the
  // collision rate (Enskog: nu = 4 n sigma^2 chi sqrt(pi T / m)) and from the
  // collisional virial ((Z - 1) / (4 phi)), after melting the FCC start.
  ContactValue measure_contact_value(double phi)
  {
    EngineConfig c = elastic_box();
    const double n = 6.0 * phi / kPi;
    const std::vector<ParticleState> start = fcc_in_box(c, 7, n, 1.0, 17);    // N = 1372
    Engine engine(c, start);
    run_collisions(engine, 50.0);
    const Tallies a = engine.tallies();
    const double t_a = engine.time();
    run_collisions(engine, 400.0);
    const Tallies &b = engine.tallies();
    const double elapsed = engine.time() - t_a;
    const double size = static_cast<double>(engine.size());
    const double temperature = box_temperature(engine);
    const double rate = 2.0 * (b.grain.collisions - a.grain.collisions) / (size * elapsed);
    const double z_minus_1 =
        (b.grain_virial - a.grain_virial) / (3.0 * size * temperature * elapsed);
    return {rate / (4.0 * n * std::sqrt(kPi * temperature)), z_minus_1 / (4.0 * phi)};
  }

  class CarnahanStarling : public ::testing::TestWithParam<double> {};

  // 1372 grains, 400 collisions per grain: over five seeds the measured chi
  // scatters by 0.1-0.2% (one standard deviation) about values within 0.5%
  // of Carnahan-Starling, well inside the 1.5% asked for.
  TEST_P(CarnahanStarling, ContactValueFromRateAndVirial)
  {
    const double phi = GetParam();
    const double chi = carnahan_starling_chi(phi);
    const ContactValue measured = measure_contact_value(phi);
    EXPECT_NEAR(measured.from_rate / chi, 1.0, 0.015) << "phi " << phi;
    EXPECT_NEAR(measured.from_virial / chi, 1.0, 0.015) << "phi " << phi;
  }

  INSTANTIATE_TEST_SUITE_P(PackingFractions, CarnahanStarling,
                           ::testing::Values(0.1, 0.2, 0.3, 0.4));

  TEST(CarnahanStarling, ReferenceValues)
  {
    EXPECT_NEAR(carnahan_starling_chi(0.1), 1.3032, 1e-4);
    EXPECT_NEAR(carnahan_starling_chi(0.4), 3.7037, 1e-4);
  }

  // Free cooling, e = 0.91, phi = 0.1, no TC: Haff's law with the Enskog
  // time t0 = 3 / [2 (1 - e^2) n sigma^2 chi sqrt(pi T0 / m)] over two t0
  // (T falls ninefold; the box of 19 sigma stays homogeneous that long), and
  // T = T0 exp(-(1 - e^2) C / 3) against the collisions per grain C.
  TEST(FreeCooling, HaffLaw)
  {
    const double phi = 0.1, e = 0.91;
    EngineConfig c = elastic_box();
    const double n = 6.0 * phi / kPi;
    Engine elastic(c, fcc_in_box(c, 7, n, 1.0, 5));
    run_collisions(elastic, 20.0);
    EngineConfig inelastic = c;
    inelastic.e_grain = e;
    Engine engine(inelastic, elastic.snapshot());
    const double t_start = engine.time(), temperature0 = box_temperature(engine);
    const std::uint64_t collisions0 = engine.tallies().grain.collisions;
    const double t0 = 3.0 / (2.0 * (1.0 - e * e) * n * carnahan_starling_chi(phi) *
                             std::sqrt(kPi * temperature0));
    for (int k = 1; k <= 8; ++k) {
      const double elapsed = 0.25 * k * t0;
      engine.run_until(t_start + elapsed);
      const double temperature = box_temperature(engine);
      const double haff = temperature0 / std::pow(1.0 + elapsed / t0, 2);
      EXPECT_NEAR(temperature / haff, 1.0, 0.03) << "t/t0 = " << elapsed / t0;
      const double per_grain = 2.0 * (engine.tallies().grain.collisions - collisions0) /
                               static_cast<double>(engine.size());
      EXPECT_NEAR(temperature / (temperature0 * std::exp(-(1.0 - e * e) * per_grain / 3.0)), 1.0,
                  0.03)
          << "C = " << per_grain;
    }
    EXPECT_LT(engine.max_overlap_seen(), 1e-9);
  }

}    // namespace
}    // namespace annulus::edmd::testing
