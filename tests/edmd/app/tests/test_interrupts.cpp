// Runs that stop before their end and are continued (issue 15, item 6):
// SIGTERM and SIGINT write a last snapshot, periodic snapshots survive a
// SIGKILL, the event limit writes one, and --restart from any of them ends
// with the files of the uninterrupted run, the field averages included (the
// snapshot carries the averaging window).
#include "scene.h"
#include "snapshot_file.h"
#include "test_util.h"

#include <cmath>
#include <csignal>
#include <cstring>

namespace annulus::edmd::app::testing {
namespace {

  const char *const kFieldFiles[] = {"fields.txt", "fields.txt.z", "fields.txt.r",
                                     "fields.txt.rolls", "fields.txt.blocks"};

  // The final files of two runs are the same: every field file and the data
  // file bitwise, the snapshot's state bitwise (its event count may differ
  // by the cell crossings a restart recounts).
  void expect_same_final_files(const std::string &a, const std::string &b, bool with_fields = true)
  {
    if (with_fields)
      for (const char *name : kFieldFiles) {
        SCOPED_TRACE(name);
        ASSERT_TRUE(std::filesystem::exists(a + "/" + name));
        EXPECT_TRUE(read_text(a + "/" + name) == read_text(b + "/" + name));
      }
    EXPECT_TRUE(read_text(a + "/final.data") == read_text(b + "/final.data"));
    const SnapshotFile x = read_snapshot_file(a + "/final.snapshot"),
                       y = read_snapshot_file(b + "/final.snapshot");
    EXPECT_EQ(x.state.time, y.state.time);
    ASSERT_EQ(x.state.particles.size(), y.state.particles.size());
    size_t differing = 0;
    for (size_t i = 0; i < x.state.particles.size(); i++)
      differing +=
          std::memcmp(&x.state.particles[i], &y.state.particles[i], sizeof(ParticleState)) != 0;
    EXPECT_EQ(differing, 0u);
    EXPECT_EQ(x.state.tallies.grain.collisions, y.state.tallies.grain.collisions);
    EXPECT_EQ(std::memcmp(&x.state.tallies.work_base, &y.state.tallies.work_base, sizeof(double)),
              0);
  }

  // The four-layer showcase for 1.8 s with 15 blocks of samples: about a
  // second of the program's time, long enough to be stopped in the middle.
  std::vector<std::string> showcase(const std::string &output, std::vector<std::string> more = {})
  {
    std::vector<std::string> args{scene_file("showcase_A.yaml"),
                                  "-q",
                                  "-o",
                                  output,
                                  "--set",
                                  "run.equilibration=0.3",
                                  "--set",
                                  "run.averaging=1.5",
                                  "--set",
                                  "run.sample_interval=0.01",
                                  "--set",
                                  "binning.block=10",
                                  "--set",
                                  "output.log_interval=0.1"};
    args.insert(args.end(), more.begin(), more.end());
    return args;
  }

  // The settings of the two restart-window tests: samples every 2 ms in
  // blocks of 10 after 0.1 s of equilibration.
  std::vector<std::string> restart_window_settings()
  {
    return {"-q",
            "--set",
            "run.equilibration=0.1",
            "--set",
            "run.sample_interval=0.002",
            "--set",
            "binning.block=10",
            "--set",
            "output.log_interval=0.03"};
  }

