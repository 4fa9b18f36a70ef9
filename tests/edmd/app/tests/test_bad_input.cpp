// Malformed scenes, data files, snapshots and command lines: each must end
// with a non-zero status and one clear message naming where the offending
// key or value is, what is wrong and the value itself.
#include "data_file.h"
#include "placement.h"
#include "scene.h"
#include "test_util.h"

#include <cstdio>
#include <cstdlib>
#include <sys/wait.h>

namespace annulus::edmd::app::testing {
namespace {

  struct BadScene {
    std::string name;
    std::vector<Edit> edits;
    std::vector<std::string> expected;    // substrings of the message
  };

  void PrintTo(const BadScene &c, std::ostream *os)
  {
    *os << c.name;
  }

  class BadSceneTest : public ::testing::TestWithParam<BadScene> {};

  TEST_P(BadSceneTest, FailsWithAClearMessage)
  {
    const auto dir = scratch_dir();
    const std::string scene = write_text(dir + "/scene.yaml", edited_scene(GetParam().edits));
    const ProgramResult r = run({scene, "--check", "-o", dir});
    EXPECT_EQ(r.status, 1);
    EXPECT_EQ(r.err.rfind("annulus-edmd: error: ", 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    for (const auto &text : GetParam().expected)
      EXPECT_NE(r.err.find(text), std::string::npos) << "'" << text << "' not in: " << r.err;
  }

  // Lines of small_scene(): 2 diameter, 4 count, 7 inner_radius,
  // 8 outer_radius, 10 shape, 11 amplitude, 17 outer, 18 seed, 20 height,
  // 27 block.
  INSTANTIATE_TEST_SUITE_P(
      Scenes, BadSceneTest,
      ::testing::Values(
          BadScene{
              "unknown_top_key", {{"seed:", "sead: 7"}}, {"scene.yaml:18:", "unknown key sead"}},
          BadScene{"unknown_nested_key",
                   {{"amplitude:", "amplitud: 1.12e-3"}},
                   {"scene.yaml:11:", "unknown key drive.amplitud", "known keys of drive"}},
          BadScene{"count_not_a_number",
                   {{"count:", "count: many"}},
                   {"scene.yaml:4:", "grains.count must be a whole number", "(got 'many')"}},
          BadScene{"count_fractional",
                   {{"count:", "count: 50.5"}},
                   {"grains.count must be a whole number", "(got '50.5')"}},
          BadScene{
              "count_zero", {{"count:", "count: 0"}}, {"grains.count must be from 1", "(got '0')"}},
          BadScene{"count_too_many_to_place",
                   {{"count:", "count: 100000"}},
                   {"scene.yaml:4:", "grains.count is too many to place", "(got '100000')"}},
          BadScene{"negative_diameter",
                   {{"diameter:", "diameter: -0.005"}},
                   {"scene.yaml:2:", "grains.diameter must be > 0", "(got '-0.005')"}},
          BadScene{"negative_restitution",
                   {{"outer:", "outer: -0.1"}},
                   {"scene.yaml:17:", "restitution.outer must be >= 0", "(got '-0.1')"}},
          BadScene{"outer_radius_within_a_sigma",
                   {{"outer_radius:", "outer_radius: {sigma: 4.4}"}},
                   {"scene.yaml:8:", "domain.outer_radius must exceed inner_radius + sigma",
                    "(got {sigma: 4.4})"}},
          BadScene{
              "bad_drive_shape",
              {{"shape:", "shape: square"}},
              {"scene.yaml:10:", "drive.shape must be sawtooth, ramp or sine", "(got 'square')"}},
          BadScene{"missing_data_file",
                   {{"height:", "data_file: nowhere.data"}, {"velocity_sd:", "# from the file"}},
                   {"scene.yaml:20:", "initial.data_file names no readable file", "nowhere.data"}},
          BadScene{"section_not_a_mapping",
                   {{"grains:", "grains: 5"}, {"diameter:", "#"}, {"mass:", "#"}, {"count:", "#"}},
                   {"scene.yaml:1:", "grains must be a mapping", "(got '5')"}},
          BadScene{
              "mass_and_density",
              {{"mass:", "mass: 1.874e-4\n  density: 2500"}},
              {"scene.yaml:4:", "grains.density cannot be given with grains.mass", "(got '2500')"}},
          BadScene{"unknown_unit",
                   {{"inner_radius:", "inner_radius: {diameters: 3.5}"}},
                   {"scene.yaml:7:", "domain.inner_radius has an unknown unit 'diameters'"}},
          BadScene{
              "lid_below_the_stroke",
              {{"type: annulus", "type: annulus\n  lid: 0.001"}},
              {"scene.yaml:7:", "domain.lid must be at least one sigma above", "(got '0.001')"}},
          BadScene{"missing_sample_interval",
                   {{"sample_interval:", "# none"}},
                   {"missing key run.sample_interval"}},
          BadScene{"inverted_height",
                   {{"height:", "height: [{sigma: 4}, {sigma: 1}]"}},
                   {"scene.yaml:20:", "initial.height needs from < to"}},
          BadScene{"bad_weighting",
                   {{"block:", "weighting: middle"}},
                   {"scene.yaml:27:", "binning.weighting must be centre, center or overlap",
                    "(got 'middle')"}},
          BadScene{"significance_in_binning",
                   {{"block:", "significance: 5"}},
                   {"scene.yaml:27:", "binning.significance is now a key of the rolls section",
                    "(got '5')"}},
          BadScene{"rolls_height_fraction_above_one",
                   {{"seed:", "seed: 7\nrolls: {height_fraction: 2}"}},
                   {"scene.yaml:19:", "rolls.height_fraction must be in (0, 1], got 2"}},
          BadScene{"rolls_flux_fraction_negative",
                   {{"seed:", "seed: 7\nrolls: {flux_fraction: -0.2}"}},
                   {"scene.yaml:19:", "rolls.flux_fraction must be in [0, 1), got -0.2"}},
          BadScene{"rolls_significance_not_a_number",
                   {{"seed:", "seed: 7\nrolls: {significance: many}"}},
                   {"scene.yaml:19:", "rolls.significance must be a number", "(got 'many')"}},
          BadScene{"rolls_wall_band_too_wide",
                   {{"seed:", "seed: 7\nrolls: {wall_band: 8}"}},
                   {"scene.yaml:19:", "rolls.wall_band 8 (grain diameters; 16 bins",
                    "wider than half the grid's radial range (22 bins)"}},
          BadScene{"rolls_unknown_key",
                   {{"seed:", "seed: 7\nrolls: {order: 1}"}},
                   {"scene.yaml:19:", "unknown key rolls.order",
                    "known keys of rolls: wall_band, bulk_fraction, height_fraction"}},
          BadScene{"zero_sectors",
                   {{"block:", "sectors: 0"}},
                   {"scene.yaml:27:", "binning.sectors must be from 1 to 100000", "(got '0')"}},
          BadScene{"negative_tc",
                   {{"seed:", "tc: -1e-5"}},
                   {"scene.yaml:18:", "tc must be >= 0", "(got '-1e-5')"}},
          BadScene{"annulus_keys_in_a_box",
                   {{"type: annulus", "type: box"}},
                   {"scene.yaml:7:", "unknown key domain.inner_radius",
                    "known keys of domain: type, box"}},
          BadScene{
              "periods_without_drive",
              {{"amplitude:", "amplitude: 0"}, {"equilibration:", "equilibration: {periods: 1}"}},
              {"scene.yaml:23:", "run.equilibration in periods needs a drive with amplitude > 0"}},
          BadScene{
              "yaml_syntax", {{"count:", "count: [1, 2"}}, {"scene.yaml:", "YAML syntax error"}},
          BadScene{"restitution_not_a_number",
                   {{"grain:", "grain: yes"}},
                   {"scene.yaml:14:", "restitution.grain must be a number", "(got 'yes')"}},
          BadScene{"infinite_frequency",
                   {{"frequency:", "frequency: .inf"}},
                   {"scene.yaml:12:", "drive.frequency must be a finite number", "(got '.inf')"}},
          BadScene{"packing_fraction_in_the_annulus",
                   {{"count:", "packing_fraction: 0.1"}},
                   {"scene.yaml:4:", "grains.packing_fraction is not allowed in the annulus"}}),
      [](const ::testing::TestParamInfo<BadScene> &info) { return info.param.name; });

  struct BadCommand {
    std::string name;
    std::vector<std::string> args;    // after the scene file; "SCENE" is replaced by its path
    int status;
    std::vector<std::string> expected;
  };

  void PrintTo(const BadCommand &c, std::ostream *os)
  {
    *os << c.name;
  }

  class BadCommandTest : public ::testing::TestWithParam<BadCommand> {};

  TEST_P(BadCommandTest, FailsWithAClearMessage)
  {
    const auto dir = scratch_dir();
    const std::string scene = write_text(dir + "/scene.yaml", small_scene());
    std::vector<std::string> args;
    for (const auto &a : GetParam().args)
      args.push_back(a == "SCENE" ? scene : a.rfind("DIR/", 0) == 0 ? dir + a.substr(3) : a);
    const ProgramResult r = run(args);
    EXPECT_EQ(r.status, GetParam().status) << r.err;
    EXPECT_EQ(r.err.rfind("annulus-edmd: error: ", 0), 0u) << r.err;
    for (const auto &text : GetParam().expected)
      EXPECT_NE(r.err.find(text), std::string::npos) << "'" << text << "' not in: " << r.err;
  }

  INSTANTIATE_TEST_SUITE_P(
      CommandLines, BadCommandTest,
      ::testing::Values(
          BadCommand{"set_out_of_range",
                     {"SCENE", "--check", "--set", "drive.frequency=-50"},
                     1,
                     {"--set drive.frequency=-50: drive.frequency must be > 0", "(got '-50')"}},
          BadCommand{"set_without_value",
                     {"SCENE", "--check", "--set", "noequals"},
                     1,
                     {"--set noequals: needs KEY=VALUE"}},
          BadCommand{"set_below_a_scalar",
                     {"SCENE", "--check", "--set", "seed.x=1"},
                     1,
                     {"--set seed.x=1: seed is not a mapping"}},
          BadCommand{"set_unknown_key",
                     {"SCENE", "--check", "--set", "drive.amplitud=1"},
                     1,
                     {"--set drive.amplitud=1: unknown key drive.amplitud"}},
          BadCommand{"set_bad_yaml",
                     {"SCENE", "--check", "--set", "initial.height=[1, 2"},
                     1,
                     {"--set initial.height=[1, 2: the value is not valid YAML"}},
          BadCommand{"seed_negative",
                     {"SCENE", "--check", "--seed", "-3"},
                     1,
                     {"--seed -3: seed must be from 0", "(got '-3')"}},
          BadCommand{"seed_not_a_number",
                     {"SCENE", "--check", "--seed", "abc"},
                     1,
                     {"--seed abc: seed must be a whole number", "(got 'abc')"}},
          BadCommand{"unknown_option", {"SCENE", "--frobnicate"}, 2, {"--frobnicate"}},
          BadCommand{"no_scene", {}, 2, {"scene is required"}},
          BadCommand{"missing_scene_file",
                     {"DIR/nowhere.yaml"},
                     1,
                     {"nowhere.yaml: cannot open the scene file"}},
          BadCommand{"missing_snapshot",
                     {"SCENE", "--restart", "DIR/nowhere.snapshot"},
                     1,
                     {"nowhere.snapshot: cannot open the snapshot file"}}),
      [](const ::testing::TestParamInfo<BadCommand> &info) { return info.param.name; });

  // Data files and snapshots that parse as scenes but hold bad states.
  class BadStateTest : public ::testing::Test {
   protected:
    void SetUp() override
    {
      dir = scratch_dir();
      scene_path = write_text(dir + "/scene.yaml", small_scene());
      scene = load_scene(scene_path);
      grains = place_grains(scene);
    }
    ProgramResult run_with_data(const std::string &text)
    {
      write_text(dir + "/state.data", text);
      const std::string with_data =
          edited_scene({{"height:", "data_file: state.data"}, {"velocity_sd:", "# from the file"}});
      return run({write_text(dir + "/scene.yaml", with_data), "--check"});
    }
    std::string data_text()
    {
      write_data_file(dir + "/good.data", scene.engine, grains, 0.0);
      return read_text(dir + "/good.data");
    }
    std::string dir, scene_path;
    Scene scene;
    std::vector<ParticleState> grains;
  };

  TEST_F(BadStateTest, OverlappingGrainsInADataFileAreRejected)
  {
    grains[1].x = grains[0].x + 0.5 * scene.engine.diameter;
    grains[1].y = grains[0].y;
    grains[1].z = grains[0].z;
    const ProgramResult r = run_with_data(data_text());
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("state.data: the engine rejects the initial state"), std::string::npos)
        << r.err;
  }

  TEST_F(BadStateTest, AGrainOutsideTheAnnulusIsRejected)
  {
    grains[3].x = scene.engine.outer_radius;
    grains[3].y = 0.0;
    const ProgramResult r = run_with_data(data_text());
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("state.data: the engine rejects the initial state"), std::string::npos)
        << r.err;
  }

