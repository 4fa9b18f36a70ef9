// Restart continuity: run 2N steps, or run N, write a restart, read it into
// a new LAMMPS and run N: the same base position and the same tallies. The
// base position is an exact function of the restored time and must agree to
// round-off; the tallies depend on the trajectory, which a restart continues
// bit for bit only up to summation order, so they are compared to 1e-9.
#include "scenes.h"

#include "annulus_drive.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <unistd.h>
#include <vector>

using namespace annulus_test;

namespace {

struct Tallies {
  double base_height, base_velocity, base_work, base_dissipated, inner_dissipated, outer_dissipated;
};

Tallies read_tallies(LammpsSession &lmp)
{
  return {lmp.fix_vector("base", 0), lmp.fix_vector("base", 1),  lmp.fix_vector("base", 2),
          lmp.fix_vector("base", 3), lmp.fix_vector("walls", 0), lmp.fix_vector("walls", 1)};
}

TEST(Restart, ContinuesDriveAndTallies)
{
  BedScene scene;
  scene.initial_speed = 0.2;
  // Step 11000 is 22 ms: grains have hit the base and the walls, and the
  // sawtooth (period 20 ms) is mid-ramp.
  const int half = 11000;
  Tallies straight;
  {
    LammpsSession lmp;
    lmp.run(bed_scene(scene));
    lmp.run("run " + std::to_string(2 * half));
    straight = read_tallies(lmp);
  }
  const std::string file =
      (std::filesystem::temp_directory_path() / ("annulus-restart-" + std::to_string(getpid())))
          .string();
  {
    LammpsSession lmp;
    lmp.run(bed_scene(scene));
    lmp.run("run " + std::to_string(half));
    // Tallies that are already under way, so that restoring them is tested.
    EXPECT_GT(lmp.fix_vector("base", 2), 0.0);
    EXPECT_GT(lmp.fix_vector("walls", 1), 0.0);
    lmp.run("write_restart " + file);
  }
  Tallies restarted;
  {
    LammpsSession lmp;
    lmp.run("read_restart " + file +
            "\n"
            "comm_modify vel yes\n"
            "neighbor 0.001 bin\n"
            "fix integrate all nve/sphere\n"
            "fix gravity all gravity 9.81 vector 0 0 -1\n"
            "fix base all annulus/base granular hooke 1e5 0.91 drive sawtooth 1.12e-3 50\n"
            "fix walls all annulus/wall granular hooke 1e5 0.79 inner 0.0175 outer 0.0725\n"
            "run " +
            std::to_string(half));
    restarted = read_tallies(lmp);
  }
  std::filesystem::remove(file);

  EXPECT_GT(straight.base_work, 0.0);
  EXPECT_GT(straight.base_dissipated, 0.0);
  EXPECT_NEAR(restarted.base_height, straight.base_height, 1e-15);
  EXPECT_DOUBLE_EQ(restarted.base_velocity, straight.base_velocity);
  EXPECT_NEAR(restarted.base_work, straight.base_work, 1e-9 * straight.base_work);
  EXPECT_NEAR(restarted.base_dissipated, straight.base_dissipated, 1e-9 * straight.base_dissipated);
  EXPECT_NEAR(restarted.inner_dissipated, straight.inner_dissipated,
              1e-9 * straight.base_dissipated);
  EXPECT_NEAR(restarted.outer_dissipated, straight.outer_dissipated,
              1e-9 * straight.base_dissipated);
}

}    // namespace

