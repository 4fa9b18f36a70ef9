// The outputs of a run (issue 15, items 1 to 5): the snapshot, the data and
// field files are written whole through unique temporaries (no FILE.part of
// a fixed name), a device or a FIFO is written in place, a symlink is
// written through; every output path is checked before the first event,
// and paths that name another output or an input are refused.
#include "data_file.h"
#include "placement.h"
#include "scene.h"
#include "snapshot_file.h"
#include "test_util.h"

#include <atomic>
#include <sys/stat.h>

namespace annulus::edmd::app::testing {
namespace {

  namespace fs = std::filesystem;

  // Reads a FIFO until finish(): the text its writers wrote into it.
  class FifoReader {
   public:
    explicit FifoReader(const std::string &path) : thread_([this, path] { read(path); }) {}
    ~FifoReader() { finish(); }
    std::string finish()
    {
      done_ = true;
      if (thread_.joinable()) thread_.join();
      return text_;
    }

   private:
    // Open for the whole run (every writer finds a reader), then drained.
    void read(const std::string &path)
    {
      const int fd = open(path.c_str(), O_RDONLY | O_NONBLOCK);
      if (fd < 0) return;
      char buffer[65536];
      for (bool draining = false;;) {
        const ssize_t n = ::read(fd, buffer, sizeof buffer);
        if (n > 0) {
          text_.append(buffer, static_cast<std::size_t>(n));
        } else if (draining) {
          break;
        } else {
          draining = done_;
          if (!draining) std::this_thread::sleep_for(std::chrono::milliseconds(2));
        }
      }
      close(fd);
    }
    std::atomic<bool> done_{false};
    std::string text_;
    std::thread thread_;
  };

  bool is_fifo(const std::string &path)
  {
    struct stat st;
    return lstat(path.c_str(), &st) == 0 && S_ISFIFO(st.st_mode);
  }

  // Issue 15, items 1 to 3: FILE.part was a fixed name, created through
  // whatever was there: a symlink FILE.part made the writer overwrite its
  // target. The temporaries are now unique and created exclusively.
  TEST(RunOutputs, AFilePartSymlinkIsNeitherFollowedNorReplaced)
  {
    const auto dir = scratch_dir();
    const std::string scene = write_text(dir + "/scene.yaml", small_scene());
    write_text(dir + "/precious.txt", "not an output\n");
    fs::create_directories(dir + "/out");
    const char *names[] = {"final.snapshot", "final.data",       "fields.txt",       "fields.txt.z",
                           "fields.txt.r",   "fields.txt.rolls", "fields.txt.blocks"};
    for (const char *name : names)
      fs::create_symlink(dir + "/precious.txt", dir + "/out/" + name + std::string(".part"));
    const ProgramResult r = run({scene, "-q", "-o", dir + "/out"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(read_text(dir + "/precious.txt"), "not an output\n");
    for (const char *name : names) {
      SCOPED_TRACE(name);
      EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(dir + "/out/" + name)));
      EXPECT_TRUE(fs::is_symlink(fs::symlink_status(dir + "/out/" + name + std::string(".part"))));
    }
    EXPECT_EQ(read_snapshot(dir + "/out/final.snapshot").particles.size(), 50u);
  }