  TEST_F(BadStateTest, AShortAtomsLineNamesItsLine)
  {
    std::string text = data_text();
    const auto atoms = text.find("Atoms # sphere\n\n") + std::string("Atoms # sphere\n\n").size();
    text.insert(atoms, "99 1 0.005 2863\n");
    const ProgramResult r = run_with_data(text);
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("state.data:12: an atom_style sphere line is"), std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("(got '99 1 0.005 2863')"), std::string::npos) << r.err;
  }

  TEST_F(BadStateTest, AnotherGrainDiameterIsRejected)
  {
    EngineConfig bigger = scene.engine;
    bigger.diameter *= 1.01;
    write_data_file(dir + "/big.data", bigger, grains, 0.0);
    const ProgramResult r = run_with_data(read_text(dir + "/big.data"));
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("atom 1 (in ID order) has diameter 0.00505"), std::string::npos) << r.err;
  }

  TEST_F(BadStateTest, ASnapshotOfAnotherFormatIsRejected)
  {
    write_text(dir + "/bad.snapshot", "annulus-edmd snapshot 0\ntime 0\n");
    const ProgramResult r = run({scene_path, "--restart", dir + "/bad.snapshot"});
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("bad.snapshot:1: not an annulus-edmd snapshot of format 1"),
              std::string::npos)
        << r.err;
  }

  // The program itself (not only run_program) exits non-zero with the message.
  TEST(Executable, ReportsAnErrorAndExitsNonZero)
  {
    const auto dir = scratch_dir();
    const std::string scene =
        write_text(dir + "/scene.yaml", edited_scene({{"shape:", "shape: square"}}));
    const std::string command =
        std::string(ANNULUS_EDMD_EXECUTABLE) + " " + scene + " --check 2>" + dir + "/stderr";
    const int status = std::system(command.c_str());
    EXPECT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 1);
    EXPECT_NE(read_text(dir + "/stderr").find("drive.shape must be sawtooth, ramp or sine"),
              std::string::npos);
  }

}    // namespace
}    // namespace annulus::edmd::app::testing
