// Stress cases through the program (docs/annulus_edmd.rst, "Stress runs and
// failure modes"): a run the engine stops (collapse, runaway heating) exits
// with status 1 and one message naming the grains and the time; the log
// written until then is valid and ends with the failure; the end-of-run
// files are not written. Bad initial states name the grains.
#include "data_file.h"
#include "placement.h"
#include "run_log.h"
#include "scene.h"
#include "test_util.h"

#include <cmath>
#include <filesystem>

namespace annulus::edmd::app::testing {
namespace {

  std::size_t word_count(const std::string &line)
  {
    std::istringstream in(line);
    std::size_t n = 0;
    for (std::string w; in >> w;) ++n;
    return n;
  }

  bool contains(const std::string &text, const std::string &part)
  {
    return text.find(part) != std::string::npos;
  }

  // The log: every row complete, then the failure note, the contacts lines
  // and the end line.
  void expect_valid_log_ending_with(const std::string &path, const std::string &note)
  {
    const auto log = lines_of(path);
    const auto header = std::find(log.begin(), log.end(), std::string(RunLog::column_names()));
    ASSERT_NE(header, log.end());
    std::size_t rows = 0;
    for (auto it = header + 1; it != log.end(); ++it) {
      if ((*it)[0] == '#') continue;
      EXPECT_EQ(word_count(*it), word_count(*header)) << *it;
      ++rows;
    }
    EXPECT_GE(rows, 2u);
    ASSERT_GE(log.size(), 2u);
    // Between the failure note and the end line, the contacts lines alone.
    std::size_t note_line = log.size() - 2;
    while (note_line > 0 && log[note_line].rfind("# contacts ", 0) == 0) --note_line;
    EXPECT_LT(note_line, log.size() - 2);
    const std::string &stopped = log[note_line];
    EXPECT_EQ(stopped.rfind("# stopped: edmd engine: ", 0), 0u) << stopped;
    EXPECT_TRUE(contains(stopped, note)) << stopped;
    EXPECT_EQ(log.back().rfind("# end: ", 0), 0u) << log.back();
    EXPECT_TRUE(contains(log.back(), "energy balance residual ")) << log.back();
  }

  void expect_no_final_files(const std::string &dir)
  {
    for (const char *name : {"fields.txt", "final.snapshot", "final.data"})
      EXPECT_FALSE(std::filesystem::exists(dir + "/" + name)) << name;
  }

  // Grains settling on a static base without the TC model: the one that comes
  // to rest bounces ever faster (inelastic collapse) and the clock stalls at
  // about 0.3 s; the program stops there, naming it.
  TEST(StressRun, CollapseWithoutTcStopsWithAMessage)
  {
    const auto dir = scratch_dir();
    const std::string scene = write_text(dir + "/scene.yaml", small_scene());
    const ProgramResult r =
        run({scene, "-q", "-o", dir, "--set", "drive.amplitude=0", "--set", "tc=0", "--set",
             "run.equilibration=2", "--set", "output.equilibrated_data_file=equilibrated.data"});
    EXPECT_EQ(r.status, 1);
    EXPECT_EQ(r.err.rfind("annulus-edmd: error: edmd engine: the clock has stalled at t = ", 0), 0u)
        << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_TRUE(contains(r.err, "the grains colliding most: particle ")) << r.err;
    EXPECT_TRUE(contains(r.err, "inelastic collapse: the TC model is off (tc = 0)")) << r.err;
    EXPECT_TRUE(contains(r.err, "the log written so far stays valid")) << r.err;
    expect_valid_log_ending_with(dir + "/log.edmd", "inelastic collapse");
    expect_no_final_files(dir);
    EXPECT_FALSE(std::filesystem::exists(dir + "/equilibrated.data"));    // not reached
  }

  // The same with the TC model (the default): the run completes.
  TEST(StressRun, SameWithTcCompletes)
  {
    const auto dir = scratch_dir();
    const std::string scene = write_text(dir + "/scene.yaml", small_scene());
    const ProgramResult r = run({scene, "-q", "-o", dir, "--set", "drive.amplitude=0", "--set",
                                 "run.equilibration=1", "--set", "run.averaging=0"});
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(std::filesystem::exists(dir + "/final.snapshot"));
    const auto log = lines_of(dir + "/log.edmd");
    ASSERT_FALSE(log.empty());
    EXPECT_TRUE(contains(log.back(), "energy balance residual ")) << log.back();
  }

