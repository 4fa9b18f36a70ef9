// The scene files of docs/physics.rst section 2 and the mapping of scene keys
// (SI values, sigma units, drive periods, overrides) to the EngineConfig and
// the run, binning and field-file settings.
#include "scene.h"
#include "test_util.h"

#include <cmath>

namespace annulus::edmd::app::testing {
namespace {

  constexpr double kSigma = 0.005, kMass = 1.874e-4;

  TEST(Scene, MonolayerMapsToTheReferenceParameters)
  {
    const Scene s = load_scene(scene_file("monolayer.yaml"));
    const EngineConfig &c = s.engine;
    EXPECT_EQ(c.domain, Domain::Annulus);
    EXPECT_EQ(s.grains, 661u);
    EXPECT_DOUBLE_EQ(c.diameter, kSigma);
    EXPECT_DOUBLE_EQ(c.mass, kMass);
    EXPECT_DOUBLE_EQ(c.gravity, 9.81);
    EXPECT_DOUBLE_EQ(c.geometry.inner_radius(), 0.0175);
    EXPECT_DOUBLE_EQ(c.geometry.outer_radius(), 0.0725);
    EXPECT_TRUE(std::isinf(c.lid_height));
    EXPECT_EQ(c.drive.shape(), DriveShape::Sawtooth);
    EXPECT_DOUBLE_EQ(c.drive.amplitude(), 1.12e-3);
    EXPECT_DOUBLE_EQ(c.drive.frequency(), 50.0);
    EXPECT_DOUBLE_EQ(c.drive.phase(), 0.0);
    EXPECT_DOUBLE_EQ(c.e_grain, 0.91);
    EXPECT_DOUBLE_EQ(c.e_base, 0.91);
    EXPECT_DOUBLE_EQ(c.e_inner, 0.79);
    EXPECT_DOUBLE_EQ(c.e_outer, 0.79);
    EXPECT_DOUBLE_EQ(c.e_lid, 1.0);
    EXPECT_DOUBLE_EQ(c.tc, Engine::default_tc(c));
    // Times in drive periods of 20 ms.
    EXPECT_DOUBLE_EQ(s.run.equilibration, 2.0);
    EXPECT_DOUBLE_EQ(s.run.averaging, 30.0);
    EXPECT_DOUBLE_EQ(s.run.sample_interval, 0.002);
    EXPECT_DOUBLE_EQ(s.output.log_interval, 1.0);
    EXPECT_EQ(s.seed, 20251213u);
    EXPECT_DOUBLE_EQ(s.initial.height_from, 0.5 * kSigma);
    EXPECT_DOUBLE_EQ(s.initial.height_to, 6.0 * kSigma);
    EXPECT_DOUBLE_EQ(s.initial.velocity_sd, std::sqrt(9.81 * kSigma));
  }

  TEST(Scene, ShowcasesGiveLengthsInSigmaAndTheirWallRestitutions)
  {
    const std::pair<const char *, double> showcases[] = {
        {"showcase_A.yaml", 0.9}, {"showcase_B.yaml", 0.2}, {"showcase_C.yaml", 0.6}};
    for (const auto &[file, e_outer] : showcases) {
      SCOPED_TRACE(file);
      const Scene s = load_scene(scene_file(file));
      EXPECT_EQ(s.grains, 2644u);
      EXPECT_DOUBLE_EQ(s.engine.geometry.inner_radius(), 3.5 * kSigma);
      EXPECT_DOUBLE_EQ(s.engine.geometry.outer_radius(), 14.5 * kSigma);
      EXPECT_DOUBLE_EQ(s.engine.drive.amplitude(), 0.302 * kSigma);
      EXPECT_DOUBLE_EQ(s.engine.e_inner, 0.2);
      EXPECT_DOUBLE_EQ(s.engine.e_outer, e_outer);
      EXPECT_DOUBLE_EQ(s.binning.z_hi, 20.0 * kSigma);
    }
  }