  // Issue 15, items 1 to 3: renaming FILE.part over a special file replaced
  // it (a FIFO became a regular file, /dev/null would too). Special files
  // are written in place; any number of outputs may name one; the log, too,
  // is written into it as the run goes.
  TEST(RunOutputs, AFifoIsWrittenInPlace)
  {
    const auto dir = scratch_dir();
    const std::string scene = write_text(dir + "/scene.yaml", small_scene());
    const std::string files = dir + "/files.fifo", log = dir + "/log.fifo";
    ASSERT_EQ(mkfifo(files.c_str(), 0644), 0);
    ASSERT_EQ(mkfifo(log.c_str(), 0644), 0);
    FifoReader file_reader(files), log_reader(log);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));    // the readers are there
    const ProgramResult r =
        run({scene, "-q", "-o", dir + "/out", "--set", "output.data_file=" + files, "--set",
             "output.snapshot=" + files, "--set", "output.log=" + log});
    const std::string written = file_reader.finish(), logged = log_reader.finish();
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(is_fifo(files));
    EXPECT_TRUE(is_fifo(log));
    EXPECT_NE(written.find("LAMMPS data file (atom_style sphere"), std::string::npos);
    EXPECT_NE(written.find("annulus-edmd snapshot 4"), std::string::npos);
    EXPECT_NE(logged.find("# end: "), std::string::npos);
  }

  // Issue 15, item 3: a field set that cannot be written at the end of the
  // run (here /dev/full: "No space left on device", which no check before
  // the run can foresee) lost the averages. The whole set now goes to the
  // fallback in the working directory, and the run says so and exits 1.
  TEST(RunOutputs, AFieldSetThatCannotBeWrittenGoesToAFallback)
  {
    const auto dir = scratch_dir();
    const std::string scene = write_text(dir + "/scene.yaml", small_scene());
    const fs::path previous = fs::current_path();
    fs::current_path(dir);
    const ProgramResult r =
        run({scene, "-q", "-o", dir + "/out", "--set", "output.fields=/dev/full"});
    fs::current_path(previous);
    EXPECT_EQ(r.status, 1);
    const std::string fallback = dir + "/annulus-edmd-" + std::to_string(getpid()) + "-full";
    EXPECT_NE(r.err.find("output.fields could not be written"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("No space left on device"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("written to " + fallback + " instead"), std::string::npos) << r.err;
    const std::string fields = read_text(fallback);
    EXPECT_NE(fields.find("# samples: 20 blocks: 4"), std::string::npos) << fields.substr(0, 600);
    for (const char *companion : {".z", ".r", ".rolls", ".blocks"})
      EXPECT_TRUE(fs::is_regular_file(fallback + companion)) << companion;
    EXPECT_TRUE(fs::is_character_file("/dev/full"));
    EXPECT_NE(read_text(dir + "/out/log.edmd").find("written to " + fallback), std::string::npos);
  }

  // Outputs sent to /dev/stdout are appended, the log included: with stdout
  // redirected to a file, the log wrote from the file's start over what the
  // others had added (the snapshot's first lines were lost).
  TEST(RunOutputs, OutputsToStdoutAreAppended)
  {
    const auto dir = scratch_dir();
    const std::string scene = write_text(dir + "/scene.yaml", small_scene());
    const std::string out = dir + "/stdout.txt";
    const pid_t pid =
        start_program({scene, "-q", "-o", dir + "/out", "--set", "output.log=/dev/stdout", "--set",
                       "output.snapshot=/dev/stdout", "--set", "output.fields=none"},
                      dir + "/err.txt", out);
    int status = 0;
    ASSERT_EQ(waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << read_text(dir + "/err.txt");
    const std::string text = read_text(out);
    EXPECT_NE(text.find("annulus-edmd snapshot 4"), std::string::npos) << text.substr(0, 300);
    EXPECT_NE(text.find("# end: "), std::string::npos);
    EXPECT_LT(text.find("# annulus-edmd: "), text.find("annulus-edmd snapshot 4"));
  }

  // A FIFO that nobody reads would block the run: refused with the reason.
  TEST(RunOutputs, AFifoWithoutAReaderIsRefused)
  {
    const auto dir = scratch_dir();
    const std::string scene = write_text(dir + "/scene.yaml", small_scene());
    const std::string log = dir + "/log.fifo";
    ASSERT_EQ(mkfifo(log.c_str(), 0644), 0);
    const ProgramResult r = run({scene, "-q", "-o", dir + "/out", "--set", "output.log=" + log});
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("no process reads the FIFO"), std::string::npos) << r.err;
    EXPECT_TRUE(is_fifo(log));
  }

  // Issue 15, items 1 to 3: the rename replaced a symlinked output by a
  // regular file. A symlink is now written through to its target.
  TEST(RunOutputs, ASymlinkedOutputIsWrittenThrough)
  {
    const auto dir = scratch_dir();
    const std::string scene = write_text(dir + "/scene.yaml", small_scene());
    fs::create_directories(dir + "/out");
    fs::create_directories(dir + "/kept");
    fs::create_symlink(dir + "/kept/state.data", dir + "/out/final.data");
    fs::create_symlink(dir + "/kept/run.log", dir + "/out/log.edmd");
    const ProgramResult r = run({scene, "-q", "-o", dir + "/out"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(fs::is_symlink(fs::symlink_status(dir + "/out/final.data")));
    EXPECT_TRUE(fs::is_symlink(fs::symlink_status(dir + "/out/log.edmd")));
    EXPECT_EQ(read_data_file(dir + "/kept/state.data").particles.size(), 50u);
    EXPECT_NE(read_text(dir + "/kept/run.log").find("# end: "), std::string::npos);
  }

  struct BadPath {
    std::string name;
    std::vector<std::string> args;        // after the scene; DIR/ is the test's directory
    std::vector<std::string> expected;    // substrings of the message
  };

  void PrintTo(const BadPath &c, std::ostream *os)
  {
    *os << c.name;
  }

  class BadOutputTest : public ::testing::TestWithParam<BadPath> {};

  // Every "DIR" of a case replaced by the test's directory.
  std::string expand(std::string text, const std::string &dir)
  {
    for (auto at = text.find("DIR"); at != std::string::npos;
         at = text.find("DIR", at + dir.size()))
      text.replace(at, 3, dir);
    return text;
  }

  // Issue 15, items 1 to 3 and 5: an output that cannot be written was found
  // at its first write, after the run (and after the log had replaced the
  // old one); outputs could name the scene, another input or each other and
  // silently replace it. Each is now refused before anything is written,
  // with the key, where it was set and the reason; no file changes.
  TEST_P(BadOutputTest, IsRefusedBeforeAnythingIsWritten)
  {
    const auto dir = scratch_dir();
    const std::string scene = write_text(dir + "/scene.yaml", small_scene());
    const Scene s = load_scene(scene);
    write_data_file(dir + "/state.data", s.engine, place_grains(s), 0.0);
    // A snapshot to restart from (t = 0.03 s), an old log, a file, a directory.
    ASSERT_EQ(run({scene, "-q", "-o", dir + "/first", "--set", "run.averaging=0.01"}).status, 0);
    fs::copy_file(dir + "/first/final.snapshot", dir + "/start.snapshot");
    fs::create_directories(dir + "/out/a_directory");
    write_text(dir + "/out/a_file", "a file\n");
    write_text(dir + "/out/log.edmd", "the previous run's log\n");
    fs::create_symlink(dir + "/scene.yaml", dir + "/scene.link");
    fs::create_hard_link(dir + "/scene.yaml", dir + "/scene.hard");
    std::map<std::string, std::string> before;
    for (const auto &entry : fs::recursive_directory_iterator(dir))
      if (fs::is_regular_file(entry.symlink_status()))
        before[entry.path().string()] = read_text(entry.path().string());

    std::vector<std::string> args{scene, "-q"};
    const auto &more = GetParam().args;
    if (std::find(more.begin(), more.end(), "-o") == more.end()) {
      args.push_back("-o");
      args.push_back(dir + "/out");
    }
    for (const auto &a : more) args.push_back(expand(a, dir));
    const ProgramResult r = run(args);
    EXPECT_EQ(r.status, 1);
    EXPECT_EQ(r.err.rfind("annulus-edmd: error: ", 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    for (const auto &text : GetParam().expected) {
      const std::string expected = expand(text, dir);
      EXPECT_NE(r.err.find(expected), std::string::npos)
          << "'" << expected << "' not in: " << r.err;
    }
    std::size_t files = 0;
    for (const auto &entry : fs::recursive_directory_iterator(dir))
      if (fs::is_regular_file(entry.symlink_status())) {
        const std::string path = entry.path().string();
        ASSERT_TRUE(before.count(path)) << "written: " << path;
        EXPECT_EQ(read_text(path), before[path]) << "changed: " << path;
        files++;
      }
    EXPECT_EQ(files, before.size());
  }

  INSTANTIATE_TEST_SUITE_P(
      Outputs, BadOutputTest,
      ::testing::Values(
          BadPath{
              "log_is_the_scene",
              {"--set", "output.log=DIR/scene.yaml"},
              {"--set output.log=DIR/scene.yaml: output.log names the scene file (DIR/scene.yaml)",
               "an output must not replace an input", "(got 'DIR/scene.yaml')"}},
          BadPath{"log_is_the_scene_relative_to_the_directory",
                  {"-o", "DIR", "--set", "output.log=scene.yaml"},
                  {"output.log names the scene file"}},
          BadPath{"log_is_a_symlink_to_the_scene",
                  {"--set", "output.log=DIR/scene.link"},
                  {"output.log names the scene file (DIR/scene.yaml)"}},
          BadPath{"log_is_a_hard_link_to_the_scene",
                  {"--set", "output.log=DIR/scene.hard"},
                  {"output.log names the scene file"}},
          BadPath{"data_file_is_the_initial_data_file",
                  {"--set", "initial={data_file: state.data}", "--set",
                   "output.data_file=DIR/state.data"},
                  {"output.data_file names initial.data_file (DIR/state.data)"}},
          BadPath{
              "snapshot_is_the_restart_snapshot",
              {"--restart", "DIR/start.snapshot", "--set", "output.snapshot=DIR/start.snapshot"},
              {"output.snapshot names the snapshot of --restart (DIR/start.snapshot)"}},
          BadPath{"restart_into_its_own_directory",
                  {"-o", "DIR/first", "--restart", "DIR/first/final.snapshot"},
                  {"--output-dir DIR/first: output.snapshot names the snapshot of --restart",
                   "(got 'DIR/first/final.snapshot', the default)"}},
          BadPath{"snapshot_is_the_data_file",
                  {"--set", "output.snapshot=final.data"},
                  {"--set output.snapshot=final.data: output.snapshot names the same file as "
                   "output.data_file (DIR/out/final.data)",
                   "each output needs a file of its own"}},
          BadPath{"log_is_a_companion_of_the_fields",
                  {"--set", "output.log=fields.txt.z"},
                  {"--set output.log=fields.txt.z: output.log names the same file as "
                   "output.fields (its companion DIR/out/fields.txt.z)"}},
          BadPath{"fields_are_the_log",
                  {"--set", "output.fields=log.edmd"},
                  {"output.fields names the same file as output.log"}},
          BadPath{"equilibrated_data_file_is_the_data_file",
                  {"--set", "output.equilibrated_data_file=final.data"},
                  {"output.equilibrated_data_file names the same file as output.data_file"}},
          BadPath{"snapshot_in_a_file",
                  {"--set", "output.snapshot=a_file/final.snapshot"},
                  {"output.snapshot cannot be written", "a_file is not a directory",
                   "(got 'DIR/out/a_file/final.snapshot')"}},
          BadPath{"directory_below_a_file",
                  {"--set", "output.data_file=a_file/more/final.data"},
                  {"output.data_file cannot be written: cannot make the directory",
                   "a_file is not a directory"}},
          BadPath{"data_file_is_a_directory",
                  {"--set", "output.data_file=a_directory"},
                  {"output.data_file cannot be written", "a_directory is a directory"}},
          BadPath{"log_is_a_directory",
                  {"--set", "output.log=a_directory"},
                  {"output.log cannot be written", "a_directory is a directory"}},
          BadPath{"output_directory_is_a_file",
                  {"-o", "DIR/out/a_file"},
                  {"--output-dir DIR/out/a_file: output.log cannot be written",
                   "is not a directory", "(got 'DIR/out/a_file/log.edmd', the default)"}},
          BadPath{"lammps_input_is_the_scene",
                  {"--set", "output.equilibrated_data_file=eq.data", "--lammps-input",
                   "DIR/scene.yaml"},
                  {"--lammps-input DIR/scene.yaml: names the input"}}),
      [](const ::testing::TestParamInfo<BadPath> &info) { return info.param.name; });

}    // namespace
}    // namespace annulus::edmd::app::testing
