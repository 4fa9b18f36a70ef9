// The soft-sphere LAMMPS input of a scene: its grain-grain contacts last the
// requested contact time, measured in LAMMPS itself (two grains colliding
// head-on with the pair_coeff line of the generated input), for Hooke and
// for Hertz, whose stiffness convention (F = k_n sqrt(R_eff delta) delta)
// this checks.
#include "lammps_input.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

namespace annulus::edmd::app::testing {
namespace {

  std::string exact(double x)
  {
    std::ostringstream out;
    out.precision(17);
    out << x;
    return out.str();
  }

  std::string line_starting(const std::string &text, const std::string &start)
  {
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);)
      if (line.rfind(start, 0) == 0) return line;
    return "";
  }

  // Duration of a head-on collision at relative speed v, in steps of dt: the
  // number of steps with the centres closer than a diameter.
  long steps_in_contact(const std::string &dir, const std::string &pair_coeff, double dt, double v)
  {
    const std::string input =
        write_text(dir + "/in.pair",
                   "units si\natom_style sphere\natom_modify map array\nboundary f f f\n"
                   "comm_modify vel yes\nregion box block -0.05 0.05 -0.05 0.05 -0.05 0.05\n"
                   "create_box 1 box\ncreate_atoms 1 single -0.0026 0 0 units box\n"
                   "create_atoms 1 single 0.0026 0 0 units box\nset type 1 diameter 0.005\n"
                   "set type 1 mass 1.874e-4\npair_style granular\n" +
                       pair_coeff +
                       "\nneighbor 0.002 bin\nfix integrate all nve/sphere\n"
                       "velocity all set 0 0 0 units box\ngroup left id 1\ngroup right id 2\n"
                       "velocity left set " +
                       exact(0.5 * v) + " 0 0 units box\nvelocity right set " + exact(-0.5 * v) +
                       " 0 0 units box\ntimestep " + exact(dt) +
                       "\nvariable gap equal x[2]-x[1]-0.005\n"
                       "variable touching equal v_gap<0\n"
                       "fix count all ave/time 1 1 1 v_touching file " +
                       dir + "/touching.txt\nrun " +
                       std::to_string(static_cast<long>(2e-4 / 0.5 / v / dt) + 200) + "\n");
    const std::string command = std::string(LAMMPS_EXECUTABLE) + " -in " + input +
                                " -log none -nocite -screen none > " + dir + "/pair.out 2>&1";
    if (std::system(command.c_str()) != 0) return -1;
    std::istringstream rows(read_text(dir + "/touching.txt"));
    long steps = 0;
    for (std::string line; std::getline(rows, line);) {
      if (line.empty() || line[0] == '#') continue;
      std::istringstream fields(line);
      long step;
      double touching;
      if (fields >> step >> touching && touching > 0.5) ++steps;
    }
    return steps;
  }

  TEST(LammpsInput, GrainContactsLastTheRequestedTime)
  {
    const auto dir = scratch_dir();
    Scene scene = load_scene(scene_file("monolayer.yaml"),
                             {{"output.equilibrated_data_file", "equilibrated.data", "--set"}});
    for (NormalLaw law : {NormalLaw::Hooke, NormalLaw::Hertz}) {
      SoftSphereModel model;
      model.law = law;
      model.contact_time = 1.0e-4;
      model.steps_per_contact = 200.0;    // the count resolves t_c to 0.5%
      model.impact_speed = 0.4;
      const SoftSphereParameters p = soft_sphere_parameters(scene, model);
      EXPECT_DOUBLE_EQ(p.timestep, 5.0e-7);
      const std::string text = soft_sphere_input(scene, model, "state.data", 0.2, "f.txt");
      const std::string pair_coeff = line_starting(text, "pair_coeff");
      ASSERT_FALSE(pair_coeff.empty()) << text;
      EXPECT_NE(text.find("time_origin -0.2"), std::string::npos) << text;
      const long steps = steps_in_contact(dir, pair_coeff, p.timestep, model.impact_speed);
      ASSERT_GT(steps, 0) << read_text(dir + "/pair.out");
      // One step of resolution, and Hertz's slight dependence of the
      // restitution damping on the overlap (coeff_restitution is exact).
      EXPECT_NEAR(static_cast<double>(steps), model.steps_per_contact, 2.0)
          << (law == NormalLaw::Hooke ? "hooke" : "hertz") << ": " << pair_coeff;
    }
  }

  // Two grains of the generated pair_coeff meet head-on along x with the
  // contact points sliding past each other along y at `tangential` m/s
  // (no spin); returns Walton's beta of the rebound (docs/physics.rst
  // section 8.1), -(g_t' . t) / g_t with g = v1 - v2 + a (w1 + w2) x n,
  // taken at the first step after the contact, with n and t of that step
  // (the line of centres turns during a sliding contact).
  double pair_tangential_restitution(const std::string &dir, const std::string &pair_coeff,
                                     double dt, double normal, double tangential)
  {
    const std::string input = write_text(
        dir + "/in.oblique",
        "units si\natom_style sphere\natom_modify map array\nboundary f f f\n"
        "comm_modify vel yes\nregion box block -0.05 0.05 -0.05 0.05 -0.05 0.05\n"
        "create_box 1 box\ncreate_atoms 1 single -0.002501 0 0 units box\n"
        "create_atoms 1 single 0.002501 0 0 units box\nset type 1 diameter 0.005\n"
        "set type 1 mass 1.874e-4\npair_style granular\n" +
            pair_coeff +
            "\nneighbor 0.002 bin\nfix integrate all nve/sphere\ngroup left id 1\n"
            "group right id 2\nvelocity left set " +
            exact(0.5 * normal) + " " + exact(0.5 * tangential) + " 0 units box\n" +
            "velocity right set " + exact(-0.5 * normal) + " " + exact(-0.5 * tangential) +
            " 0 units box\ntimestep " + exact(dt) + "\ndump steps all custom 1 " + dir +
            "/steps.txt id x y vx vy omegaz\ndump_modify steps sort id format float %.17g\nrun " +
            std::to_string(static_cast<long>(3e-5 / dt)) + "\n");
    const std::string command = std::string(LAMMPS_EXECUTABLE) + " -in " + input +
                                " -log none -nocite -screen none > " + dir + "/oblique.out 2>&1";
    if (std::system(command.c_str()) != 0) return NAN;
    // Atom lines "id x y vx vy omegaz", two per step.
    std::istringstream rows(read_text(dir + "/steps.txt"));
    std::vector<std::vector<double>> atoms;
    for (std::string line; std::getline(rows, line);) {
      std::istringstream fields(line);
      std::vector<double> v(6);
      if (fields >> v[0] >> v[1] >> v[2] >> v[3] >> v[4] >> v[5]) atoms.push_back(v);
    }
    const double sigma = 0.005, half = 0.5 * sigma;
    bool touched = false;
    for (std::size_t k = 0; k + 1 < atoms.size(); k += 2) {
      const std::vector<double> &a = atoms[k], &b = atoms[k + 1];
      const double dx = b[1] - a[1], dy = b[2] - a[2], r = std::hypot(dx, dy);
      if (r < sigma) touched = true;
      if (!touched || r < sigma) continue;
      const double nx = dx / r, ny = dy / r, tx = -ny, ty = nx;
      // (w x n) for w along z: (-w n_y, w n_x).
      const double w = a[5] + b[5];
      const double gx = a[3] - b[3] - half * w * ny, gy = a[4] - b[4] + half * w * nx;
      return -(gx * tx + gy * ty) / tangential;
    }
    return NAN;
  }

  // The map of the friction (lammps_input.cpp, tangential_model): k_t and
  // the tangential damping at q/(1+q) of the normal ones make a sticking
  // contact rebound with beta = e, and a sliding one with Walton's
  // -1 + mu (1 + e)(1 + q)/q g_n/g_t. Contacts of 1e-5 s, 50 steps each:
  // the line of centres turns by g_t t_c / sigma during a contact, which
  // leaves the rebound's tangent undefined to about e g_n t_c / sigma (1% of
  // beta at 1e-4 s), not a property of the map. Measured: the sticking beta
  // is e to 0.44%, the sliding one Walton's to 0.16%.
  TEST(LammpsInput, FrictionMapGivesWaltonsRule)
  {
    const auto dir = scratch_dir();
    const double e = 0.91, q = 0.4;
    for (double mu : {0.5, 0.1}) {
      Scene scene =
          load_scene(scene_file("monolayer.yaml"), {{"friction.grain.mu", exact(mu), "--set"},
                                                    {"friction.grain.beta0", exact(e), "--set"}});
      SoftSphereModel model;
      model.contact_time = 1.0e-5;
      model.steps_per_contact = 50.0;
      const SoftSphereParameters p = soft_sphere_parameters(scene, model);
      const std::string pair_coeff =
          line_starting(soft_sphere_input(scene, model, "state.data", 0.0, "f.txt"), "pair_coeff");
      ASSERT_NE(pair_coeff.find("tangential linear_history"), std::string::npos) << pair_coeff;
      const double normal = 0.5, tangential = mu == 0.5 ? 0.1 : 1.0;
      const double beta =
          pair_tangential_restitution(dir, pair_coeff, p.timestep, normal, tangential);
      ASSERT_TRUE(std::isfinite(beta)) << read_text(dir + "/oblique.out");
      const double walton =
          std::min(e, -1.0 + mu * (1.0 + e) * (1.0 + q) / q * normal / tangential);
      EXPECT_NEAR(beta, walton, 0.01 * std::fabs(walton)) << "mu " << mu << ": " << pair_coeff;
    }
  }

  TEST(LammpsInput, FrictionTheSoftModelCannotMatchIsRefused)
  {
    auto input = [](const std::vector<Override> &overrides, NormalLaw law = NormalLaw::Hooke) {
      Scene scene = load_scene(scene_file("monolayer.yaml"), overrides);
      SoftSphereModel model;
      model.law = law;
      try {
        soft_sphere_input(scene, model, "state.data", 0.0, "f.txt");
      } catch (const InputError &e) {
        return std::string(e.what());
      }
      return std::string();
    };
    const std::vector<Override> sticking_at_021 = {{"friction.grain.mu", "0.1", "--set"},
                                                   {"friction.grain.beta0", "0.21", "--set"}};
    EXPECT_NE(input(sticking_at_021).find("friction.grain.beta0 = 0.21 cannot be matched"),
              std::string::npos);
    const std::vector<Override> hertz = {{"friction.grain.mu", "0.1", "--set"},
                                         {"friction.grain.beta0", "0.91", "--set"}};
    EXPECT_NE(input(hertz, NormalLaw::Hertz).find("needs the hooke law"), std::string::npos);
    const std::vector<Override> walls = {{"friction.outer.mu", "0.1", "--set"},
                                         {"friction.outer.beta0", "0.79", "--set"},
                                         {"friction.inner.mu", "0.2", "--set"},
                                         {"friction.inner.beta0", "0.79", "--set"}};
    EXPECT_NE(input(walls).find("one tangential model for both walls"), std::string::npos);
    EXPECT_EQ(input(hertz), "");
  }

  TEST(LammpsInput, RefusesAPeriodicBox)
  {
    Scene scene = load_scene(scene_file("monolayer.yaml"));
    scene.engine.domain = Domain::PeriodicBox;
    EXPECT_THROW(soft_sphere_parameters(scene, SoftSphereModel{}), InputError);
  }

}    // namespace
}    // namespace annulus::edmd::app::testing
