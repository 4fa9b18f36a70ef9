// The tracer trajectory (output.tracers): exact positions of chosen grains
// at a fixed interval over the averaging window, its header, its bad
// inputs, and what a stopped run keeps.
#include "data_file.h"
#include "test_util.h"

#include <cstdlib>
#include <map>

namespace annulus::edmd::app::testing {
namespace {

  struct TracerLine {
    double t, x, y, z;
    std::size_t id;
  };

  std::vector<TracerLine> tracer_lines(const std::string &path, std::vector<std::string> *header)
  {
    std::vector<TracerLine> out;
    for (const std::string &line : lines_of(path)) {
      if (line.rfind("# ", 0) == 0) {
        if (header) header->push_back(line);
        continue;
      }
      std::istringstream in(line);
      TracerLine l{};
      in >> l.t >> l.id >> l.x >> l.y >> l.z;
      EXPECT_TRUE(in && in.peek() == EOF) << line;
      out.push_back(l);
    }
    return out;
  }

  // The monolayer's grains 0 and 100 every 2 ms over 0.5 s after 0.2 s.
  const std::vector<std::string> kTracerRun = {"-q",
                                               "--set",
                                               "run.equilibration=0.2",
                                               "--set",
                                               "run.averaging=0.5",
                                               "--set",
                                               "output.tracers=tracers.txt",
                                               "--set",
                                               "output.tracer_ids=[100, 0]",
                                               "--set",
                                               "output.tracer_interval=0.002",
                                               "--set",
                                               "output.snapshot=none",
                                               "--set",
                                               "output.fields=none"};

  TEST(Tracers, PositionsAreTheEnginesAtTheSampleTimes)
  {
    const std::string dir = scratch_dir();
    const ProgramResult r = run_on("monolayer.yaml", {"-o", dir}, kTracerRun);
    ASSERT_EQ(r.status, 0) << r.err;
    std::vector<std::string> header;
    const std::vector<TracerLine> lines = tracer_lines(dir + "/tracers.txt", &header);
    ASSERT_EQ(header.size(), 7u);
    EXPECT_EQ(header[0], "# annulus tracer trajectory 1");
    EXPECT_EQ(header[5], "# tracers: 2 interval 0.002");
    EXPECT_EQ(header[6], "# columns: time id x y z");
    EXPECT_NE(header[3].find("annulus axis x0 0 y0 0"), std::string::npos) << header[3];
    // floor(0.5 / 0.002) = 250 samples of two grains, in the order given,
    // at t_eq + k interval.
    ASSERT_EQ(lines.size(), 500u);
    for (std::size_t k = 0; k < lines.size(); k++) {
      EXPECT_EQ(lines[k].id, k % 2 == 0 ? 100u : 0u);
      EXPECT_NEAR(lines[k].t, 0.2 + 0.002 * double(k / 2 + 1), 1e-12);
    }
    // The last sample is at the end of the run: the final data file (17
    // digits, the engine's state) holds the same positions exactly.
    const DataFileGrains final_state = read_data_file(dir + "/final.data");
    for (std::size_t k = lines.size() - 2; k < lines.size(); k++) {
      const ParticleState &p = final_state.particles[lines[k].id];
      EXPECT_EQ(lines[k].x, p.x);
      EXPECT_EQ(lines[k].y, p.y);
      EXPECT_EQ(lines[k].z, p.z);
    }
    // The grains stay inside the annulus and above the base between samples.
    for (const TracerLine &l : lines) {
      const double r_centre = std::hypot(l.x, l.y);
      EXPECT_GE(r_centre, 0.0175 + 0.0025 - 1e-9);
      EXPECT_LE(r_centre, 0.0725 - 0.0025 + 1e-9);
    }
  }