  // Walls at 1.5: the grains heat without bound; the program stops once a
  // grain passes 10^4 times the speed scale, naming it and the walls.
  TEST(StressRun, RunawayHeatingStopsWithAMessage)
  {
    const auto dir = scratch_dir();
    const std::string scene = write_text(dir + "/scene.yaml", small_scene());
    const ProgramResult r = run({scene, "-q", "-o", dir, "--set", "restitution.inner=1.5", "--set",
                                 "restitution.outer=1.5", "--set", "run.equilibration=5", "--set",
                                 "output.equilibrated_data_file=equilibrated.data", "--set",
                                 "output.log_interval=0.01"});
    EXPECT_EQ(r.status, 1);
    EXPECT_EQ(r.err.rfind("annulus-edmd: error: edmd engine: particle ", 0), 0u) << r.err;
    EXPECT_TRUE(contains(r.err, "faster than the speed limit")) << r.err;
    EXPECT_TRUE(
        contains(r.err, "runaway heating by the restitutions above 1 (inner 1.5, outer 1.5)"))
        << r.err;
    expect_valid_log_ending_with(dir + "/log.edmd", "runaway heating");
    expect_no_final_files(dir);
  }

  // Walls at 1.2 inject energy, which four layers dissipate (in 50 grains
  // they would not: the small scene runs away like the walls at 1.5): the run
  // completes with the balance closed (the end line's residual below 1e-11).
  TEST(StressRun, InjectingWallsCloseTheBalance)
  {
    const auto dir = scratch_dir();
    const ProgramResult r = run({scene_file("phase_map_four_layers.yaml"), "-q", "-o", dir, "--set",
                                 "restitution.inner=1.2", "--set", "restitution.outer=1.2", "--set",
                                 "run.equilibration=0.4", "--set", "run.averaging=0", "--set",
                                 "output.log_interval=0.1"});
    ASSERT_EQ(r.status, 0) << r.err;
    const auto log = lines_of(dir + "/log.edmd");
    const std::string key = "energy balance residual ";
    const auto at = log.back().find(key);
    ASSERT_NE(at, std::string::npos) << log.back();
    EXPECT_LT(std::fabs(std::stod(log.back().substr(at + key.size()))), 1e-11) << log.back();
  }

  // Initial states from a data file that the engine refuses: the message
  // names the grain (numbered from 0 in atom ID order) and what is wrong.
  class BadInitialState : public ::testing::Test {
   protected:
    void SetUp() override
    {
      dir = scratch_dir();
      scene = load_scene(write_text(dir + "/scene.yaml", small_scene()));
      grains = place_grains(scene);
    }
    ProgramResult run_from_data()
    {
      write_data_file(dir + "/state.data", scene.engine, grains, 0.0);
      const std::string with_data =
          edited_scene({{"height:", "data_file: state.data"}, {"velocity_sd:", "# from the file"}});
      return run({write_text(dir + "/with_data.yaml", with_data), "-q", "-o", dir});
    }
    void expect_rejected(const ProgramResult &r, const std::string &what)
    {
      EXPECT_EQ(r.status, 1);
      EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
      EXPECT_TRUE(contains(r.err, "state.data: the engine rejects the initial state: ")) << r.err;
      EXPECT_TRUE(contains(r.err, what)) << r.err;
      EXPECT_TRUE(contains(r.err, "(particles are numbered from 0 in order of atom ID)")) << r.err;
      EXPECT_FALSE(std::filesystem::exists(dir + "/log.edmd"));
    }
    std::string dir;
    Scene scene;
    std::vector<ParticleState> grains;
  };

  TEST_F(BadInitialState, OverlappingGrainsAreNamed)
  {
    grains[7] = grains[3];
    grains[7].x += 0.9 * scene.engine.diameter;
    expect_rejected(run_from_data(), "particle 3: overlaps particle 7 (distance ");
  }

  TEST_F(BadInitialState, AGrainBelowTheBaseIsNamed)
  {
    grains[5].z = -0.2 * scene.engine.diameter;
    expect_rejected(run_from_data(), "particle 5: at (");
    EXPECT_TRUE(contains(run_from_data().err, "overlaps or lies below the base"));
  }

  TEST_F(BadInitialState, AGrainInsideTheInnerWallIsNamed)
  {
    grains[9].x = 0.5 * scene.engine.geometry.inner_radius();
    grains[9].y = 0.0;
    expect_rejected(run_from_data(), "particle 9: at (");
    EXPECT_TRUE(contains(run_from_data().err, "overlaps or lies inside the inner wall"));
  }

}    // namespace
}    // namespace annulus::edmd::app::testing