namespace {

// A grain sliding on a static base with friction (tangential linear_history,
// whose per-grain history the restart file holds), in contact when the file
// is written.
const std::string kSlidingModel = "hooke 1e5 0.5 tangential linear_history 2e4 0.5 0.3";

std::string sliding_grain(const std::string &model)
{
  return granular_box(0.1, -0.05, 0.1, 1e5, 0.91, 2e-6) +
         "create_atoms 1 single 0.045 0 0.0024999816 units box\n"
         "set atom 1 diameter 0.005\nset atom 1 mass 1.874e-4\n"
         "velocity all set 0.1 0 0 units box\n"
         "fix base all annulus/base granular " +
         model + " drive sawtooth 0 50\n";
}

std::string restart_file(const std::string &tag)
{
  return (std::filesystem::temp_directory_path() /
          ("annulus-restart-" + tag + "-" + std::to_string(getpid())))
      .string();
}

// Writes the restart file after 2000 steps of the sliding grain with the
// given model.
void write_sliding(const std::string &file, const std::string &model)
{
  LammpsSession lmp;
  lmp.run(sliding_grain(model) + "run 2000\n");
  ASSERT_EQ(lmp.fix_vector("base", 4), 1.0) << "the grain should touch the base";
  lmp.run("write_restart " + file);
}

// Reads it and defines the base with another model; "" when that passes.
std::string read_with(const std::string &file, const std::string &model, int steps = 100)
{
  LammpsSession lmp;
  return lmp.error_of("read_restart " + file +
                      "\ncomm_modify vel yes\nneighbor 0.001 bin\n"
                      "fix integrate all nve/sphere\n"
                      "fix gravity all gravity 9.81 vector 0 0 -1\n"
                      "fix base all annulus/base granular " +
                      model + " drive sawtooth 0 50\nrun " + std::to_string(steps));
}

// Issue 15, item 9: read_restart with another tangential model read the
// per-atom history out of its block (valgrind: uninitialised reads; the
// trajectory changed). The restart file now holds the layout of the history,
// and a history of one model that another model cannot use is refused with
// a clear error; a model without history drops the file's, and a model with
// history starts from none where the file's model kept none.
TEST(Restart, AnotherTangentialModelIsRefusedOrConverted)
{
  const std::string file = restart_file("tangential");
  write_sliding(file, kSlidingModel);
  // Another model with a history of the same size and one of another size.
  for (const std::string other : {"tangential linear_history_classic 2e4 0.5 0.3",
                                  "tangential mindlin_rescale 2e4 0.5 0.3"}) {
    const std::string error = read_with(file, "hooke 1e5 0.5 " + other);
    EXPECT_NE(error.find("Fix annulus/base: the restart file holds the per-grain contact history "
                         "of tangential model linear_history (3 values per grain and surface)"),
              std::string::npos)
        << error;
    EXPECT_NE(error.find(other.substr(11, other.find(' ', 11) - 11)), std::string::npos) << error;
    EXPECT_NE(error.find("another ID"), std::string::npos) << error;
  }
  // The same model, a model without history, and other coefficients of the
  // same model (the history is the model's, not its coefficients') pass.
  EXPECT_EQ(read_with(file, kSlidingModel), "");
  EXPECT_EQ(read_with(file, "hooke 1e5 0.5 tangential linear_nohistory 0.5 0.3"), "");
  EXPECT_EQ(read_with(file, "hooke 1e5 0.5 tangential linear_history 3e4 0.5 0.3"), "");
  std::filesystem::remove(file);

  // A file without history read with a model that keeps one: it starts from
  // none, as a contact that begins now.
  const std::string smooth = restart_file("smooth");
  write_sliding(smooth, "hooke 1e5 0.5");
  EXPECT_EQ(read_with(smooth, kSlidingModel), "");
  std::filesystem::remove(smooth);
}

// Issue 15, item 8 (with item 9's layout): a restart written in the middle
// of a contact continues it exactly as one run does: the file holds the
// force of the last step and the state it left, and the first setup gives
// that force again (before, it re-evaluated the contact with the full-step
// velocity).
TEST(Restart, ContinuesAContactInProgressExactly)
{
  const std::string file = restart_file("contact");
  std::vector<double> straight, restarted;
  {
    LammpsSession lmp;
    lmp.run(sliding_grain(kSlidingModel) + "run 4000\n");
    straight = lmp.gather("v", 3);
    straight.push_back(lmp.fix_vector("base", 3));
  }
  write_sliding(file, kSlidingModel);
  {
    LammpsSession lmp;
    lmp.run("read_restart " + file +
            "\ncomm_modify vel yes\nneighbor 0.001 bin\n"
            "fix integrate all nve/sphere\n"
            "fix gravity all gravity 9.81 vector 0 0 -1\n"
            "fix base all annulus/base granular " +
            kSlidingModel + " drive sawtooth 0 50\nrun 2000");
    restarted = lmp.gather("v", 3);
    restarted.push_back(lmp.fix_vector("base", 3));
  }
  std::filesystem::remove(file);
  ASSERT_GT(straight[0], 0.01) << "the grain should still slide";
  for (size_t k = 0; k < straight.size(); k++)
    EXPECT_NEAR(restarted[k], straight[k], 1e-12 * std::fabs(straight[k]) + 1e-300)
        << "value " << k;
}

}    // namespace

namespace {

// Issue 15, item 16: docs/fix_annulus_base.rst says that reset_timestep
// (which changes the simulation time) moves the base, but LAMMPS refused it
// ("Cannot reset timestep with time-dependent fix"): the fixes follow the
// simulation time, not the step count, and now allow it; the base is then
// where the drive puts it at the new time.
TEST(ResetTimestep, MovesTheBaseToTheNewTime)
{
  const annulus::BaseDrive drive(annulus::DriveShape::Sawtooth, 1e-3, 50.0);
  LammpsSession lmp;
  lmp.run(granular_box(0.1, -0.05, 0.1, 1e5, 0.91, 2e-6) +
          "create_atoms 1 single 0.045 0 0.02 units box\n"
          "set atom 1 diameter 0.005\nset atom 1 mass 1.874e-4\n"
          "fix base all annulus/base granular hooke 1e5 0.5 drive sawtooth 1e-3 50\n"
          "fix walls all annulus/wall granular hooke 1e5 0.5 inner 0.0175 outer 0.0725\n"
          "run 1000");
  EXPECT_NEAR(lmp.fix_vector("base", 0), drive.position(2e-3), 1e-15);
  // Back to step 0: LAMMPS zeroes the time.
  ASSERT_EQ(lmp.error_of("reset_timestep 0"), "");
  EXPECT_NEAR(lmp.fix_vector("base", 0), drive.position(0.0), 1e-15);
  // Forward: the time advances as if the steps had been taken.
  ASSERT_EQ(lmp.error_of("reset_timestep 4000"), "");
  EXPECT_NEAR(lmp.equal("time"), 8e-3, 1e-15);
  EXPECT_NEAR(lmp.fix_vector("base", 0), drive.position(8e-3), 1e-15);
  EXPECT_DOUBLE_EQ(lmp.fix_vector("base", 1), drive.velocity(8e-3));
  // An explicit time, and a run from there.
  ASSERT_EQ(lmp.error_of("reset_timestep 100 time 0.0035\nrun 100"), "");
  EXPECT_NEAR(lmp.fix_vector("base", 0), drive.position(0.0035 + 100 * 2e-6), 1e-15);
}

}    // namespace