  TEST(Scene, PhaseMapTemplatesTakeTheSweptRestitutionsFromTheCommandLine)
  {
    const std::pair<const char *, std::size_t> templates[] = {{"phase_map_one_layer.yaml", 661},
                                                              {"phase_map_four_layers.yaml", 2644}};
    for (const auto &[file, grains] : templates) {
      SCOPED_TRACE(file);
      const Scene s = load_scene(scene_file(file), {parse_override("restitution.inner=0.35"),
                                                    parse_override("restitution.outer=1.2")});
      EXPECT_EQ(s.grains, grains);
      EXPECT_DOUBLE_EQ(s.engine.drive.amplitude(), 0.302 * kSigma);
      EXPECT_DOUBLE_EQ(s.engine.drive.frequency(), 50.0);
      EXPECT_DOUBLE_EQ(s.engine.e_grain, 0.91);
      EXPECT_DOUBLE_EQ(s.engine.e_base, 0.91);
      EXPECT_DOUBLE_EQ(s.engine.e_inner, 0.35);
      EXPECT_DOUBLE_EQ(s.engine.e_outer, 1.2);    // walls that inject energy are accepted
    }
  }

  TEST(Scene, OverridesTakeYamlValuesAndCreateMissingKeys)
  {
    const auto dir = scratch_dir();
    const std::string path = write_text(dir + "/scene.yaml", small_scene());
    const Scene s =
        load_scene(path, {parse_override("domain.inner_radius={sigma: 4}"),
                          parse_override("domain.lid={sigma: 30}"),
                          parse_override("drive.shape=sine"), parse_override("drive.phase=1.5"),
                          parse_override("tc=2e-6"), parse_override("binning.band=[0.01, 0.02]")});
    EXPECT_DOUBLE_EQ(s.engine.geometry.inner_radius(), 4.0 * kSigma);
    EXPECT_DOUBLE_EQ(s.engine.lid_height, 30.0 * kSigma);
    EXPECT_EQ(s.engine.drive.shape(), DriveShape::Sine);
    EXPECT_DOUBLE_EQ(s.engine.drive.phase(), 1.5);
    EXPECT_DOUBLE_EQ(s.engine.tc, 2e-6);
    EXPECT_DOUBLE_EQ(s.binning.band_lo, 0.01);
    EXPECT_DOUBLE_EQ(s.binning.band_hi, 0.02);
  }

  TEST(Scene, DensityGivesTheMassOfASphere)
  {
    const auto dir = scratch_dir();
    const std::string path =
        write_text(dir + "/scene.yaml", edited_scene({{"mass:", "density: 2500"}}));
    const Scene s = load_scene(path);
    EXPECT_DOUBLE_EQ(s.engine.mass, 2500.0 * M_PI * std::pow(kSigma, 3) / 6.0);
    EXPECT_DOUBLE_EQ(s.density(), 2500.0);
  }

  TEST(Scene, OutputPathsAreRelativeToTheOutputDirectoryAndNoneDisablesOne)
  {
    const auto dir = scratch_dir();
    const std::string path = write_text(dir + "/scene.yaml", small_scene());
    const Scene s = load_scene(path, {parse_override("output.directory=" + dir + "/out"),
                                      parse_override("output.snapshot=none"),
                                      parse_override("output.log=/tmp/elsewhere.log")});
    EXPECT_EQ(s.output.fields, dir + "/out/fields.txt");
    EXPECT_EQ(s.output.data_file, dir + "/out/final.data");
    EXPECT_EQ(s.output.snapshot, "");
    EXPECT_EQ(s.output.log, "/tmp/elsewhere.log");
  }

