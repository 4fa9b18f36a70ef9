// Malformed scenes, data files, snapshots and command lines: each must end
// with a non-zero status and one clear message naming where the offending
// key or value is, what is wrong and the value itself.
#include "data_file.h"
#include "placement.h"
#include "scene.h"
#include "test_util.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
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
          BadScene{"negative_friction",
                   {{"seed:", "friction: {grain: {mu: -0.1, beta0: 0.2}}"}},
                   {"scene.yaml:18:", "friction.grain.mu must be >= 0", "(got '-0.1')"}},
          BadScene{"tangential_restitution_above_one",
                   {{"seed:", "friction: {outer: {mu: 0.1, beta0: 1.2}}"}},
                   {"scene.yaml:18:", "friction.outer.beta0 must lie in [-1, 1]", "(got '1.2')"}},
          BadScene{"tangential_restitution_below_minus_one",
                   {{"seed:", "friction: {base: {mu: 0.1, beta0: -1.5}}"}},
                   {"friction.base.beta0 must lie in [-1, 1]", "(got '-1.5')"}},
          BadScene{"friction_without_tangential_restitution",
                   {{"seed:", "friction: {grain: {mu: 0.1}}"}},
                   {"missing key friction.grain.beta0"}},
          BadScene{"friction_of_an_unknown_contact",
                   {{"seed:", "friction: {wall: {mu: 0.1, beta0: 0.2}}"}},
                   {"scene.yaml:18:", "unknown key friction.wall"}},
          BadScene{"rotation_without_inertia",
                   {{"count:", "count: 4\n  inertia: 0"},
                    {"seed:", "friction: {grain: {mu: 0.1, beta0: 0.2}}"}},
                   {"grains.inertia must be > 0: friction turns the grains", "(got '0')"}},
          BadScene{"restitution_not_a_number",
                   {{"grain:", "grain: yes"}},
                   {"scene.yaml:14:", "restitution.grain must be a number", "(got 'yes')"}},
          BadScene{"infinite_frequency",
                   {{"frequency:", "frequency: .inf"}},
                   {"scene.yaml:12:", "drive.frequency must be a finite number", "(got '.inf')"}},
          BadScene{"packing_fraction_in_the_annulus",
                   {{"count:", "packing_fraction: 0.1"}},
                   {"scene.yaml:4:", "grains.packing_fraction is not allowed in the annulus"}},
          // Issue 15, item 7: unbounded outputs (a negative sample count and
          // exit 0; a run that never ends; a log of 52 MB in 10 s).
          BadScene{"sample_interval_tiny",
                   {{"sample_interval:", "sample_interval: 1e-300"}},
                   {"scene.yaml:25:", "run.sample_interval gives 4e+298 samples over run.averaging",
                    "more than 100000000", "(got '1e-300')"}},
          BadScene{"averaging_never_ends",
                   {{"averaging:", "averaging: 1e300"}},
                   {"scene.yaml:24:", "run.averaging makes the run end at t = 1e+300 s",
                    "later than 10^6 sigma/v_ref", "(got '1e300')"}},
          BadScene{"equilibration_never_ends",
                   {{"equilibration:", "equilibration: 1e7"}},
                   {"scene.yaml:23:", "run.equilibration makes the run end at t = 10000000",
                    "(got '1e7')"}},
          BadScene{
              "log_interval_tiny",
              {{"log_interval:", "log_interval: 1e-9"}},
              {"scene.yaml:29:", "output.log_interval gives 60000000 log rows up to t = 0.06 s",
               "more than 1000000", "(got '1e-9')"}},
          BadScene{"snapshot_interval_tiny",
                   {{"log_interval:", "log_interval: 0.02\n  snapshot_interval: 1e-12"}},
                   {"scene.yaml:30:", "output.snapshot_interval gives 6e+10 snapshots",
                    "more than 100000", "(got '1e-12')"}},
          BadScene{
              "snapshot_interval_without_snapshot",
              {{"log_interval:",
                "log_interval: 0.02\n  snapshot: none\n  snapshot_interval: 0.01"}},
              {"scene.yaml:31:", "output.snapshot_interval needs output.snapshot", "(got '0.01')"}},
          BadScene{
              "snapshot_interval_not_a_time",
              {{"log_interval:", "log_interval: 0.02\n  snapshot_interval: often"}},
              {"scene.yaml:30:", "output.snapshot_interval must be a number", "(got 'often')"}},
          // Issue 15, item 11: the bin count overflowed its int (and --check
          // passed the scene).
          BadScene{"radial_bins_overflow",
                   {{"block:", "dr: 1e-30"}},
                   {"scene.yaml:27:", "binning.dr (in sigma) gives no usable radial bins",
                    "more than the 10000000 allowed", "(got '1e-30')"}},
          BadScene{"height_bins_overflow",
                   {{"block:", "dz: 1e-300"}},
                   {"scene.yaml:27:", "binning.dz (in sigma) gives no usable height bins",
                    "(got '1e-300')"}},
          // Issue 15, item 13: duplicate keys were accepted, the first one
          // winning; a huge domain gave std::bad_alloc.
          BadScene{"duplicate_top_key",
                   {{"seed:", "seed: 7\nseed: 8"}},
                   {"scene.yaml:19:", "duplicate key seed (given first at line 18", "(got '8')"}},
          BadScene{"duplicate_nested_key",
                   {{"amplitude:", "amplitude: 1.12e-3\n  amplitude: 2e-3"}},
                   {"scene.yaml:12:", "duplicate key drive.amplitude (given first at line 11",
                    "(got '2e-3')"}},
          BadScene{"duplicate_section",
                   {{"seed:", "seed: 7\nrun: {averaging: 1}"}},
                   {"scene.yaml:23:", "duplicate key run (given first at line 19",
                    "(got {equilibration: 0.02, averaging: 0.04, sample_interval: 0.002})"}},
          BadScene{"duplicate_key_in_a_flow_mapping",
                   {{"height:", "height: [{sigma: 0.5, sigma: 1}, {sigma: 4}]"}},
                   {"scene.yaml:20:", "duplicate key initial.height[0].sigma", "(got '1')"}},
          BadScene{"domain_too_large_for_the_memory",
                   {{"outer_radius:", "outer_radius: 1000"}, {"log_interval:", "fields: none"}},
                   {"scene.yaml:8:", "domain.outer_radius (the domain's size) would need about",
                    "of memory", "this machine has", "(got '1000')"}}),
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
                     {"nowhere.snapshot: cannot open the snapshot file"}},
          // Issue 15, item 13.
          BadCommand{"duplicate_key_in_a_set_value",
                     {"SCENE", "--check", "--set",
                      "drive={shape: sine, amplitude: 1e-3, amplitude: 2e-3, frequency: 50}"},
                     1,
                     {"--set drive={shape: sine, amplitude: 1e-3, amplitude: 2e-3, frequency: 50}: "
                      "duplicate key drive.amplitude",
                      "(got '2e-3')"}},
          // Issue 15, item 7.
          BadCommand{
              "set_averaging_never_ends",
              {"SCENE", "--check", "--set", "run.averaging=1e300"},
              1,
              {"--set run.averaging=1e300: run.averaging makes the run end at t = 1e+300 s"}}),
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
    grains[3].x = scene.engine.geometry.outer_radius();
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

  // Issue 15, item 13: a snapshot of another scene (other grains) or with a
  // collision in the future was taken; a huge count allocated gigabytes.
  // Each is refused, naming the snapshot's line and the value.
  class BadSnapshotTest : public BadStateTest {
   protected:
    // A tallies line of format 1 or 2: 8 counts (events, the collisions of
    // each kind, cell crossings, TC-elastic), 7 energies.
    static constexpr const char *kFormatTwoTallies =
        "tallies 1000 300 40 5 6 0 600 7 0x1p-10 0x1p-12 0x1p-13 0 0x1p-14 0 0x1p-20";
    // The lines of a format-4 snapshot as format 2 wrote them: the tallies
    // line of kFormatTwoTallies, no window_tallies line, no spins.
    static std::vector<std::string> as_format_two(std::vector<std::string> lines)
    {
      lines[0] = "annulus-edmd snapshot 2";
      std::vector<std::string> out;
      std::size_t particles = 0;
      for (const std::string &line : lines) {
        if (line.rfind("window_tallies ", 0) == 0) continue;
        if (particles > 0) {
          --particles;
          std::string kept = line;
          for (int k = 0; k < 3; ++k) kept.resize(kept.rfind(' '));
          out.push_back(kept);
          continue;
        }
        if (line.rfind("particles ", 0) == 0) particles = std::stoul(line.substr(10));
        out.push_back(line.rfind("tallies ", 0) == 0 ? std::string(kFormatTwoTallies) : line);
      }
      return out;
    }
    // The snapshot of the small scene at t = 0.03 s, its lines.
    std::vector<std::string> snapshot_lines()
    {
      EXPECT_EQ(run({scene_path, "-q", "-o", dir + "/first", "--set", "run.averaging=0.01"}).status,
                0);
      return lines_of(dir + "/first/final.snapshot");
    }
    // The small scene restarted from the lines (with --set options).
    ProgramResult restart(const std::vector<std::string> &lines,
                          std::vector<std::string> options = {})
    {
      std::string text;
      for (const auto &l : lines) text += l + "\n";
      write_text(dir + "/edited.snapshot", text);
      std::vector<std::string> args{scene_path, "--check", "--restart", dir + "/edited.snapshot"};
      args.insert(args.end(), options.begin(), options.end());
      return run(args);
    }
    void expect_refused(const ProgramResult &r, const std::vector<std::string> &expected)
    {
      EXPECT_EQ(r.status, 1);
      EXPECT_EQ(r.err.rfind("annulus-edmd: error: ", 0), 0u) << r.err;
      EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
      for (const auto &text : expected)
        EXPECT_NE(r.err.find(text), std::string::npos) << "'" << text << "' not in: " << r.err;
    }
    // Word k of line n (1-based) replaced.
    static std::vector<std::string> with_word(std::vector<std::string> lines, int n, int k,
                                              const std::string &word)
    {
      std::istringstream in(lines[n - 1]);
      std::vector<std::string> words;
      for (std::string w; in >> w;) words.push_back(w);
      words.at(k) = word;
      std::string line;
      for (const auto &w : words) line += (line.empty() ? "" : " ") + w;
      lines[n - 1] = line;
      return lines;
    }
  };

  TEST_F(BadSnapshotTest, TheSnapshotItselfIsAccepted)
  {
    const ProgramResult r = restart(snapshot_lines());
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("# restart: from " + dir + "/edited.snapshot at t = 0.03 s"),
              std::string::npos)
        << r.out;
  }

  TEST_F(BadSnapshotTest, AnotherDiameterIsRefused)
  {
    expect_refused(restart(snapshot_lines(), {"--set", "grains.diameter=0.0049"}),
                   {"edited.snapshot:2: the snapshot's grains have diameter 0.005 m, the scene's "
                    "grains.diameter (--set grains.diameter=0.0049) differs",
                    "a snapshot continues the scene that wrote it",
                    "(got '0x1.47ae147ae147bp-8')"});
  }

  TEST_F(BadSnapshotTest, AnotherMassIsRefused)
  {
    expect_refused(restart(snapshot_lines(), {"--set", "grains.mass=2e-4"}),
                   {"edited.snapshot:2: the snapshot's grains have mass 0.0001874 kg, the scene's "
                    "grains.mass (--set grains.mass=2e-4) differs"});
  }

  TEST_F(BadSnapshotTest, ABoxIsNotAnAnnulus)
  {
    expect_refused(restart(with_word(snapshot_lines(), 2, 1, "box")),
                   {"edited.snapshot:2: the snapshot is of a periodic box, the scene's domain.type",
                    "(got 'box')"});
  }

  TEST_F(BadSnapshotTest, ACollisionInTheFutureIsRefused)
  {
    // Particle 3's last collision at t = 1024 s, after the snapshot's 0.03 s.
    expect_refused(restart(with_word(snapshot_lines(), 10, 7, "0x1p+10")),
                   {"edited.snapshot:10: particle 3: its last collision, at 1024 s, is after the "
                    "snapshot time 0.03 s",
                    "(got '0x1p+10')"});
  }

  TEST_F(BadSnapshotTest, ALocalClockInTheFutureIsRefused)
  {
    expect_refused(
        restart(with_word(snapshot_lines(), 7, 6, "0x1p+0")),
        {"edited.snapshot:7: particle 0: its local clock 1 s is after the snapshot time"});
  }

  TEST_F(BadSnapshotTest, ANonFinitePositionIsRefused)
  {
    expect_refused(
        restart(with_word(snapshot_lines(), 8, 0, "nan")),
        {"edited.snapshot:8: a position, velocity or local clock must be finite", "(got 'nan')"});
  }

  TEST_F(BadSnapshotTest, AHugeCountIsRefusedBeforeAllocating)
  {
    expect_refused(
        restart(with_word(snapshot_lines(), 6, 1, "1000000000000")),
        {"edited.snapshot:6: the count must be at most 100000000", "(got '1000000000000')"});
  }

  TEST_F(BadSnapshotTest, ALargeCountOfAShortFileFailsWithoutAllocating)
  {
    // 10^8 grains announced, 50 given: the reading fails at line 57 having
    // allocated for the lines read (a reservation of at most 2^20).
    expect_refused(restart(with_word(snapshot_lines(), 6, 1, "100000000")),
                   {"edited.snapshot:", "expected a number (got 'fields')"});
  }

  TEST_F(BadSnapshotTest, AnotherGrainCountIsRefused)
  {
    auto lines = snapshot_lines();
    lines = with_word(lines, 6, 1, "49");
    lines.erase(lines.begin() + 6);    // particle 0
    expect_refused(restart(lines), {"the snapshot holds 49 grains, the scene 50 (grains.count)"});
  }

  // Format 1, written by earlier versions (no grains line, no fields): read,
  // and the log says what it cannot check.
  TEST_F(BadSnapshotTest, AFormatOneSnapshotIsStillRead)
  {
    auto lines = as_format_two(snapshot_lines());
    lines[0] = "annulus-edmd snapshot 1";
    lines.erase(lines.begin() + 1);    // the grains line
    while (lines.back().rfind("0x", 0) != 0 && lines.back().rfind("-0x", 0) != 0) lines.pop_back();
    const ProgramResult r = restart(lines);
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("a snapshot of format 1: its grains are not checked"), std::string::npos)
        << r.out;
  }

  // Format 2 (tallies without the impact statistics): read; the
  // statistics of the contacts lines start at the restart.
  TEST_F(BadSnapshotTest, AFormatTwoSnapshotIsStillRead)
  {
    const auto lines = as_format_two(snapshot_lines());
    ASSERT_EQ(lines[3], kFormatTwoTallies);
    EXPECT_EQ(restart(lines).status, 0);
    const ProgramResult r = run({scene_path, "-o", dir + "/second", "--restart",
                                 dir + "/edited.snapshot", "--set", "run.averaging=0.02"});
    ASSERT_EQ(r.status, 0) << r.err;
    // The collisions continue from the file's (40 at the base); the
    // restitutions met are those of the impacts after the restart alone
    // (the file's dissipation, made up, would give another value).
    const std::string log = read_text(dir + "/second/log.edmd");
    const std::size_t base = log.find("# contacts base: collisions ");
    ASSERT_NE(base, std::string::npos) << log;
    const std::string line = log.substr(base, log.find('\n', base) - base);
    EXPECT_GT(std::stoul(line.substr(std::strlen("# contacts base: collisions "))), 40u) << line;
    EXPECT_NE(line.find(" e_energy 0.91 e_collision 0.91"), std::string::npos) << line;
  }

  TEST_F(BadStateTest, AHugeAtomCountIsRefusedBeforeAllocating)
  {
    std::string text = data_text();
    text.replace(text.find("50 atoms"), 8, "1000000000000 atoms");
    const ProgramResult r = run_with_data(text);
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("state.data:3: the number of atoms must be from 1 to 100000000 (got "
                         "'1000000000000')"),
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
