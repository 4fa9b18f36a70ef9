// compute annulus/bin and fix annulus/ave through LAMMPS: the instantaneous
// per-bin fields of an imposed solid-body rotation match the same averages
// computed here from the gathered atoms, and the fix writes its files with
// the documented header and one row per bin.
#include "scenes.h"

#include "annulus_field_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <unistd.h>
#include <utility>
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

  // Bins of 2 sigma = 10 mm asked for: 55 mm of annulus in 5 rings of
  // 11 mm (whole bins tile the range; 5.5 widths is 5.4999... in floating
  // point), 30 mm of height in 3 layers.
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

// ---------------------------------------------------------------------------
// Issue 15: nothing lost, nothing silently wrong.

namespace {

namespace fs = std::filesystem;

// Scratch directories, removed when the tests end.
struct Scratch {
  std::vector<fs::path> made;
  ~Scratch()
  {
    std::error_code ignored;
    for (const auto &dir : made) fs::remove_all(dir, ignored);
  }
} scratch;

std::string scratch_directory(const std::string &name)
{
  const fs::path dir =
      fs::temp_directory_path() / ("annulus-ave-" + name + "-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  scratch.made.push_back(dir);
  return dir.string();
}

// Runs with the working directory, where the fallback files go, moved to a
// scratch directory.
class WorkingDirectory {
 public:
  explicit WorkingDirectory(const std::string &dir) : old_(fs::current_path())
  {
    fs::current_path(dir);
  }
  ~WorkingDirectory() { fs::current_path(old_); }
  WorkingDirectory(const WorkingDirectory &) = delete;
  WorkingDirectory &operator=(const WorkingDirectory &) = delete;

 private:
  fs::path old_;
};

const std::string kBins = "compute bins all annulus/bin wall walls z 0 0.05 bin 1 1 sigma\n";

std::string header(const std::string &path, const char *key)
{
  for (const auto &line : read_lines(path))
    if (line.rfind(key, 0) == 0) return line;
  return "";
}

int count_of(const std::string &text, const std::string &part)
{
  int n = 0;
  for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

// Every file of a set has the header of one writing with `samples` samples.
void expect_whole_set(const std::string &path, long samples)
{
  const std::string expected = "# samples: " + std::to_string(samples) + " ";
  for (const char *suffix : {"", ".z", ".r", ".rolls", ".blocks"}) {
    ASSERT_TRUE(fs::exists(path + suffix)) << path + suffix;
    EXPECT_EQ(header(path + suffix, "# samples:").rfind(expected, 0), 0u)
        << path + suffix << ": " << header(path + suffix, "# samples:");
  }
  EXPECT_NO_THROW(annulus::read_field_window(path));
}

}    // namespace

TEST(FixAnnulusAve, UnwritableFileIsAnErrorWhenTheFixIsDefined)
{
  // issue 15, item 3: found at the fix's line, not after the run, naming
  // the path and the system's reason.
  const std::string dir = scratch_directory("unwritable");
  fs::create_directories(dir + "/companion/fields.txt.z");
  std::ofstream(dir + "/plain") << "x";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {dir + "/missing/fields.txt",
       "cannot write in " + dir + "/missing: No such file or directory"},
      {dir, dir + " is a directory"},
      {"", "an empty file name"},
      {dir + "/companion/fields.txt",
       dir + "/companion/fields.txt.z: " + dir + "/companion/fields.txt.z is a directory"},
      {dir + "/plain/fields.txt", dir + "/plain is not a directory"},
  };
  for (const auto &[file, reason] : cases) {
    LammpsSession lmp;
    lmp.run(bed_scene(BedScene()) + kBins);
    const std::string error =
        lmp.error_of("fix fields all annulus/ave 10 bins file \"" + file + "\"\n");
    EXPECT_NE(error.find("Fix annulus/ave: cannot write file '" + file + "': " + reason),
              std::string::npos)
        << error;
  }
}

TEST(FixAnnulusAve, DevNullStaysADeviceAndTakesTheWholeSet)
{
  // issue 15, item 3: /dev/null is written in place (all the set into it),
  // stays a character device, and needs no fallback.
  const std::string dir = scratch_directory("dev-null");
  WorkingDirectory here(dir);
  const std::string warnings =
      warnings_of(bed_scene(BedScene()) +
                  "compute bins all annulus/bin wall walls z 0 0.05 bin 1 1 sigma sectors 8\n"
                  "fix fields all annulus/ave 10 bins file /dev/null write 100\nrun 200\n");
  EXPECT_EQ(warnings.find("annulus/ave"), std::string::npos) << warnings;
  struct stat st;
  ASSERT_EQ(stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
  EXPECT_FALSE(fs::exists("/dev/null.z"));
  EXPECT_TRUE(fs::is_empty(dir));    // no fallback
}

TEST(FixAnnulusAve, FullDiskKeepsTheAveragesInAFallback)
{
  // issue 15, item 3: a failed writing (here ENOSPC of /dev/full, at every
  // writing) does not stop the run and lose the window: the whole set goes
  // to annulus-ave-ID.txt in the working directory, said once.
  const std::string dir = scratch_directory("full");
  WorkingDirectory here(dir);
  const std::string warnings =
      warnings_of(bed_scene(BedScene()) + kBins +
                  "fix fields all annulus/ave 10 bins file /dev/full write 100 block 5\n"
                  "run 300\nrun 100\n");
  const std::string fallback = dir + "/annulus-ave-fields.txt";
  EXPECT_EQ(count_of(warnings, "Fix annulus/ave:"), 1) << warnings;
  EXPECT_NE(warnings.find("Fix annulus/ave: cannot write /dev/full: No space left on device; the "
                          "averages are written to " +
                          fallback + " instead"),
            std::string::npos)
      << warnings;
  expect_whole_set(fallback, 40);
}

TEST(FixAnnulusAve, FifoWithoutAReaderDoesNotHangTheRun)
{
  // issue 15, item 3: a FIFO is written in place, but without a reader the
  // writing would wait for ever; it fails at once and the set goes to the
  // fallback.
  const std::string dir = scratch_directory("fifo");
  WorkingDirectory here(dir);
  const std::string fifo = dir + "/fields.fifo";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  const std::string warnings =
      warnings_of(bed_scene(BedScene()) + kBins + "fix fields all annulus/ave 10 bins file " +
                  fifo + " block 5\nrun 200\n");
  EXPECT_NE(warnings.find("Fix annulus/ave: cannot write " + fifo +
                          ": a FIFO that no process is reading; the averages are written to " +
                          dir + "/annulus-ave-fields.txt instead"),
            std::string::npos)
      << warnings;
  expect_whole_set(dir + "/annulus-ave-fields.txt", 20);
  struct stat st;
  ASSERT_EQ(stat(fifo.c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));
}

TEST(FixAnnulusAve, DirectoryRemovedDuringARunKeepsTheAveragesInAFallback)
{
  // issue 15, item 3: the directory of FILE exists when the fix is defined
  // and vanishes before the end of the run (between the two halves of a
  // `run every` without init): the final writing goes to the fallback, with
  // every sample.
  const std::string dir = scratch_directory("vanishing"), work = scratch_directory("vanishing-cwd");
  WorkingDirectory here(work);
  const std::string file = dir + "/out/fields.txt";
  fs::create_directories(dir + "/out");
  const std::string warnings = warnings_of(
      bed_scene(BedScene()) + kBins + "fix fields all annulus/ave 10 bins file " + file +
      " block 5\nrun 400 pre no post no every 200 \"shell /bin/rm -rf " + dir + "/out\"\n");
  EXPECT_FALSE(fs::exists(dir + "/out"));
  EXPECT_NE(warnings.find("Fix annulus/ave: cannot write " + file + ": cannot write in " + dir +
                          "/out: No such file or directory; the averages are written to " + work +
                          "/annulus-ave-fields.txt instead"),
            std::string::npos)
      << warnings;
  expect_whole_set(work + "/annulus-ave-fields.txt", 40);
}

TEST(FixAnnulusAve, DirectoryRemovedBetweenRuns)
{
  // issue 15, item 3: checked again when the fix is initialised. With
  // averages to keep they go to the fallback at once (the old files went
  // with the directory); with none it is an error naming the path.
  const std::string dir = scratch_directory("between"), work = scratch_directory("between-cwd");
  WorkingDirectory here(work);
  const std::string file = dir + "/out/fields.txt";
  fs::create_directories(dir + "/out");
  {
    LammpsSession lmp;
    lmp.run(bed_scene(BedScene()) + kBins + "fix fields all annulus/ave 10 bins file " + file +
            " block 5\nrun 200\n");
    expect_whole_set(file, 20);
    fs::remove_all(dir + "/out");
    lmp.run("run 200");
    expect_whole_set(work + "/annulus-ave-fields.txt", 40);
  }
  fs::create_directories(dir + "/out");
  LammpsSession lmp;
  lmp.run(bed_scene(BedScene()) + kBins + "fix fields all annulus/ave 10 bins file " + file + "\n");
  fs::remove_all(dir + "/out");
  const std::string error = lmp.error_of("run 100\n");
  EXPECT_NE(error.find("Fix annulus/ave: cannot write file '" + file + "': cannot write in " + dir +
                       "/out: No such file or directory"),
            std::string::npos)
      << error;
}

TEST(FixAnnulusAve, AveragesLostOnlyWhenNoFallbackTakesThem)
{
  // issue 15, item 3: FILE (/dev/full), the working directory (removed) and
  // the temporary directory (TMPDIR missing) all fail: an error that says
  // the averages are lost and why each place failed.
  const std::string work = scratch_directory("lost-cwd");
  const char *old_tmpdir = std::getenv("TMPDIR");
  const std::string saved_tmpdir = old_tmpdir ? old_tmpdir : "";
  std::string error;
  {
    // MPI is started (with its session directory in TMPDIR) before TMPDIR
    // is moved.
    {
      LammpsSession start_mpi;
    }
    WorkingDirectory here(work);
    setenv("TMPDIR", "/nonexistent-annulus-tmpdir", 1);
    LammpsSession lmp;
    const std::string lines =
        bed_scene(BedScene()) + kBins + "fix fields all annulus/ave 10 bins file /dev/full\n";
    error = lmp.error_of(lines);
    if (old_tmpdir)
      setenv("TMPDIR", saved_tmpdir.c_str(), 1);
    else
      unsetenv("TMPDIR");
    ASSERT_EQ(error, "");
    fs::remove(work);
    error = lmp.error_of("run 100\n");
  }
  EXPECT_NE(error.find("Fix annulus/ave: the averages of 10 samples are lost: cannot write "
                       "/dev/full: No space left on device; cannot write " +
                       work + "/annulus-ave-fields.txt: cannot write in " + work +
                       ": No such file or directory"),
            std::string::npos)
      << error;
}

TEST(FixAnnulusAve, ReplacedComputeThatBinsOtherwiseIsAnError)
{
  // issue 15, item 16: a compute replaced under the same ID must bin as the
  // one averaged: another grid, sectors, weighting, diameter or group is an
  // error at the next run (the weighting was silently ignored before).
  const std::string dir = scratch_directory("replaced");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"wall walls z 0 0.05 bin 1 1 sigma", ""},
      {"wall walls z 0 0.05 bin 1 1 sigma weighting overlap", "weighting centre, now overlap"},
      {"wall walls z 0 0.05 bin 0.005 0.005 box diameter 0.006", "diameter 0.005, now 0.006"},
      {"wall walls z 0 0.05 bin 1 1 sigma sectors 8", "sectors 1, now 8"},
      {"wall walls z 0 0.05 bin 2 2 sigma", "nr 11, now 5; nz 10, now 5"},
  };
  for (const auto &[replacement, difference] : cases) {
    LammpsSession lmp;
    lmp.run(bed_scene(BedScene()) + kBins + "fix fields all annulus/ave 10 bins file " + dir +
            "/fields.txt\nrun 20\nuncompute bins\n");
    const std::string error =
        lmp.error_of("compute bins all annulus/bin " + replacement + "\nrun 20\n");
    if (difference.empty()) {
      EXPECT_EQ(error, "") << replacement;
      continue;
    }
    EXPECT_NE(error.find("Fix annulus/ave: compute bins was replaced by one that bins otherwise (" +
                         difference + ")"),
              std::string::npos)
        << error;
  }
  LammpsSession lmp;
  lmp.run(bed_scene(BedScene()) + "group some id <= 100\n" + kBins +
          "fix fields all annulus/ave 10 bins file " + dir +
          "/fields.txt\nrun 20\n"
          "uncompute bins\ncompute bins some annulus/bin wall walls z 0 0.05 bin 1 1 sigma\n");
  const std::string error = lmp.error_of("run 20\n");
  EXPECT_NE(error.find("(group all, now some)"), std::string::npos) << error;
}

