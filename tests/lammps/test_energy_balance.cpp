// Energy balance of a vibrated bed with elastic grain-grain contacts: the
// work done by the base minus the energy dissipated at the base and at each
// wall equals the change of kinetic, potential and stored contact energy,
// within 1% of the work (the bound; the discretisation error of
// velocity Verlet at t_c/70 is far below it).
#include "scenes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

using namespace annulus_test;

namespace {

// Fix vector indices (0-based), see docs/fix_annulus_base.rst and
// docs/fix_annulus_wall.rst.
constexpr int kBaseWork = 2, kBaseDissipated = 3, kBaseStored = 6;
constexpr int kInnerDissipated = 0, kOuterDissipated = 1, kLidDissipated = 2, kWallStored = 7;

double total_energy(LammpsSession &lmp, double stiffness)
{
  return mechanical_energy(lmp) + pair_contact_energy(lmp, stiffness) +
         lmp.fix_vector("base", kBaseStored) + lmp.fix_vector("walls", kWallStored);
}

TEST(EnergyBalance, BaseWorkEqualsDissipationPlusEnergyChange)
{
  BedScene scene;
  scene.grain_restitution = 1.0;
  LammpsSession lmp;
  lmp.run(bed_scene(scene));
  lmp.run("run 0");
  const double before = total_energy(lmp, scene.stiffness);
  // 0.3 s: 15 drive periods, the bed is fluidised and hits both walls.
  lmp.run("run 150000");
  const double after = total_energy(lmp, scene.stiffness);

  const double work = lmp.fix_vector("base", kBaseWork);
  const double dissipated =
      lmp.fix_vector("base", kBaseDissipated) + lmp.fix_vector("walls", kInnerDissipated) +
      lmp.fix_vector("walls", kOuterDissipated) + lmp.fix_vector("walls", kLidDissipated);
  ASSERT_GT(work, 0.0);
  EXPECT_GT(lmp.fix_vector("walls", kInnerDissipated), 0.0) << "no grain reached the inner wall";
  EXPECT_GT(lmp.fix_vector("walls", kOuterDissipated), 0.0) << "no grain reached the outer wall";
  const double imbalance = work - dissipated - (after - before);
  EXPECT_LT(std::fabs(imbalance), 0.01 * work)
      << "work " << work << " dissipated " << dissipated << " energy change " << after - before;
  std::printf(
      "energy balance: work %.6g J, dissipated %.6g J, change %.6g J, imbalance %.3g of the work\n",
      work, dissipated, after - before, imbalance / work);
}

// A grain resting on a static base compresses it by m g / k and stores
// (m g)^2 / (2 k); fix_modify energy yes puts that into the potential energy.
TEST(EnergyBalance, RestingGrainStoresExactContactEnergy)
{
  const double mass = 1.874e-4, k = 1.0e5, g = 9.81;
  LammpsSession lmp;
  lmp.run(granular_box(0.1, -0.05, 0.1, k, 0.91, 2.0e-6));
  lmp.run("create_atoms 1 single 0.045 0 0.0025 units box\n"
          "set atom 1 diameter 0.005\nset atom 1 mass 1.874e-4\n"
          "fix base all annulus/base granular hooke 1e5 0.5 drive sawtooth 0 50\n"
          "fix_modify base energy yes\n"
          "run 20000");    // 40 ms, about 300 damped oscillation periods
  const double overlap = mass * g / k;
  const double stored = 0.5 * k * overlap * overlap;
  EXPECT_NEAR(lmp.fix_vector("base", 5), overlap / 0.005, 1e-6 * overlap / 0.005);
  EXPECT_NEAR(lmp.fix_vector("base", kBaseStored), stored, 1e-6 * stored);
  EXPECT_NEAR(lmp.equal("pe"), stored, 1e-6 * stored);
  EXPECT_EQ(lmp.fix_vector("base", 4), 1.0);
}

TEST(EnergyBalance, ElasticEverywhereStaticBaseConservesEnergy)
{
  // Restitution 1 on every contact and a static base: total energy is
  // conserved up to the O(dt^2) error of velocity Verlet.
  BedScene scene;
  scene.grain_restitution = scene.base_restitution = 1.0;
  scene.inner_restitution = scene.outer_restitution = 1.0;
  LammpsSession lmp;
  lmp.run(bed_scene(scene));
  lmp.run("unfix base\n"
          "fix base all annulus/base granular hooke 1e5 1.0 drive sawtooth 0 50\n"
          "velocity all create 1e-4 991 loop geom\n"
          "run 0");
  const double before = total_energy(lmp, scene.stiffness);
  lmp.run("run 50000");
  const double after = total_energy(lmp, scene.stiffness);
  EXPECT_NEAR(lmp.fix_vector("base", kBaseWork), 0.0, 1e-15);
  // The grains fell about 1-3 cm, so rebounds from the base go up at over 0.3 m/s.
  const std::vector<double> v = lmp.gather("v", 3);
  double fastest_up = 0.0;
  for (int i = 0; i < lmp.natoms(); i++) fastest_up = std::max(fastest_up, v[3 * i + 2]);
  EXPECT_GT(fastest_up, 0.3) << "no grain rebounded from the base";
  EXPECT_NEAR(lmp.fix_vector("base", kBaseDissipated), 0.0, 1e-12 * before);
  EXPECT_LT(std::fabs(after - before), 1e-4 * before) << "before " << before << " after " << after;
  std::printf("elastic bed, static base: relative energy change %.3g over 50000 steps\n",
              (after - before) / before);
}

}    // namespace