  TEST(Scene, BinningMirrorsComputeAnnulusBin)
  {
    const Scene s =
        load_scene(scene_file("monolayer.yaml"), {parse_override("binning.weighting=overlap"),
                                                  parse_override("binning.sectors=16")});
    const GridSpec g = field_grid(s);
    EXPECT_DOUBLE_EQ(g.r_lo, 0.0175);
    EXPECT_DOUBLE_EQ(g.r_hi, 0.0725);
    EXPECT_DOUBLE_EQ(g.z_lo, 0.0);
    EXPECT_DOUBLE_EQ(g.z_hi, 10.0 * kSigma);
    EXPECT_EQ(g.nr, 22);    // 55 mm in widths of 0.5 sigma
    EXPECT_EQ(g.nz, 20);
    EXPECT_EQ(g.ntheta, 16);
    const FieldFileSettings f = field_file_settings(s);
    EXPECT_EQ(f.source, "annulus-edmd");
    EXPECT_TRUE(f.reduced);
    EXPECT_TRUE(f.overlap_weighting);
    EXPECT_EQ(f.samples_per_block, 500);
    EXPECT_DOUBLE_EQ(f.band_lo, 2.5 * kSigma);    // the study's band above the base
    EXPECT_DOUBLE_EQ(f.band_hi, 5.0 * kSigma);
    EXPECT_DOUBLE_EQ(f.inner_restitution, 0.79);
    EXPECT_DOUBLE_EQ(f.outer_restitution, 0.79);
    EXPECT_DOUBLE_EQ(f.inner_radius, 0.0175);
    EXPECT_DOUBLE_EQ(f.diameter, kSigma);
    EXPECT_DOUBLE_EQ(f.mass, kMass);
    EXPECT_DOUBLE_EQ(f.gravity, 9.81);
  }

  TEST(Scene, PeriodicBoxTakesTheCountFromThePackingFraction)
  {
    const auto dir = scratch_dir();
    const std::string path = write_text(dir + "/box.yaml", R"(grains:
  diameter: 0.001
  mass: 1.0e-6
  packing_fraction: 0.2
domain:
  type: box
  box: [{sigma: 10}, {sigma: 12}, 0.014]
restitution:
  grain: 0.9
initial:
  velocity_sd: 0.01
run:
  averaging: 1.0
)");
    const Scene s = load_scene(path);
    EXPECT_EQ(s.engine.domain, Domain::PeriodicBox);
    EXPECT_DOUBLE_EQ(s.engine.gravity, 0.0);
    EXPECT_DOUBLE_EQ(s.engine.box[0], 0.01);
    EXPECT_DOUBLE_EQ(s.engine.box[1], 0.012);
    EXPECT_DOUBLE_EQ(s.engine.box[2], 0.014);
    const double volume = 0.01 * 0.012 * 0.014, grain = M_PI * 1e-9 / 6.0;
    EXPECT_EQ(s.grains, static_cast<std::size_t>(std::llround(0.2 * volume / grain)));
    EXPECT_EQ(s.output.fields, "");    // no cylindrical fields in a box
  }

  TEST(CommandLine, SetMayPrecedeTheSceneAndDedicatedOptionsWin)
  {
    const auto dir = scratch_dir();
    const ProgramResult r =
        run({"--set", "seed=5", "--set", "drive.frequency=40", scene_file("monolayer.yaml"),
             "--seed", "6", "--check", "-o", dir});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find(" seed 6\n"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find(" frequency 40 Hz"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("check: the scene and its initial state are valid"), std::string::npos);
    EXPECT_TRUE(std::filesystem::is_empty(dir));    // --check writes nothing
  }

  TEST(CommandLine, HelpListsTheOptions)
  {
    const ProgramResult r = run({"--help"});
    EXPECT_EQ(r.status, 0);
    for (const char *option :
         {"--set", "--seed", "--output-dir", "--restart", "--quiet", "--check"})
      EXPECT_NE(r.out.find(option), std::string::npos) << option;
  }

}    // namespace
}    // namespace annulus::edmd::app::testing
