// Restart continuity: run 2N steps, or run N, write a restart, read it into
// a new LAMMPS and run N: the same base position and the same tallies. The
// base position is an exact function of the restored time and must agree to
// round-off; the tallies depend on the trajectory, which a restart continues
// bit for bit only up to summation order, so they are compared to 1e-9.
#include "scenes.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <unistd.h>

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