namespace {

// The fixes examine only atoms that can reach a surface before LAMMPS next
// reneighbors. With "check no" LAMMPS gives no displacement bound and the
// fixes examine every atom every step: both must see the same contacts.
TEST(ContactCandidates, SameTalliesAsExaminingEveryAtom)
{
  BedScene scene;
  scene.initial_speed = 0.3;
  std::vector<double> tallies[2];
  for (int full_scan = 0; full_scan < 2; full_scan++) {
    LammpsSession lmp;
    lmp.run(bed_scene(scene));
    if (full_scan) lmp.run("neigh_modify every 1 delay 0 check no");
    lmp.run("run 20000");
    for (int k : {kBaseWork, kBaseDissipated})
      tallies[full_scan].push_back(lmp.fix_vector("base", k));
    for (int k : {kInnerDissipated, kOuterDissipated})
      tallies[full_scan].push_back(lmp.fix_vector("walls", k));
  }
  for (size_t k = 0; k < tallies[0].size(); k++) {
    EXPECT_GT(tallies[1][k], 0.0) << "tally " << k << " saw no contact";
    EXPECT_NEAR(tallies[0][k], tallies[1][k], 1e-9 * tallies[1][k]) << "tally " << k;
  }
}

}    // namespace

namespace {

// With neigh_modify once yes LAMMPS never rebuilds during a run, so there is
// no displacement bound: a grain falling from far above the reach of the
// base must still be caught by it.
TEST(ContactCandidates, NeighModifyOnceStillCatchesAFallingGrain)
{
  LammpsSession lmp;
  lmp.run(granular_box(0.1, -0.05, 0.1, 1.0e5, 0.91, 2.0e-6));
  lmp.run("neigh_modify once yes\n"
          "create_atoms 1 single 0.045 0 0.02 units box\n"
          "set atom 1 diameter 0.005\nset atom 1 mass 1.874e-4\n"
          "fix base all annulus/base granular hooke 1e5 0.91 drive sawtooth 0 50\n"
          "run 40000");    // falls 17.5 mm in 60 ms, bounces
  EXPECT_GT(lmp.fix_vector("base", 3), 0.0) << "the grain never touched the base";
  EXPECT_GT(lmp.gather("x", 3)[2], 0.0025);
}

}    // namespace
