// Helpers of the annulus-edmd front-end tests: scratch directories, scene
// files written from text, and the program run in-process.
#ifndef ANNULUS_EDMD_APP_TEST_UTIL_H
#define ANNULUS_EDMD_APP_TEST_UTIL_H

#include "program.h"

#include <gtest/gtest.h>

#include <chrono>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <thread>
#include <utility>
#include <unistd.h>
#include <vector>

namespace annulus::edmd::app::testing {

inline std::string scene_file(const std::string &name)
{
  return std::string(ANNULUS_EDMD_SCENES) + "/" + name;
}

// A fresh directory for one test, named after it, in the build tree.
inline std::string scratch_dir()
{
  const auto *info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = std::string(info->test_suite_name()) + "." + info->name();
  for (char &c : name)
    if (c == '/') c = '_';
  const auto dir = std::filesystem::path(ANNULUS_EDMD_TEST_OUTPUT) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

inline std::string write_text(const std::string &path, const std::string &text)
{
  std::ofstream(path) << text;
  return path;
}

inline std::string read_text(const std::string &path)
{
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline std::vector<std::string> lines_of(const std::string &path)
{
  std::istringstream in(read_text(path));
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

struct ProgramResult {
  int status;
  std::string out, err;
};

inline ProgramResult run(const std::vector<std::string> &args)
{
  std::vector<const char *> argv{"annulus-edmd"};
  for (const auto &a : args) argv.push_back(a.c_str());
  std::ostringstream out, err;
  const int status = run_program(static_cast<int>(argv.size()), argv.data(), out, err);
  return {status, out.str(), err.str()};
}

// The program on scene_file(scene) with `args`, then the settings `common`
// that the runs of one test share.
inline ProgramResult run_on(const std::string &scene, std::vector<std::string> args,
                            const std::vector<std::string> &common)
{
  args.insert(args.begin(), scene_file(scene));
  args.insert(args.end(), common.begin(), common.end());
  return run(args);
}

// The program as a process of its own (to be killed): stdout to out_path
// (made anew, as a shell's '>' does), stderr to err_path. Returns its pid.
inline pid_t start_program(const std::vector<std::string> &args, const std::string &err_path,
                           const std::string &out_path = "/dev/null")
{
  std::vector<std::string> words{ANNULUS_EDMD_EXECUTABLE};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char *> argv;
  for (auto &w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    const int err = open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int out = open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(err, 2);
    dup2(out, 1);
    execv(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

// The exit status of a started program, 128 + N when signal N ended it.
inline int wait_program(pid_t pid)
{
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// Waits until the log of a started program has a row at time >= t; false
// when the program ended first (or after a minute).
inline bool wait_for_log_row(const std::string &log, double t, pid_t pid)
{
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::minutes(1);
  while (std::chrono::steady_clock::now() < give_up) {
    std::ifstream in(log);
    for (std::string line; std::getline(in, line);) {
      if (line.empty() || line[0] == '#' || line[0] == 't') continue;
      if (std::stod(line) >= t) return true;
    }
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

// A small valid annulus scene; tests replace single lines of it.
inline const char *small_scene()
{
  return R"(grains:
  diameter: 0.005
  mass: 1.874e-4
  count: 50
domain:
  type: annulus
  inner_radius: {sigma: 3.5}
  outer_radius: {sigma: 14.5}
drive:
  shape: sawtooth
  amplitude: 1.12e-3
  frequency: 50
restitution:
  grain: 0.91
  base: 0.91
  inner: 0.79
  outer: 0.79
seed: 7
initial:
  height: [{sigma: 0.5}, {sigma: 4}]
  velocity_sd: 0.1
run:
  equilibration: 0.02
  averaging: 0.04
  sample_interval: 0.002
binning:
  block: 5
output:
  log_interval: 0.02
)";
}

// One edit of small_scene(): the first line starting with line_start (after
// its indentation) is replaced by `replacement`, indented alike.
struct Edit {
  std::string line_start, replacement;
};

inline std::string edited_scene(const std::vector<Edit> &edits)
{
  std::string text = small_scene();
  for (const auto &e : edits) {
    std::istringstream in(text);
    std::string out, line;
    bool found = false;
    while (std::getline(in, line)) {
      const auto indent = line.find_first_not_of(' ');
      if (!found && indent != std::string::npos &&
          line.compare(indent, e.line_start.size(), e.line_start) == 0) {
        out += line.substr(0, indent) + e.replacement + "\n";
        found = true;
      } else {
        out += line + "\n";
      }
    }
    EXPECT_TRUE(found) << "no line starts with " << e.line_start;
    text = out;
  }
  return text;
}

}    // namespace annulus::edmd::app::testing

#endif
