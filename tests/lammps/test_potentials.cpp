// The material and contact files of potentials/, read through LAMMPS: the
// values the files state, and that the recommended contact settings give the
// contact time and restitution they claim in a real grain-grain collision.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "contact_maps.h"
#include "lammps_session.h"

namespace {

using annulus_test::LammpsSession;

const std::string kPotentials = ANNULUS_POTENTIALS_DIR;

std::string include(const std::string &file)
{
  return "include " + kPotentials + "/" + file + "\n";
}

TEST(Potentials, MaterialFilesStateTheStudysValues)
{
  LammpsSession lmp;
  lmp.run(include("glass_beads_5mm.lmp") + include("glass_base.lmp") +
          include("aluminium_wall.lmp") + include("acetal_taped_wall.lmp"));
  EXPECT_DOUBLE_EQ(lmp.equal("v_grain_diameter"), 0.005);
  EXPECT_DOUBLE_EQ(lmp.equal("v_grain_mass"), 1.874e-4);
  // The density is the mass over the sphere volume, not a second datum.
  const double volume = M_PI / 6.0 * std::pow(0.005, 3);
  EXPECT_NEAR(lmp.equal("v_grain_density") * volume, 1.874e-4, 1e-12 * 1.874e-4);
  EXPECT_DOUBLE_EQ(lmp.equal("v_e_glass_glass"), 0.91);
  EXPECT_DOUBLE_EQ(lmp.equal("v_e_base_glass"), 0.91);
  EXPECT_DOUBLE_EQ(lmp.equal("v_e_wall_aluminium"), 0.79);
  EXPECT_DOUBLE_EQ(lmp.equal("v_e_wall_acetal_taped"), 0.62);
  // Friction (Walton's model; sources in the files' headers).
  EXPECT_DOUBLE_EQ(lmp.equal("v_mu_glass_glass"), 0.092);
  EXPECT_DOUBLE_EQ(lmp.equal("v_beta0_glass_glass"), 0.21);
  EXPECT_DOUBLE_EQ(lmp.equal("v_mu_base_glass"), 0.092);
  EXPECT_DOUBLE_EQ(lmp.equal("v_beta0_base_glass"), 0.21);
  EXPECT_DOUBLE_EQ(lmp.equal("v_mu_wall_aluminium"), 0.10);
  EXPECT_DOUBLE_EQ(lmp.equal("v_mu_wall_acetal_taped"), 0.10);
}

// The matched tangential model: k_t = 2/7 k_n of the contact file and
// x_gamma_t = 2/7 (tests/lammps/test_oblique_impact.cpp measures that it
// follows Walton's model with beta0 = e).
TEST(Potentials, MatchedFrictionFollowsTheContactStiffness)
{
  LammpsSession lmp;
  lmp.run(include("glass_beads_5mm.lmp") + include("glass_base.lmp") + include("hooke_2pct.lmp") +
          include("friction_matched.lmp"));
  EXPECT_NEAR(lmp.equal("v_tangential_stiffness"), 2.0 / 7.0 * lmp.equal("v_contact_stiffness"),
              1e-12 * lmp.equal("v_contact_stiffness"));
  EXPECT_NEAR(lmp.equal("v_tangential_x_gamma"), 2.0 / 7.0, 1e-15);
  // The words of a frictional base from the files are accepted.
  lmp.run(annulus_test::granular_box(0.05, -0.01, 0.05, lmp.equal("v_contact_stiffness"),
                                     lmp.equal("v_e_glass_glass"),
                                     lmp.equal("v_contact_timestep")) +
          "create_atoms 1 single 0 0 0.01\n"
          "set type 1 diameter ${grain_diameter} mass ${grain_mass}\n"
          "fix base all annulus/base granular hooke ${contact_stiffness} ${e_base_glass} "
          "tangential linear_history ${tangential_stiffness} ${tangential_x_gamma} "
          "${mu_base_glass} drive sawtooth 0 50\n"
          "run 10");
}

TEST(Potentials, ContactFilesNeedTheGrainsFileFirst)
{
  LammpsSession lmp;
  lmp.run(include("hooke_2pct.lmp"));
  // The stiffness refers to the grains' variables, which are missing.
  EXPECT_THROW(lmp.equal("v_contact_stiffness"), std::runtime_error);
}

// Two beads meet head-on in free space with the recommended settings; the
// contact lasts t_c (to a step) and the rebound has the grains' restitution.
void check_collision(const std::string &contact_file, double expected_contact_time)
{
  LammpsSession lmp;
  lmp.run(include("glass_beads_5mm.lmp") + include(contact_file));
  const double stiffness = lmp.equal("v_contact_stiffness");
  const double dt = lmp.equal("v_contact_timestep");
  const double e = lmp.equal("v_e_glass_glass");
  const double mass = lmp.equal("v_grain_mass");
  const double sigma = lmp.equal("v_grain_diameter");
  EXPECT_DOUBLE_EQ(lmp.equal("v_contact_time"), expected_contact_time);
  EXPECT_NEAR(dt, expected_contact_time / 20.0, 1e-15);

  // The stated contact time follows from the stiffness by docs/physics.rst section 5.
  const double gamma_n = annulus::hooke_gamma_n(e, stiffness, mass / 2.0);
  EXPECT_NEAR(annulus::hooke_contact_time(stiffness, mass / 2.0, gamma_n), expected_contact_time,
              1e-9 * expected_contact_time);

  lmp.run(annulus_test::granular_box(0.02, -0.02, 0.02, stiffness, e, dt, false));
  const double speed = 0.3;    // m/s each, 0.6 m/s closing
  const double gap0 = 0.2 * speed * expected_contact_time;
  char lines[1024];
  std::snprintf(lines, sizeof(lines),
                "create_atoms 1 single %.17g 0 0\n"
                "create_atoms 1 single %.17g 0 0\n"
                "set type 1 diameter ${grain_diameter}\n"
                "set type 1 mass ${grain_mass}\n"
                "velocity all set NULL 0 0\n"
                "set atom 1 vx %.17g\n"
                "set atom 2 vx %.17g\n"
                "run 0\n",
                -0.5 * (sigma + gap0), 0.5 * (sigma + gap0), speed, -speed);
  lmp.run(lines);

  int steps_in_contact = 0;
  for (int step = 0; step < 200; ++step) {
    lmp.run("run 1 pre no post no");
    const auto x = lmp.gather("x", 3);
    if (x[3] - x[0] < sigma) ++steps_in_contact;
  }
  const auto v = lmp.gather("v", 3);
  const double rebound = (v[3] - v[0]) / (2.0 * speed);
  // Stock pair granular damping: the partial first and last steps of a
  // contact err by up to 2 |ln e| dt / t_c in e (0.94% at e = 0.91 and 20
  // steps; docs/contact_models.rst). Measured here: 2e-5.
  EXPECT_NEAR(rebound, e, 0.01 * e);
  EXPECT_NEAR(steps_in_contact * dt, expected_contact_time, 1.5 * dt);
}

TEST(Potentials, TwoPercentSettingsGiveTheirContact)
{
  check_collision("hooke_2pct.lmp", 1.0e-4);
}

TEST(Potentials, FivePercentSettingsGiveTheirContact)
{
  check_collision("hooke_5pct.lmp", 3.0e-4);
}

}    // namespace