TEST(ComputeAnnulusBin, TwoDimensionalSimulationIsRefused)
{
  // issue 15, item 10: with dimension 2 the bins' volumes (and eta) were
  // those of 3-d rings.
  LammpsSession lmp;
  lmp.run("units si\ndimension 2\natom_style sphere\nboundary f f p\n"
          "region box block -0.1 0.1 -0.1 0.1 -0.01 0.01\ncreate_box 1 box\n"
          "create_atoms 1 single 0.03 0.0 0.0\nset atom * diameter 0.005 density 2500\n");
  const std::string error =
      lmp.error_of("compute bins all annulus/bin radii 0.0175 0.0725 z -0.01 0.01 bin 1 1 sigma\n");
  EXPECT_NE(error.find("Compute annulus/bin: needs a 3-d simulation (annular bins, grains as "
                       "spheres); got dimension 2"),
            std::string::npos)
      << error;
}

TEST(ComputeAnnulusBin, BinWidthsGivingTooManyBinsAreRefused)
{
  // issue 15, item 11: `bin 1e-30 1 box` made one radial bin silently; the
  // error names the keyword, the value and the count.
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"bin 1e-30 1 box",
       "radial bin width 1e-30 in 'bin 1e-30 1 box': width 1e-30 gives 5.5e+28 bins over 0.055, "
       "more than the 10000000 allowed"},
      {"bin 0.01 1e-30 box", "vertical bin width 1e-30 in 'bin 0.01 1e-30 box': width 1e-30"},
      {"bin 1e-30 1 sigma", "radial bin width 1e-30 in 'bin 1e-30 1 sigma' (sigma 0.005): width "
                            "5e-33 gives 1.1e+31 bins"},
      {"bin 1e-5 1e-5 box",
       "'bin 1e-5 1e-5 box': 5500 x 5000 = 27500000 bins, more than the 10000000 allowed"},
  };
  for (const auto &[bins, message] : cases) {
    LammpsSession lmp;
    lmp.run(bed_scene(BedScene()));
    const std::string error =
        lmp.error_of("compute bins all annulus/bin wall walls z 0 0.05 " + bins + "\n");
    EXPECT_NE(error.find("Compute annulus/bin: " + message), std::string::npos) << error;
  }
}