  TEST(Tracers, BadSettingsAreRefusedBeforeTheRun)
  {
    const std::string dir = scratch_dir();
    const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
        {{"--set", "output.tracer_ids=[0]"},
         "output.tracer_ids needs output.tracers, the file of the trajectory"},
        {{"--set", "output.tracers=t.txt", "--set", "output.tracer_interval=0.001"},
         "missing key output.tracer_ids"},
        {{"--set", "output.tracers=t.txt", "--set", "output.tracer_ids=[0]"},
         "missing key output.tracer_interval"},
        {{"--set", "output.tracers=t.txt", "--set", "output.tracer_ids=[]", "--set",
          "output.tracer_interval=0.001"},
         "output.tracer_ids must be a list of grain numbers"},
        {{"--set", "output.tracers=t.txt", "--set", "output.tracer_ids=[0, -3]", "--set",
          "output.tracer_interval=0.001"},
         "must hold whole numbers >= 0"},
        {{"--set", "output.tracers=t.txt", "--set", "output.tracer_ids=[4, 4]", "--set",
          "output.tracer_interval=0.001"},
         "names grain 4 twice"},
        {{"--set", "output.tracers=t.txt", "--set", "output.tracer_ids=[0]", "--set",
          "output.tracer_interval=0"},
         "output.tracer_interval must be > 0"},
        {{"--set", "output.tracers=t.txt", "--set", "output.tracer_ids=[0]", "--set",
          "output.tracer_interval=1e-9"},
         "lines of tracer positions over run.averaging, more than 100000000"},
        {{"--set", "output.tracers=t.txt", "--set", "output.tracer_ids=[661]", "--set",
          "output.tracer_interval=0.001"},
         "output.tracer_ids names grain 661, but the run has 661 grains, numbered from 0"},
        {{"--set", "output.tracers=t.txt", "--set", "output.tracer_ids=[0]", "--set",
          "output.tracer_interval=0.001", "--set", "run.averaging=0", "--set",
          "run.equilibration=1"},
         "output.tracers needs run.averaging > 0"},
    };
    for (const auto &[settings, message] : cases) {
      std::vector<std::string> args{"-q", "-o", dir + "/run"};
      args.insert(args.end(), settings.begin(), settings.end());
      const ProgramResult r = run_on("monolayer.yaml", args, {});
      EXPECT_NE(r.status, 0);
      EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
      EXPECT_FALSE(std::filesystem::exists(dir + "/run/t.txt")) << message;
      EXPECT_FALSE(std::filesystem::exists(dir + "/run/log.edmd")) << message;
    }
  }

  // SIGTERM: the samples up to the stop stay in the file, whole lines.
  TEST(Tracers, AStoppedRunKeepsItsSamples)
  {
    const std::string dir = scratch_dir();
    const std::vector<std::string> args{scene_file("monolayer.yaml"),
                                        "-o",
                                        dir,
                                        "--set",
                                        "run.equilibration=0.2",
                                        "--set",
                                        "run.averaging=600",
                                        "--set",
                                        "output.tracers=tracers.txt",
                                        "--set",
                                        "output.tracer_ids=[100, 0]",
                                        "--set",
                                        "output.tracer_interval=0.002",
                                        "--set",
                                        "output.snapshot=none",
                                        "--set",
                                        "output.fields=none"};
    const pid_t pid = start_program(args, dir + "/err.txt");
    ASSERT_TRUE(wait_for_log_row(dir + "/log.edmd", 1.0, pid)) << read_text(dir + "/err.txt");
    kill(pid, SIGTERM);
    EXPECT_EQ(wait_program(pid), 143);
    const std::vector<TracerLine> lines = tracer_lines(dir + "/tracers.txt", nullptr);
    // Every sample before the log row at t = 1 s is there, whole and in order.
    ASSERT_GE(lines.size(), 2u * 400u);
    EXPECT_EQ(lines.size() % 2, 0u);
    for (std::size_t k = 0; k < lines.size(); k++)
      EXPECT_NEAR(lines[k].t, 0.2 + 0.002 * double(k / 2 + 1), 1e-12);
  }

}    // namespace
}    // namespace annulus::edmd::app::testing
