// Whole scenes under stress (short versions of bench/stress/stress_runs.py):
// each failure must be reported, not silent. fix annulus/base's energy check
// warns when the grains gain more energy than the boundaries supplied
// (grain-grain contacts with e <= 1 can only dissipate) and stops when the
// energy is not finite; it must stay quiet in healthy scenes, also when the
// walls inject energy (e > 1).
#include "annulus_stability.h"
#include "scenes.h"

#include "library.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string>
#include <unistd.h>

using namespace annulus_test;

namespace {

// Outputs of fix annulus/base (0-based), see docs/fix_annulus_base.rst.
constexpr int kBaseWork = 2, kEnergyResidual = 7, kEnergyExcess = 8, kBaseRunOverlap = 9;
constexpr int kWallRunOverlap = 8;
constexpr double kMass = 1.874e-4, kDiameter = 0.005, kInner = 0.0175, kOuter = 0.0725;

bool has(const std::string &text, const std::string &word)
{
  return text.find(word) != std::string::npos;
}

// Runs the lines in the session and returns the WARNING lines they logged.
std::string run_logged(LammpsSession &lmp, const std::string &lines)
{
  const std::string log = (std::filesystem::temp_directory_path() /
                           ("annulus-stress-" + std::to_string(getpid()) + ".log"))
                              .string();
  lmp.run("log " + log);
  const std::string error = lmp.error_of(lines);
  lmp.run("log none");
  std::ifstream in(log);
  std::string line, warnings;
  while (std::getline(in, line))
    if (has(line, "WARNING")) warnings += line + "\n";
  std::filesystem::remove(log);
  if (!error.empty()) throw std::runtime_error(error + "\n" + warnings);
  return warnings;
}

// Grain-grain Hooke contact time of the bed scenes (m_eff = m/2, e = 0.91).
double grain_contact_time(double stiffness)
{
  const double log_e = std::log(0.91);
  return std::sqrt(0.5 * kMass * (M_PI * M_PI + log_e * log_e) / stiffness);
}

// Every grain finite, inside the annulus and above the lowest base position.
void expect_all_inside(LammpsSession &lmp, int grains)
{
  ASSERT_EQ(lmp.natoms(), grains) << "grains lost";
  const std::vector<double> x = lmp.gather("x", 3), v = lmp.gather("v", 3);
  for (int i = 0; i < grains; i++) {
    for (int k = 0; k < 3; k++) {
      ASSERT_TRUE(std::isfinite(x[3 * i + k])) << "atom " << i + 1;
      ASSERT_TRUE(std::isfinite(v[3 * i + k])) << "atom " << i + 1;
    }
    const double r = std::hypot(x[3 * i], x[3 * i + 1]);
    EXPECT_GT(r, kInner) << "atom " << i + 1 << " inside the inner wall";
    EXPECT_LT(r, kOuter) << "atom " << i + 1 << " outside the outer wall";
  }
}

/* ---- the error model of the timestep warning --------------------------- */

TEST(TimestepErrorModel, MatchesTheMeasuredLimits)
{
  using annulus::NormalLaw;
  // The measured 1% limits (docs/contact_models.rst, "Stability limits").
  EXPECT_NEAR(annulus::restitution_error_estimate(NormalLaw::Hooke, 0.91, 13.1), 0.01, 1e-12);
  EXPECT_NEAR(annulus::restitution_error_estimate(NormalLaw::Hooke, 0.1, 35.4), 0.01, 1e-12);
  EXPECT_NEAR(annulus::restitution_error_estimate(NormalLaw::Hertz, 0.1, 100.4), 0.01, 1e-12);
  // The recommended dt = t_c/20 of the grain-grain contact gives the walls
  // sqrt(2) x 20 = 28 steps: below 0.5% for e >= 0.5 (Hooke), above for 0.1-0.2.
  for (double e : {0.5, 0.79, 0.91, 1.2})
    EXPECT_LT(annulus::restitution_error_estimate(NormalLaw::Hooke, e, 28.0), 0.005) << e;
  for (double e : {0.1, 0.2})
    EXPECT_GT(annulus::restitution_error_estimate(NormalLaw::Hooke, e, 28.0), 0.005) << e;
  // More damping needs more steps, and the inverse is consistent.
  EXPECT_GT(annulus::steps_for_one_percent_error(NormalLaw::Hooke, 0.15),
            annulus::steps_for_one_percent_error(NormalLaw::Hooke, 0.3));
  const double n = annulus::steps_for_restitution_error(NormalLaw::Hertz, 0.62, 0.005);
  EXPECT_NEAR(annulus::restitution_error_estimate(NormalLaw::Hertz, 0.62, n), 0.005, 1e-12);
}

TEST(TimestepErrorModel, EnergyBudgetFlagsARiseAboveTheLowestBalance)
{
  annulus::EnergyBudget budget(0.02, 0.01);
  budget.start(1.0, 0.0, 0.0);
  // The base supplies 0.5 J, grain-grain contacts dissipate 0.2 J.
  EXPECT_EQ(budget.check(1.3, 0.5, 0.0, 1.0), 0.0);
  EXPECT_NEAR(budget.residual(), -0.2, 1e-12);
  // Then 0.05 J appear from nowhere: 0.05 - 0.02 x 0 over a tolerance 0.01.
  EXPECT_NEAR(budget.check(1.35, 0.5, 0.0, 1.0), 5.0, 1e-9);
  // A gain within the tally error of the energy passed is no excess.
  annulus::EnergyBudget passing(0.02, 0.01);
  passing.start(1.0, 0.0, 0.0);
  EXPECT_EQ(passing.check(1.0 + 1.01, 1.0, 0.0, 1.0), 0.0);
}

/* ---- the energy check in scenes ---------------------------------------- */

// Warnings of a 200-grain bed started at 0.3 m/s rms and run for `seconds`,
// with the walls' restitution and dt = t_c / steps_per_contact (grain-grain).
std::string bed_warnings(double steps_per_contact, double wall_restitution, double seconds)
{
  BedScene scene;
  scene.initial_speed = 0.3;
  scene.inner_restitution = scene.outer_restitution = wall_restitution;
  scene.timestep = grain_contact_time(scene.stiffness) / steps_per_contact;
  return warnings_of(bed_scene(scene) + "run " +
                     std::to_string(static_cast<long>(std::lround(seconds / scene.timestep))));
}

TEST(EnergyCheck, WarnsWhenTheTimestepIsFarTooLarge)
{
  // At t_c/2 the grain-grain contacts create energy (measured: the excess
  // reaches about 5 times the tolerance in 0.05 s of the monolayer), yet
  // no grain crosses a surface in this short run: only the check says so.
  const std::string warnings = bed_warnings(2.0, 0.79, 0.1);
  EXPECT_TRUE(has(warnings, "Fix annulus/base: energy was created on step")) << warnings;
  EXPECT_EQ(warnings.find("energy was created", warnings.find("energy was created") + 1),
            std::string::npos)
      << "warned more than once per run:\n"
      << warnings;
}

TEST(EnergyCheck, QuietInAHealthyBed)
{
  // dt = t_c/20 of the grain-grain contact: the walls get 28 steps.
  const std::string warnings = bed_warnings(20.0, 0.79, 0.1);
  EXPECT_EQ(warnings, "");
}

TEST(EnergyCheck, QuietWhenTheWallsInjectEnergy)
{
  BedScene scene;
  scene.initial_speed = 0.3;
  scene.inner_restitution = scene.outer_restitution = 1.2;
  scene.timestep = grain_contact_time(scene.stiffness) / 20.0;
  LammpsSession lmp;
  const std::string warnings = run_logged(lmp, bed_scene(scene) + "run 25000");    // 0.12 s
  // The walls gave energy (negative dissipation), the budget counted it.
  EXPECT_LT(lmp.fix_vector("walls", 1), 0.0) << "the outer wall injected no energy";
  EXPECT_LT(lmp.fix_vector("base", kEnergyExcess), 1.0);
  EXPECT_LT(lmp.fix_vector("base", kEnergyResidual), 0.0)
      << "the grain-grain contacts (e = 0.91) must show as a loss";
  EXPECT_FALSE(has(warnings, "energy was created")) << warnings;
}

TEST(EnergyCheck, StopsWhenTheEnergyIsNotFinite)
{
  // A NaN spin escapes the boundary fixes' position and velocity checks;
  // the energy check stops the run on its next check step.
  LammpsSession lmp;
  lmp.run(granular_box(0.1, -0.05, 0.2, 1e5, 0.91, 2e-6));
  lmp.run("create_atoms 1 single 0.03 0 0.02 units box\n"
          "create_atoms 1 single -0.03 0 0.02 units box\n"
          "set type 1 diameter 0.005\nset type 1 mass 1.874e-4\n"
          "fix base all annulus/base granular hooke 1e5 0.9 drive sawtooth 0.001 50 "
          "energy_check 10\n"
          "run 0");
  double omega[6] = {0.0, 0.0, std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0, 0.0};
  lammps_scatter_atoms(lmp.handle(), "omega", 1, 3, omega);
  const std::string error = lmp.error_of("run 100");
  EXPECT_TRUE(has(error, "Fix annulus/base: the energy of the grains is not finite on step"))
      << error;
}

/* ---- grains started overlapping, violent drive, dense bed ------------- */

// The monolayer's beads, walls and base, with 200 grains created at random
// between heights z_lo and z_hi (create_atoms random with `options`).
std::string random_monolayer_scene(double z_lo, double z_hi, const std::string &options)
{
  char fill[512];
  std::snprintf(fill, sizeof(fill),
                "region outer_fill cylinder z 0 0 0.0695 %g %g\n"
                "region inner_fill cylinder z 0 0 0.0205 %g %g side out\n"
                "region fill intersect 2 outer_fill inner_fill\n"
                "create_atoms 1 random 200 8231 fill%s\n",
                z_lo, z_hi, z_lo, z_hi, options.c_str());
  return granular_box(0.08, -0.01, 0.3, 1e5, 0.91, grain_contact_time(1e5) / 20.0) + fill +
         "set type 1 diameter 0.005\nset type 1 mass 1.874e-4\n"
         "fix base all annulus/base granular hooke 1e5 0.91 drive sawtooth 1.12e-3 50\n"
         "fix walls all annulus/wall granular hooke 1e5 0.79 inner 0.0175 outer 0.0725\n";
}

TEST(StressScene, OverlappingStartIsWarnedAndLosesNothing)
{
  // 200 grains dropped at random into a 7 mm layer with no overlap test: they
  // overlap each other, and the base by up to 10% of a diameter. The run may
  // go on or stop with an error naming the grain that crossed a surface;
  // either way it was warned of, and no grain is lost or NaN.
  LammpsSession lmp;
  const std::string lines = random_monolayer_scene(0.002, 0.009, "") + "run 20000\n";
  std::string warnings, error;
  try {
    warnings = run_logged(lmp, lines);
  } catch (const std::runtime_error &e) {
    error = e.what();
    warnings = error;
  }
  EXPECT_TRUE(has(warnings, "WARNING: Fix annulus/base: atom") &&
              has(warnings, "overlaps the base by"))
      << warnings;
  if (!error.empty())
    EXPECT_TRUE(has(error, "ERROR") && has(error, "Fix annulus/") && has(error, ": atom "))
        << error;
  else
    EXPECT_FALSE(has(warnings, "energy was created")) << warnings;
  ASSERT_EQ(lmp.natoms(), 200) << "grains lost";
  for (double value : lmp.gather("x", 3)) ASSERT_TRUE(std::isfinite(value));
  for (double value : lmp.gather("v", 3)) ASSERT_TRUE(std::isfinite(value));
}

TEST(StressScene, OverlappingGrainsAboveTheBaseSeparateWithoutEnergyCreated)
{
  // Milder: overlaps of up to 0.6% of a diameter (an overlap test at 0.994
  // sigma) and none at the base. Their elastic energy, released at up to
  // about 1 m/s, goes into motion (counted by the energy check) and the run
  // goes on.
  LammpsSession lmp;
  const std::string lines =
      random_monolayer_scene(0.003, 0.010, " overlap 0.00497 maxtry 1000") + "run 0\n";
  lmp.run(lines);
  // Over twice the energy check's tolerance (1% of the grains' weight x
  // diameter at rest): left uncounted, its release would warn.
  const double stored = pair_contact_energy(lmp, 1e5);
  const double weight_scale = 200 * kMass * 9.81 * kDiameter;
  EXPECT_GT(stored, 0.02 * weight_scale);
  EXPECT_LT(stored, 100 * weight_scale);
  std::printf("overlapping start: grain-grain elastic energy %.3g J, weight x diameter %.3g J\n",
              stored, weight_scale);
  const std::string warnings = run_logged(lmp, "run 20000");
  EXPECT_FALSE(has(warnings, "energy was created")) << warnings;
  expect_all_inside(lmp, 200);
  EXPECT_LT(lmp.fix_vector("base", kEnergyExcess), 1.0);
}

TEST(StressScene, ViolentDriveKeepsTheGrainsInside)
{
  // Base speed 4 A f = 3 m/s (14 times the monolayer's): deep impacts,
  // grains flung high, none through a surface.
  BedScene scene;
  scene.initial_speed = 0.3;
  scene.timestep = grain_contact_time(scene.stiffness) / 20.0;
  // The top grows with the grains ("m"), which fly up to 0.5 m.
  std::string lines = bed_scene(scene);
  lines.replace(lines.find("boundary f f f"), 14, "boundary f f m");
  LammpsSession lmp;
  lmp.run(lines + "unfix base\n"
                  "fix base all annulus/base granular hooke 1e5 0.91 drive sawtooth 5e-3 150\n"
                  "run 20000");    // 0.1 s, 15 periods
  expect_all_inside(lmp, scene.grains);
  EXPECT_GT(lmp.fix_vector("base", kBaseWork), 0.0);
  EXPECT_LT(lmp.fix_vector("base", kEnergyExcess), 1.0);
  const double overlap =
      std::max(lmp.fix_vector("base", kBaseRunOverlap), lmp.fix_vector("walls", kWallRunOverlap));
  // Impacts at up to 3 m/s plus the grain's own speed: the overlap of an
  // impact at v is v sqrt(m/k) = 0.0087 sigma per m/s (0.036 measured),
  // well below a crossing.
  EXPECT_GT(overlap, 0.02);
  EXPECT_LT(overlap, 0.5);
  std::printf("violent drive: largest boundary overlap %.3f sigma\n", overlap);
}

TEST(StressScene, DenseBedAtRecommendedSettingsHasNoDeepOverlap)
{
  // Four hcp layers (nearest neighbours 1.002 sigma, about 2300 grains: denser
  // than random close packing) on a weakly driven base, with the package's
  // recommended contacts (potentials/hooke_5pct: t_c = 3e-4 s between
  // grains, dt = t_c/20).
  const double t_c = 3.0e-4, log_e = std::log(0.91);
  const double stiffness = 0.5 * kMass * (M_PI * M_PI + log_e * log_e) / (t_c * t_c);
  char buffer[1024];
  std::snprintf(buffer, sizeof(buffer),
                "lattice hcp %.17g origin 0.5 0.5 0.5\n"
                "region outer_fill cylinder z 0 0 0.0698 0.0026 0.019 units box\n"
                "region inner_fill cylinder z 0 0 0.0202 0.0026 0.019 side out units box\n"
                "region fill intersect 2 outer_fill inner_fill\n"
                "create_atoms 1 region fill\n"
                "set type 1 diameter 0.005\nset type 1 mass 1.874e-4\n"
                "fix base all annulus/base granular hooke %.17g 0.91 drive sawtooth 1e-4 50\n"
                "fix walls all annulus/wall granular hooke %.17g 0.2 inner 0.0175 outer 0.0725 "
                "restitution/outer 0.9\n",
                1.002 * kDiameter, stiffness, stiffness);
  const std::string lines =
      granular_box(0.08, -0.01, 0.1, stiffness, 0.91, t_c / 20.0) + buffer + "run 6667\n";
  LammpsSession lmp;
  const std::string warnings = run_logged(lmp, lines);    // 0.1 s, five drive periods
  const int grains = lmp.natoms();
  ASSERT_GT(grains, 2000);
  expect_all_inside(lmp, grains);
  const double overlap =
      std::max(lmp.fix_vector("base", kBaseRunOverlap), lmp.fix_vector("walls", kWallRunOverlap));
  EXPECT_LT(overlap, 0.05);
  EXPECT_LT(lmp.fix_vector("base", kEnergyExcess), 1.0);
  EXPECT_FALSE(has(warnings, "overlaps")) << warnings;
  EXPECT_FALSE(has(warnings, "energy was created")) << warnings;
  std::printf("dense bed: %d grains, largest boundary overlap %.4f sigma\n", grains, overlap);
}

}    // namespace
