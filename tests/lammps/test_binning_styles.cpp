// compute annulus/bin and fix annulus/ave through LAMMPS: the instantaneous
// per-bin fields of an imposed solid-body rotation match the same averages
// computed here from the gathered atoms, and the fix writes its files with
// the documented header and one row per bin.
#include "scenes.h"

#include "annulus_field_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

#include "library.h"

using namespace annulus_test;

namespace {

constexpr double kOmega = 7.0;    // rad/s

// Rows of the compute's global array (0-based column indices).
enum Column { COL_R, COL_Z, COL_COUNT, COL_ETA, COL_VR, COL_VTHETA, COL_VZ, COL_T2R, COL_T2THETA };

double array_element(LammpsSession &lmp, const char *id, int row, int column)
{
  auto **array = static_cast<double **>(
      lammps_extract_compute(lmp.handle(), id, LMP_STYLE_GLOBAL, LMP_TYPE_ARRAY));
  if (!array) throw std::runtime_error("no global array of compute " + std::string(id));
  return array[row][column];
}

TEST(ComputeAnnulusBin, SolidBodyRotationFields)
{
  BedScene scene;
  scene.grains = 400;
  LammpsSession lmp;
  lmp.run(bed_scene(scene));
  char lines[512];
  std::snprintf(lines, sizeof(lines),
                "variable vx atom -%.17g*y\nvariable vy atom %.17g*x\n"
                "velocity all set v_vx v_vy 0.0 units box\n"
                "compute bins all annulus/bin wall walls z 0 0.03 bin 2 2 sigma\n"
                "run 0\n",
                kOmega, kOmega);
  lmp.run(lines);

  // Bins of 2 sigma = 10 mm asked for: 55 mm of annulus in 6 rings of
  // 9.17 mm (whole bins tile the range), 30 mm of height in 3 layers.
  const std::vector<double> x = lmp.gather("x", 3);
  const std::vector<double> mass = lmp.gather("rmass", 1);
  const int nr = static_cast<int>(std::lround((0.0725 - 0.0175) / 0.01));
  const int nz = static_cast<int>(std::lround(0.03 / 0.01));
  const double dr = (0.0725 - 0.0175) / nr, dz = 0.03 / nz;
  std::vector<double> n(nr * nz, 0.0), sum_r(nr * nz, 0.0), sum_mr2(nr * nz, 0.0);
  for (int i = 0; i < lmp.natoms(); i++) {
    const double r = std::hypot(x[3 * i], x[3 * i + 1]);
    const int ir = std::min(nr - 1, static_cast<int>((r - 0.0175) / dr));
    const int iz = static_cast<int>(x[3 * i + 2] / dz);
    if (iz < 0 || iz >= nz || r < 0.0175) continue;
    const int b = iz * nr + ir;
    n[b] += 1.0;
    sum_r[b] += r;
    sum_mr2[b] += mass[i] * r * r;
  }
  int filled = 0;
  for (int b = 0; b < nr * nz; b++) {
    EXPECT_DOUBLE_EQ(array_element(lmp, "bins", b, COL_COUNT), n[b]) << "bin " << b;
    if (n[b] == 0.0) continue;
    ++filled;
    EXPECT_NEAR(array_element(lmp, "bins", b, COL_VTHETA), kOmega * sum_r[b] / n[b], 1e-12);
    EXPECT_NEAR(array_element(lmp, "bins", b, COL_VR), 0.0, 1e-12);
    EXPECT_NEAR(array_element(lmp, "bins", b, COL_VZ), 0.0, 1e-15);
    EXPECT_NEAR(array_element(lmp, "bins", b, COL_T2THETA),
                0.5 * kOmega * kOmega * sum_mr2[b] / n[b], 1e-12);
  }
  EXPECT_GT(filled, nr * nz / 2) << "too few bins filled to test";
}

std::vector<std::string> read_lines(const std::string &path)
{
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST(FixAnnulusAve, WritesFilesWithHeaderAndOneRowPerBin)
{
  BedScene scene;
  scene.initial_speed = 0.3;
  const std::string file = (std::filesystem::temp_directory_path() /
                            ("annulus-ave-" + std::to_string(getpid()) + ".txt"))
                               .string();
  LammpsSession lmp;
  lmp.run(bed_scene(scene));
  lmp.run("compute bins all annulus/bin wall walls z 0 0.05 bin 1 1 sigma sectors 8\n"
          "fix fields all annulus/ave 10 bins file " +
          file +
          " block 20 reduced yes\n"
          "run 4000");
  EXPECT_EQ(lmp.fix_vector("fields", 4), 400.0);    // samples
  EXPECT_EQ(lmp.fix_vector("fields", 5), 20.0);     // complete blocks

  const std::vector<std::string> bins = read_lines(file);
  ASSERT_FALSE(bins.empty()) << "no file " << file;
  int rows = 0;
  bool columns = false, rolls = false, units = false, criterion = false, walls = false;
  for (const auto &line : bins) {
    if (line.rfind("# columns: ir iz r z count eta", 0) == 0) columns = true;
    if (line.rfind("# rolls: ", 0) == 0) rolls = true;
    if (line.rfind("# roll criterion: wall_band 2 bulk_fraction 0.9", 0) == 0) criterion = true;
    if (line.rfind("# inner wall: ", 0) == 0) walls = true;
    if (line.rfind("# units: reduced", 0) == 0) units = true;
    if (!line.empty() && line[0] != '#') ++rows;
  }
  EXPECT_EQ(bins[0], "# USER-ANNULUS fields, format 2: (r, z) bins");
  EXPECT_TRUE(columns && rolls && units && criterion && walls);
  EXPECT_EQ(rows, 11 * 10);    // 55 mm in 11 rings of 5 mm, 50 mm in 10 layers
  for (const char *suffix : {".z", ".r", ".modes", ".rolls", ".blocks"})
    EXPECT_TRUE(std::filesystem::exists(file + suffix)) << file + suffix;
  // One roll-series row per complete block, and the blocks file reads back
  // into the analysis the fix wrote.
  int series = 0;
  for (const auto &line : read_lines(file + ".rolls"))
    if (!line.empty() && line[0] != '#') ++series;
  EXPECT_EQ(series, 20);
  const annulus::FieldWindow window = annulus::read_field_window(file);
  EXPECT_EQ(window.blocks_in_file, 20);
  const annulus::RollAnalysis again =
      annulus::analyse_rolls(window.grid, window.input, window.criterion);
  EXPECT_EQ(static_cast<double>(again.roll_class), lmp.fix_vector("fields", 0));
  EXPECT_NEAR(again.order, lmp.fix_vector("fields", 8), 1e-5);
  for (const char *suffix : {"", ".z", ".r", ".modes", ".rolls", ".blocks"})
    std::filesystem::remove(file + suffix);
}

}    // namespace

namespace {

// Before the first complete block the fix reports (unclear, no errors)
// instead of failing, and a run shorter than a block still writes files.
TEST(FixAnnulusAve, UsableBeforeTheFirstBlock)
{
  BedScene scene;
  const std::string file = (std::filesystem::temp_directory_path() /
                            ("annulus-early-" + std::to_string(getpid()) + ".txt"))
                               .string();
  LammpsSession lmp;
  lmp.run(bed_scene(scene));
  lmp.run("compute bins all annulus/bin wall walls z 0 0.05 bin 1 1 sigma\n"
          "fix fields all annulus/ave 10 bins file " +
          file +
          " block 100\n"
          "thermo_style custom step f_fields[1] f_fields[5]\n"
          "run 50");
  EXPECT_EQ(lmp.fix_vector("fields", 0), 0.0);    // unclear
  EXPECT_EQ(lmp.fix_vector("fields", 4), 5.0);    // samples
  EXPECT_EQ(lmp.fix_vector("fields", 5), 0.0);    // no complete block
  EXPECT_TRUE(std::filesystem::exists(file));
  EXPECT_TRUE(std::isnan(lmp.fix_vector("fields", 9)));    // no order parameter error yet
  for (const char *suffix : {"", ".z", ".r", ".rolls", ".blocks"})
    std::filesystem::remove(file + suffix);
}

}    // namespace

namespace {

// A grid too coarse for the wall bands (one radial bin): with the default
// wall_band the fix warns once and writes its files without a roll analysis,
// saying why; the same wall_band given explicitly is an error (in
// test_bad_input).
TEST(FixAnnulusAve, NoRollAnalysisOnAGridWithoutRoomForTheBands)
{
  BedScene scene;
  const std::string file = (std::filesystem::temp_directory_path() /
                            ("annulus-coarse-" + std::to_string(getpid()) + ".txt"))
                               .string();
  const std::string lines = bed_scene(scene) +
                            "compute bins all annulus/bin wall walls z 0 0.05 bin 11 1 sigma\n"
                            "fix fields all annulus/ave 10 bins file " +
                            file + " block 5\nrun 200\n";
  const std::string warnings = annulus_test::warnings_of(lines);
  EXPECT_NE(warnings.find("Fix annulus/ave: no roll analysis: the default wall_band 2"),
            std::string::npos)
      << warnings;
  bool skipped = false, unclear = false;
  for (const auto &line : read_lines(file)) {
    if (line.rfind("# roll analysis skipped: wall_band 2", 0) == 0) skipped = true;
    if (line.rfind("# rolls: unclear code 0", 0) == 0) unclear = true;
  }
  EXPECT_TRUE(skipped && unclear);
  for (const char *suffix : {"", ".z", ".r", ".rolls", ".blocks"})
    std::filesystem::remove(file + suffix);
}

}    // namespace
