// The soft-sphere LAMMPS input of a scene: its grain-grain contacts last the
// requested contact time, measured in LAMMPS itself (two grains colliding
// head-on with the pair_coeff line of the generated input), for Hooke and
// for Hertz, whose stiffness convention (F = k_n sqrt(R_eff delta) delta)
// this checks.
#include "lammps_input.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <sstream>
#include <string>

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

  TEST(LammpsInput, RefusesAPeriodicBox)
  {
    Scene scene = load_scene(scene_file("monolayer.yaml"));
    scene.engine.domain = Domain::PeriodicBox;
    EXPECT_THROW(soft_sphere_parameters(scene, SoftSphereModel{}), InputError);
  }

}    // namespace
}    // namespace annulus::edmd::app::testing
