// Random initial states: exactly N grains, none overlapping, all inside the
// annulus and the height range (or the periodic box), Maxwellian velocities
// of the requested spread, reproducible from the seed.
#include "placement.h"
#include "scene.h"
#include "test_util.h"

#include <cmath>

namespace annulus::edmd::app::testing {
namespace {

  double min_distance(const std::vector<ParticleState> &g, const EngineConfig &c)
  {
    double d2_min = INFINITY;
    for (size_t i = 0; i < g.size(); i++)
      for (size_t j = 0; j < i; j++) {
        double d[3] = {g[i].x - g[j].x, g[i].y - g[j].y, g[i].z - g[j].z};
        if (c.domain == Domain::PeriodicBox)
          for (int k = 0; k < 3; k++) d[k] -= c.box[k] * std::round(d[k] / c.box[k]);
        d2_min = std::min(d2_min, d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
      }
    return std::sqrt(d2_min);
  }

  // Mean of v_k^2 over all components against the variance asked for: the
  // estimate of N samples of a normal variable has a standard error
  // sqrt(2/N) sd^2.
  void expect_maxwellian(const std::vector<ParticleState> &g, double sd)
  {
    double sum = 0.0, sum2 = 0.0;
    for (const auto &p : g)
      for (double v : {p.vx, p.vy, p.vz}) {
        sum += v;
        sum2 += v * v;
      }
    const double n = 3.0 * g.size();
    EXPECT_NEAR(sum2 / n, sd * sd, 4.0 * std::sqrt(2.0 / n) * sd * sd);
    EXPECT_NEAR(sum / n, 0.0, 4.0 * sd / std::sqrt(n));
  }

  TEST(Placement, FourLayersFitTheAnnulusWithoutOverlaps)
  {
    const Scene s = load_scene(scene_file("showcase_A.yaml"));
    const auto g = place_grains(s);
    ASSERT_EQ(g.size(), 2644u);
    const EngineConfig &c = s.engine;
    EXPECT_GE(min_distance(g, c), c.diameter);
    const double top = c.drive.top();
    for (const auto &p : g) {
      const double r = std::hypot(p.x, p.y);
      ASSERT_GE(r, c.geometry.inner_radius() + 0.5 * c.diameter);
      ASSERT_LE(r, c.geometry.outer_radius() - 0.5 * c.diameter);
      ASSERT_GE(p.z, top + s.initial.height_from);
      ASSERT_LE(p.z, top + s.initial.height_to);
      ASSERT_EQ(p.t_local, 0.0);
    }
    expect_maxwellian(g, s.initial.velocity_sd);
  }

  TEST(Placement, FillsTheHeightRangeEvenly)
  {
    // Uniform in volume: half the grains in the lower half of the range,
    // within 4 binomial standard errors.
    const Scene s = load_scene(scene_file("showcase_B.yaml"));
    const auto g = place_grains(s);
    const double middle =
        s.engine.drive.top() + 0.5 * (s.initial.height_from + s.initial.height_to);
    const double lower = std::count_if(g.begin(), g.end(), [&](auto &p) { return p.z < middle; });
    EXPECT_NEAR(lower / g.size(), 0.5, 4.0 * 0.5 / std::sqrt(g.size()));
  }

  TEST(Placement, TheSeedFixesTheState)
  {
    const Scene s = load_scene(scene_file("monolayer.yaml"));
    const Scene other = load_scene(scene_file("monolayer.yaml"), {parse_override("seed=99")});
    const auto a = place_grains(s), b = place_grains(s), c = place_grains(other);
    ASSERT_EQ(a.size(), b.size());
    for (size_t i = 0; i < a.size(); i++) {
      ASSERT_EQ(a[i].x, b[i].x);
      ASSERT_EQ(a[i].vz, b[i].vz);
    }
    EXPECT_NE(a[0].x, c[0].x);
  }

  TEST(Placement, DenseBoxIsFilledWithoutOverlapsAcrossThePeriodicEdges)
  {
    const auto dir = scratch_dir();
    const std::string path = write_text(dir + "/box.yaml", R"(grains:
  diameter: 1.0e-3
  mass: 1.0e-6
  packing_fraction: 0.28
domain:
  type: box
  box: [{sigma: 9}, {sigma: 9}, {sigma: 9}]
restitution:
  grain: 0.9
initial:
  velocity_sd: 0.02
run:
  averaging: 1.0
)");
    const Scene s = load_scene(path);
    const auto g = place_grains(s);
    ASSERT_EQ(g.size(), s.grains);
    EXPECT_GE(min_distance(g, s.engine), s.engine.diameter);
    for (const auto &p : g)
      for (double x : {p.x, p.y, p.z}) {
        ASSERT_GE(x, 0.0);
        ASSERT_LT(x, s.engine.box[0]);
      }
    expect_maxwellian(g, 0.02);
  }

  TEST(Placement, GrainsThatDoNotFitAreAClearError)
  {
    // A column barely two grains wide: far fewer fit than the packing-fraction
    // check of the scene lets through.
    const Scene s =
        load_scene(scene_file("monolayer.yaml"),
                   {parse_override("grains.count=20"), parse_override("domain.inner_radius=0"),
                    parse_override("domain.outer_radius={sigma: 1.01}"),
                    parse_override("initial.height=[{sigma: 0.5}, {sigma: 10.5}]")});
    try {
      place_grains(s);
      FAIL() << "20 grains were placed";
    } catch (const InputError &e) {
      EXPECT_NE(std::string(e.what()).find("initial.height: only "), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(" of 20 grains placed"), std::string::npos) << e.what();
    }
  }

  TEST(Placement, NormalDeviatesHaveUnitVariance)
  {
    Random random(5);
    const int n = 200000;
    double sum2 = 0.0, sum4 = 0.0;
    for (int i = 0; i < n; i++) {
      const double x = random.normal();
      sum2 += x * x;
      sum4 += x * x * x * x;
    }
    EXPECT_NEAR(sum2 / n, 1.0, 4.0 * std::sqrt(2.0 / n));
    EXPECT_NEAR(sum4 / n, 3.0, 4.0 * std::sqrt(96.0 / n));    // Var(x^4) = 105 - 9
  }

}    // namespace
}    // namespace annulus::edmd::app::testing