  // Issue 15, item 6: the field averages went with a restart (a restarted
  // run averaged the samples after the restart only). Now 0 -> 2T equals
  // 0 -> T continued to 2T in every final file, field files included.
  TEST(Run, RestartContinuesTheAveragingWindow)
  {
    const auto dir = scratch_dir();
    const std::vector<std::string> common = restart_window_settings();
    auto with = [&](std::vector<std::string> args) {
      return run_on("monolayer.yaml", std::move(args), common);
    };
    ProgramResult r = with({"-o", dir + "/whole", "--set", "run.averaging=0.2"});
    ASSERT_EQ(r.status, 0) << r.err;
    // The first part ends inside a block (25 of 100 samples: 2.5 blocks).
    r = with({"-o", dir + "/first", "--set", "run.averaging=0.05"});
    ASSERT_EQ(r.status, 0) << r.err;
    r = with({"-o", dir + "/second", "--set", "run.averaging=0.2", "--restart",
              dir + "/first/final.snapshot"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(read_text(dir + "/second/log.edmd")
                  .find("# fields: the averaging window continues, 25 samples so far"),
              std::string::npos);
    expect_same_final_files(dir + "/whole", dir + "/second");
    EXPECT_NE(read_text(dir + "/second/fields.txt").find("# samples: 100 blocks: 10"),
              std::string::npos);
  }

  // A restart under other field settings cannot continue the window: it
  // starts a new one at the restart and says so; the files give its start.
  TEST(Run, RestartUnderOtherBinningStartsANewWindow)
  {
    const auto dir = scratch_dir();
    const std::vector<std::string> common = restart_window_settings();
    auto with = [&](std::vector<std::string> args) {
      return run_on("monolayer.yaml", std::move(args), common);
    };
    ProgramResult r = with({"-o", dir + "/first", "--set", "run.averaging=0.05"});
    ASSERT_EQ(r.status, 0) << r.err;
    r = with({"-o", dir + "/second", "--set", "run.averaging=0.2", "--set", "binning.dr=1",
              "--restart", dir + "/first/final.snapshot"});
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string log = read_text(dir + "/second/log.edmd");
    EXPECT_NE(log.find("# fields: a new averaging window starts at the restart, t = 0.15 s: the "
                       "snapshot's window has other settings"),
              std::string::npos)
        << log;
    EXPECT_NE(read_text(dir + "/second/fields.txt").find("# samples: 75 blocks: 7"),
              std::string::npos);
    // The roll series' blocks start at the window's start.
    const auto rolls = lines_of(dir + "/second/fields.txt.rolls");
    const auto first = std::find_if(rolls.begin(), rolls.end(),
                                    [](const std::string &l) { return l.rfind("1 ", 0) == 0; });
    ASSERT_NE(first, rolls.end());
    EXPECT_EQ(first->rfind("1 0.15 0.17 ", 0), 0u) << *first;
  }

  // The event limit stops the run with a snapshot; the restart from it ends
  // like the run without a limit.
  TEST(Run, ASnapshotAtTheEventLimitContinuesExactly)
  {
    const auto dir = scratch_dir();
    const std::vector<std::string> common = {"-q",
                                             "--set",
                                             "run.equilibration=0.1",
                                             "--set",
                                             "run.averaging=0.2",
                                             "--set",
                                             "run.sample_interval=0.002",
                                             "--set",
                                             "binning.block=10",
                                             "--set",
                                             "output.log_interval=0.05"};
    auto with = [&](std::vector<std::string> args) {
      return run_on("monolayer.yaml", std::move(args), common);
    };
    ProgramResult r = with({"-o", dir + "/whole"});
    ASSERT_EQ(r.status, 0) << r.err;
    r = with({"-o", dir + "/limited", "--set", "run.max_events=30000"});
    ASSERT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("run.max_events (30000) reached"), std::string::npos) << r.err;
    r = with({"-o", dir + "/continued", "--restart", dir + "/limited/final.snapshot"});
    ASSERT_EQ(r.status, 0) << r.err;
    expect_same_final_files(dir + "/whole", dir + "/continued");
  }

  // Issue 15, item 6: SIGTERM (a batch system's time limit) killed the run
  // and left nothing to restart from. Now it writes a snapshot and exits
  // with 143; --restart from it ends with the uninterrupted run's files.
  TEST(RunInterrupted, SigtermWritesASnapshotThatContinuesExactly)
  {
    const auto dir = scratch_dir();
    ASSERT_EQ(run(showcase(dir + "/whole")).status, 0);
    const pid_t pid = start_program(showcase(dir + "/killed"), dir + "/killed.err");
    const bool running = wait_for_log_row(dir + "/killed/log.edmd", 0.5, pid);
    ASSERT_TRUE(running) << "the run ended before it could be stopped";
    kill(pid, SIGTERM);
    EXPECT_EQ(wait_program(pid), 143);
    const std::string err = read_text(dir + "/killed.err");
    EXPECT_EQ(err.rfind("annulus-edmd: error: stopped by SIGTERM at t = ", 0), 0u) << err;
    EXPECT_NE(err.find("continue with --restart " + dir + "/killed/final.snapshot"),
              std::string::npos)
        << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
    EXPECT_NE(read_text(dir + "/killed/log.edmd").find("# stopped: SIGTERM at t = "),
              std::string::npos);
    // A run stopped early: no field files of its own.
    EXPECT_FALSE(std::filesystem::exists(dir + "/killed/fields.txt"));
    const SnapshotFile stopped = read_snapshot_file(dir + "/killed/final.snapshot");
    EXPECT_GE(stopped.state.time, 0.5);
    EXPECT_LT(stopped.state.time, 1.8);
    ASSERT_TRUE(stopped.fields.has_value());

    const ProgramResult r =
        run(showcase(dir + "/continued", {"--restart", dir + "/killed/final.snapshot"}));
    ASSERT_EQ(r.status, 0) << r.err;
    expect_same_final_files(dir + "/whole", dir + "/continued");
  }

  // SIGINT likewise (status 130), here seen between two stops, in the
  // middle of a stretch of events: the snapshot is at an event's time.
  TEST(RunInterrupted, SigintBetweenStopsContinuesExactly)
  {
    const auto dir = scratch_dir();
    const std::vector<std::string> no_fields = {"--set", "output.fields=none", "--set",
                                                "output.log_interval=0.6"};
    ASSERT_EQ(run(showcase(dir + "/whole", no_fields)).status, 0);
    const pid_t pid = start_program(showcase(dir + "/killed", no_fields), dir + "/killed.err");
    ASSERT_TRUE(wait_for_log_row(dir + "/killed/log.edmd", 0.6, pid));
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    kill(pid, SIGINT);
    EXPECT_EQ(wait_program(pid), 130);
    EXPECT_EQ(read_text(dir + "/killed.err").rfind("annulus-edmd: error: stopped by SIGINT", 0),
              0u);
    const double t = read_snapshot(dir + "/killed/final.snapshot").time;
    EXPECT_GT(t, 0.6);
    EXPECT_NE(std::fmod(t, 0.6), 0.0);    // not a stop of the run
    const ProgramResult r = run(showcase(
        dir + "/continued", {"--set", "output.fields=none", "--set", "output.log_interval=0.6",
                             "--restart", dir + "/killed/final.snapshot"}));
    ASSERT_EQ(r.status, 0) << r.err;
    expect_same_final_files(dir + "/whole", dir + "/continued", false);
  }

  // A SIGKILL (or a crash) gives no chance to write: the periodic snapshots
  // (output.snapshot_interval) are what a restart continues from.
  TEST(RunInterrupted, AKilledRunContinuesFromItsPeriodicSnapshot)
  {
    const auto dir = scratch_dir();
    const std::vector<std::string> periodic = {"--set", "output.snapshot_interval=0.2"};
    ASSERT_EQ(run(showcase(dir + "/whole", periodic)).status, 0);
    const pid_t pid = start_program(showcase(dir + "/killed", periodic), dir + "/killed.err");
    ASSERT_TRUE(wait_for_log_row(dir + "/killed/log.edmd", 0.7, pid));
    kill(pid, SIGKILL);
    EXPECT_EQ(wait_program(pid), 128 + SIGKILL);
    const SnapshotFile last = read_snapshot_file(dir + "/killed/final.snapshot");
    EXPECT_GE(last.state.time, 0.6 - 1e-12);
    ASSERT_TRUE(last.fields.has_value());
    EXPECT_GT(last.fields->samples, 0);
    const ProgramResult r =
        run(showcase(dir + "/continued", {"--set", "output.snapshot_interval=0.2", "--restart",
                                          dir + "/killed/final.snapshot"}));
    ASSERT_EQ(r.status, 0) << r.err;
    expect_same_final_files(dir + "/whole", dir + "/continued");
  }

}    // namespace
}    // namespace annulus::edmd::app::testing
