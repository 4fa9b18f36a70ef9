// Run under mpirun -np 2. The same bed on two ranks (split across the
// annulus) and on one rank: identical tallies over the first steps (to
// round-off), and the same mean base power and wall dissipation over a long
// run, within the block-averaging error bars.
#include "scenes.h"

#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <filesystem>
#include <string>
#include <unistd.h>
#include <vector>

using namespace annulus_test;

namespace {

int rank()
{
  int me = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  return me;
}

// A data file of the bed, written once by rank 0 and shared by both runs.
std::string shared_start_state(const BedScene &scene)
{
  char path[512] = {0};
  if (rank() == 0) {
    const std::string file = (std::filesystem::temp_directory_path() /
                              ("annulus-mpi-" + std::to_string(getpid()) + ".data"))
                                 .string();
    LammpsSession lmp(LammpsSession::Ranks::ThisRankOnly);
    lmp.run(bed_scene(scene));
    lmp.run("write_data " + file);
    std::snprintf(path, sizeof(path), "%s", file.c_str());
  }
  MPI_Bcast(path, sizeof(path), MPI_CHAR, 0, MPI_COMM_WORLD);
  return path;
}

// Both ranks split the box along x, so each owns half of the annulus.
std::string two_rank_layout()
{
  return "processors 2 1 1\n";
}

constexpr int kBaseWork = 2, kBaseDissipated = 3, kInnerDissipated = 0, kOuterDissipated = 1;

std::vector<double> tallies(LammpsSession &lmp)
{
  return {lmp.fix_vector("base", kBaseWork), lmp.fix_vector("base", kBaseDissipated),
          lmp.fix_vector("walls", kInnerDissipated), lmp.fix_vector("walls", kOuterDissipated),
          lmp.equal("count(all)")};
}

TEST(Mpi, FirstStepsMatchSerialToRoundOff)
{
  BedScene scene;
  scene.initial_speed = 0.2;
  const std::string data = shared_start_state(scene);

  // LAMMPS 4 Feb 2025 keeps one plugin registry per process, so only one
  // instance with the plugin may be open at a time.
  std::vector<double> on_two;
  {
    LammpsSession parallel(LammpsSession::Ranks::World);
    parallel.run(two_rank_layout() + bed_scene(scene, data) + "run 4000");
    on_two = tallies(parallel);
  }

  std::vector<double> on_one(on_two.size(), 0.0);
  if (rank() == 0) {
    LammpsSession serial(LammpsSession::Ranks::ThisRankOnly);
    serial.run(bed_scene(scene, data) + "run 4000");
    on_one = tallies(serial);
    std::filesystem::remove(data);
  }
  MPI_Bcast(on_one.data(), static_cast<int>(on_one.size()), MPI_DOUBLE, 0, MPI_COMM_WORLD);

  ASSERT_GT(on_one[0], 0.0) << "the base did no work: nothing was tested";
  ASSERT_GT(on_one[3], 0.0) << "no grain touched the outer wall: nothing was tested";
  for (size_t k = 0; k < on_one.size(); k++)
    EXPECT_NEAR(on_two[k], on_one[k], 1e-9 * std::fabs(on_one[k])) << "tally " << k;
}

struct BlockStatistics {
  double mean = 0.0, standard_error = 0.0;
};

BlockStatistics block_statistics(const std::vector<double> &blocks)
{
  BlockStatistics s;
  const double n = static_cast<double>(blocks.size());
  for (double b : blocks) s.mean += b / n;
  double variance = 0.0;
  for (double b : blocks) variance += (b - s.mean) * (b - s.mean) / (n - 1.0);
  s.standard_error = std::sqrt(variance / n);
  return s;
}

// Base work and total wall dissipation per block of `steps` steps.
void long_run(LammpsSession &lmp, int blocks, int steps, std::vector<double> &work,
              std::vector<double> &wall_loss)
{
  lmp.run("run 50000");    // 0.1 s towards the steady state
  double last_work = lmp.fix_vector("base", kBaseWork);
  double last_loss =
      lmp.fix_vector("walls", kInnerDissipated) + lmp.fix_vector("walls", kOuterDissipated);
  for (int b = 0; b < blocks; b++) {
    lmp.run("run " + std::to_string(steps));
    const double w = lmp.fix_vector("base", kBaseWork);
    const double l =
        lmp.fix_vector("walls", kInnerDissipated) + lmp.fix_vector("walls", kOuterDissipated);
    work.push_back(w - last_work);
    wall_loss.push_back(l - last_loss);
    last_work = w;
    last_loss = l;
  }
}

TEST(Mpi, LongRunAveragesAgreeWithinErrorBars)
{
  BedScene scene;
  scene.initial_speed = 0.2;
  const std::string data = shared_start_state(scene);
  const int blocks = 16, steps = 10000;    // one drive period per block

  std::vector<double> work_two, loss_two;
  {
    LammpsSession parallel(LammpsSession::Ranks::World);
    parallel.run(two_rank_layout() + bed_scene(scene, data));
    long_run(parallel, blocks, steps, work_two, loss_two);
  }
  std::vector<double> work_one(blocks), loss_one(blocks);
  if (rank() == 0) {
    LammpsSession serial(LammpsSession::Ranks::ThisRankOnly);
    serial.run(bed_scene(scene, data));
    work_one.clear();
    loss_one.clear();
    long_run(serial, blocks, steps, work_one, loss_one);
    std::filesystem::remove(data);
  }
  MPI_Bcast(work_one.data(), blocks, MPI_DOUBLE, 0, MPI_COMM_WORLD);
  MPI_Bcast(loss_one.data(), blocks, MPI_DOUBLE, 0, MPI_COMM_WORLD);

  const char *names[] = {"base work per period", "wall dissipation per period"};
  const std::vector<double> *one[] = {&work_one, &loss_one};
  const std::vector<double> *two[] = {&work_two, &loss_two};
  for (int q = 0; q < 2; q++) {
    const BlockStatistics a = block_statistics(*one[q]), b = block_statistics(*two[q]);
    const double combined =
        std::sqrt(a.standard_error * a.standard_error + b.standard_error * b.standard_error);
    ASSERT_GT(a.mean, 0.0);
    // 4 combined standard errors: a false alarm less often than 1 in 1000
    // even with 15 degrees of freedom.
    EXPECT_LT(std::fabs(a.mean - b.mean), 4.0 * combined)
        << names[q] << ": 1 rank " << a.mean << " +- " << a.standard_error << ", 2 ranks " << b.mean
        << " +- " << b.standard_error;
    if (rank() == 0)
      std::printf("%s: 1 rank %.5g +- %.2g J, 2 ranks %.5g +- %.2g J\n", names[q], a.mean,
                  a.standard_error, b.mean, b.standard_error);
  }
}

// The numbers of two text files agree token by token: text tokens exactly,
// numbers to `relative` (the files print %.8g and %.4g, so the last printed
// digit may flip from round-off differences of the two trajectories).
std::string compare_files(const std::string &a, const std::string &b, double relative)
{
  std::ifstream fa(a), fb(b);
  if (!fa || !fb) return "cannot read " + a + " or " + b;
  std::string ta, tb;
  long tokens = 0;
  while (true) {
    const bool more_a = static_cast<bool>(fa >> ta), more_b = static_cast<bool>(fb >> tb);
    if (!more_a || !more_b) return more_a == more_b ? "" : "different lengths";
    ++tokens;
    char *end_a = nullptr, *end_b = nullptr;
    const double va = std::strtod(ta.c_str(), &end_a), vb = std::strtod(tb.c_str(), &end_b);
    const bool numbers = *end_a == '\0' && *end_b == '\0' && !ta.empty() && !tb.empty();
    if (!numbers) {
      if (ta != tb) return "token " + std::to_string(tokens) + ": '" + ta + "' vs '" + tb + "'";
    } else if (!(std::isnan(va) && std::isnan(vb)) &&
               std::fabs(va - vb) > relative * std::max(std::fabs(va), std::fabs(vb)) + 1e-300) {
      return "token " + std::to_string(tokens) + ": " + ta + " vs " + tb;
    }
  }
}

TEST(Mpi, FieldFilesMatchSerial)
{
  BedScene scene;
  scene.initial_speed = 0.3;
  const std::string data = shared_start_state(scene);
  const std::string stem = data + ".fields";
  const std::string averaging =
      "compute bins all annulus/bin wall walls z 0 0.04 bin 2 2 sigma sectors 8\n"
      "fix fields all annulus/ave 20 bins file %s block 10 reduced yes\n"
      "run 4000\n";
  char lines[1024];
  constexpr int kOutputs = 14;
  std::vector<double> on_two(kOutputs), on_one(kOutputs);
  {
    LammpsSession parallel(LammpsSession::Ranks::World);
    std::snprintf(lines, sizeof(lines), averaging.c_str(), (stem + ".2").c_str());
    parallel.run(two_rank_layout() + bed_scene(scene, data) + lines);
    for (int k = 0; k < kOutputs; k++) on_two[k] = parallel.fix_vector("fields", k);
  }
  std::string mismatch;
  if (rank() == 0) {
    {
      LammpsSession serial(LammpsSession::Ranks::ThisRankOnly);
      std::snprintf(lines, sizeof(lines), averaging.c_str(), (stem + ".1").c_str());
      serial.run(bed_scene(scene, data) + lines);
      for (int k = 0; k < kOutputs; k++) on_one[k] = serial.fix_vector("fields", k);
    }
    for (const char *suffix : {"", ".z", ".r", ".modes", ".rolls", ".blocks"}) {
      const std::string one = stem + ".1" + suffix, two = stem + ".2" + suffix;
      const std::string diff = compare_files(one, two, 1e-3);
      if (!diff.empty() && mismatch.empty()) mismatch = one + " vs " + two + ": " + diff;
      std::filesystem::remove(one);
      std::filesystem::remove(two);
    }
    std::filesystem::remove(data);
  }
  MPI_Bcast(on_one.data(), kOutputs, MPI_DOUBLE, 0, MPI_COMM_WORLD);
  int mismatched = mismatch.empty() ? 0 : 1;
  MPI_Bcast(&mismatched, 1, MPI_INT, 0, MPI_COMM_WORLD);
  EXPECT_EQ(mismatched, 0) << mismatch;
  EXPECT_EQ(on_one[4], 200.0);    // samples: 4000 steps / 20
  for (int k = 0; k < kOutputs; k++) {
    if (std::isnan(on_one[k])) {
      EXPECT_TRUE(std::isnan(on_two[k])) << "output " << k;
      continue;
    }
    EXPECT_NEAR(on_two[k], on_one[k], 1e-9 * std::fabs(on_one[k]) + 1e-300) << "output " << k;
  }
}

TEST(Mpi, FailedWritingFallsBackWithoutHangingAnyRank)
{
  // issue 15, item 3: only rank 0 writes; its checks and its fallback are
  // shared with every rank (one error on all ranks for an unwritable FILE at
  // the fix's line; a failed writing moves to the fallback on all ranks,
  // without an error on rank 0 alone).
  BedScene scene;
  char dir[512] = {0};
  if (rank() == 0) {
    const std::filesystem::path path = std::filesystem::temp_directory_path() /
                                       ("annulus-mpi-fallback-" + std::to_string(getpid()));
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
    std::snprintf(dir, sizeof(dir), "%s", path.string().c_str());
  }
  MPI_Bcast(dir, sizeof(dir), MPI_CHAR, 0, MPI_COMM_WORLD);
  const std::filesystem::path old = std::filesystem::current_path();
  std::filesystem::current_path(dir);
  std::string error, bad;
  {
    LammpsSession parallel(LammpsSession::Ranks::World);
    parallel.run(two_rank_layout() + bed_scene(scene) +
                 "compute bins all annulus/bin wall walls z 0 0.04 bin 2 2 sigma\n");
    bad = parallel.error_of("fix bad all annulus/ave 10 bins file " + std::string(dir) +
                            "/missing/fields.txt\n");
    error = parallel.error_of(
        "fix fields all annulus/ave 10 bins file /dev/full write 100 block 5\nrun 200\n");
  }
  std::filesystem::current_path(old);
  EXPECT_NE(
      bad.find("Fix annulus/ave: cannot write file '" + std::string(dir) + "/missing/fields.txt'"),
      std::string::npos)
      << "rank " << rank() << ": " << bad;
  EXPECT_EQ(error, "") << "rank " << rank();
  int whole = 0;
  if (rank() == 0) {
    const std::string fallback = std::string(dir) + "/annulus-ave-fields.txt";
    whole = 1;
    for (const char *suffix : {"", ".z", ".r", ".rolls", ".blocks"}) {
      std::ifstream in(fallback + suffix);
      std::string line;
      bool found = false;
      while (std::getline(in, line))
        if (line.rfind("# samples: 20 ", 0) == 0) found = true;
      if (!found) whole = 0;
    }
    std::filesystem::remove_all(dir);
  }
  MPI_Bcast(&whole, 1, MPI_INT, 0, MPI_COMM_WORLD);
  EXPECT_EQ(whole, 1) << "the fallback set is not whole, with 20 samples in every file";
}

}    // namespace

int main(int argc, char **argv)
{
  MPI_Init(&argc, &argv);
  ::testing::InitGoogleTest(&argc, argv);
  // Only rank 0 reports; a failure on any rank fails the run.
  if (rank() != 0) {
    auto &listeners = ::testing::UnitTest::GetInstance()->listeners();
    delete listeners.Release(listeners.default_result_printer());
  }
  int failed = RUN_ALL_TESTS();
  int any_failed = 0;
  MPI_Allreduce(&failed, &any_failed, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  MPI_Finalize();
  return any_failed;
}
