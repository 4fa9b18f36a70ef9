#include "lammps_input.h"

#include <charconv>
#include <cmath>
#include <sstream>

namespace annulus::edmd::app {

namespace {

  // The shortest text that reads back as x exactly.
  std::string number(double x)
  {
    char buffer[64];
    const auto end = std::to_chars(buffer, buffer + sizeof(buffer), x).ptr;
    return std::string(buffer, end);
  }

  // The normal model words of pair_coeff and of the fixes' granular keyword.
  std::string normal_model(const SoftSphereModel &model, double stiffness, double restitution)
  {
    return std::string(model.law == NormalLaw::Hooke ? "hooke " : "hertz ") + number(stiffness) +
           " " + number(restitution) + " damping coeff_restitution";
  }

  constexpr const char *kFrictionless = " tangential linear_nohistory 0 0";

  // The tangential sub-model of a kind of contact (docs/physics.rst section
  // 8.3): frictionless when smooth; otherwise linear_history with
  // k_t = q/(1+q) k_n and x_gamma_t = q/(1+q). The tangential spring then
  // has the normal one's frequency and damping ratio (the tangential
  // effective mass is q/(1+q) of the normal one), so a sticking contact
  // rebounds with beta_0 = e and leaves no tangential force when the
  // overlap ends; sliding gives Walton's rule whatever the law. So the
  // hard-sphere side must have beta0 = e for each rough kind.
  std::string tangential_model(const Scene &scene, const SoftSphereModel &model, const char *kind,
                               const Roughness &r, double stiffness, double restitution)
  {
    if (!r.rough()) return kFrictionless;
    if (model.law != NormalLaw::Hooke)
      throw InputError(scene.path + ": friction in the soft-sphere input needs the hooke law "
                                    "(k_t / k_n is constant only there; got hertz)");
    if (std::fabs(r.tangential_restitution - restitution) > 1e-9)
      throw InputError(
          scene.path + ": friction." + kind + ".beta0 = " + number(r.tangential_restitution) +
          " cannot be matched by the "
          "soft-sphere input, whose sticking contacts rebound with beta0 = e: set "
          "friction." +
          kind + ".beta0 = " + number(restitution) + " (docs/physics.rst section 8.3)");
    const double share = scene.engine.inertia / (1.0 + scene.engine.inertia);
    return " tangential linear_history " + number(share * stiffness) + " " + number(share) + " " +
           number(r.friction);
  }

  // fix annulus/wall's one tangential model for both walls and the lid,
  // written with the outer wall's restitution: the inner wall's and the
  // lid's damping (restitution/inner, /lid) scale with theirs, so each
  // sticks with its own e.
  std::string walls_tangential_model(const Scene &scene, const SoftSphereModel &model,
                                     double stiffness)
  {
    const EngineConfig &c = scene.engine;
    struct Wall {
      const char *name;
      bool present;
      const Roughness &roughness;
      double restitution;
    };
    const Wall walls[] = {{"inner", c.geometry.inner_radius() > 0.0, c.rough_inner, c.e_inner},
                          {"lid", std::isfinite(c.lid_height), c.rough_lid, c.e_lid}};
    for (const Wall &w : walls) {
      if (!w.present) continue;
      if (w.roughness.rough() != c.rough_outer.rough() ||
          (w.roughness.rough() && w.roughness.friction != c.rough_outer.friction))
        throw InputError(scene.path +
                         ": fix annulus/wall takes one tangential model for both "
                         "walls and the lid: give friction." +
                         w.name + ".mu the outer wall's");
      tangential_model(scene, model, w.name, w.roughness, stiffness, w.restitution);
    }
    return tangential_model(scene, model, "outer", c.rough_outer, stiffness, c.e_outer);
  }

}    // namespace

SoftSphereParameters soft_sphere_parameters(const Scene &scene, const SoftSphereModel &model)
{
  if (scene.engine.domain != Domain::Annulus)
    throw InputError(scene.path + ": the soft-sphere input needs an annulus scene");
  if (!(model.contact_time > 0.0) || !(model.steps_per_contact > 0.0))
    throw InputError(scene.path + ": the contact time and the steps per contact must be > 0");
  const EngineConfig &c = scene.engine;
  const double effective_mass = 0.5 * c.mass;    // two equal grains
  SoftSphereParameters p;
  p.timestep = model.contact_time / model.steps_per_contact;
  if (model.law == NormalLaw::Hooke) {
    p.stiffness = hooke_stiffness_for_contact_time(c.e_grain, model.contact_time, effective_mass);
    return p;
  }
  p.impact_speed = model.impact_speed;
  if (!(p.impact_speed > 0.0))
    p.impact_speed =
        c.drive.amplitude() > 0.0 ? 2.0 * c.drive.peak_speed() : std::sqrt(c.gravity * c.diameter);
  // t_c scales as k_H^(-2/5): measure it at k_H = 1 and rescale.
  const double reference = hertz_contact_time(1.0, effective_mass, p.impact_speed, c.e_grain);
  const double k_hertz = std::pow(reference / model.contact_time, 2.5);
  // LAMMPS's hertz: F = k_n sqrt(R_eff delta) delta, R_eff = sigma/4 for two grains.
  p.stiffness = k_hertz / std::sqrt(0.25 * c.diameter);
  return p;
}

std::string soft_sphere_input(const Scene &scene, const SoftSphereModel &model,
                              const std::string &data_file, double start_time,
                              const std::string &fields_file)
{
  const SoftSphereParameters p = soft_sphere_parameters(scene, model);
  const EngineConfig &c = scene.engine;
  const RunSettings &run = scene.run;
  const BinningSettings &b = scene.binning;
  const long steps = std::lround(run.averaging / p.timestep);
  const long sample_every = std::max(1L, std::lround(run.sample_interval / p.timestep));
  const long thermo_every = std::max(1L, std::lround(scene.output.log_interval / p.timestep));
  if (c.rotation() && std::fabs(c.inertia - 0.4) > 1e-12)
    throw InputError(scene.path +
                     ": the soft-sphere input integrates solid spheres (fix "
                     "nve/sphere, inertia 0.4; got grains.inertia = " +
                     number(c.inertia) + ")");
  const std::string grain_tangential =
      tangential_model(scene, model, "grain", c.rough_grain, p.stiffness, c.e_grain);
  const std::string base_tangential =
      tangential_model(scene, model, "base", c.rough_base, p.stiffness, c.e_base);
  const std::string wall_tangential = walls_tangential_model(scene, model, p.stiffness);

  std::ostringstream in;
  in << "# Soft-sphere LAMMPS input generated by annulus-edmd from the scene\n"
     << "# " << scene.path << "\n"
     << "# Contact law " << (model.law == NormalLaw::Hooke ? "hooke" : "hertz")
     << ", grain-grain contact time " << number(model.contact_time) << " s";
  if (model.law == NormalLaw::Hertz) in << " at " << number(p.impact_speed) << " m/s";
  in << ", " << number(model.steps_per_contact) << " steps per contact.\n"
     << "# Run with build/lmp-annulus (it loads the USER-ANNULUS plugin).\n\n"
     << "units           si\n"
     << "atom_style      sphere\n"
     << "atom_modify     map array\n"
     << "boundary        f f f\n"
     << "comm_modify     vel yes\n"
     << "newton          off\n"
     << "read_data       " << data_file << "\n\n"
     << "pair_style      granular\n"
     << "pair_coeff      * * " << normal_model(model, p.stiffness, c.e_grain) << grain_tangential
     << "\n"
     << "neighbor        " << number(0.2 * c.diameter) << " bin\n"
     << "neigh_modify    delay 0 every 1 check yes\n"
     << "timestep        " << number(p.timestep) << "\n"
     << "fix             integrate all nve/sphere\n";
  if (c.gravity > 0.0)
    in << "fix             gravity all gravity " << number(c.gravity) << " vector 0 0 -1\n";
  const std::string impact =
      model.law == NormalLaw::Hertz ? " impact_speed " + number(p.impact_speed) : "";
  in << "fix             base all annulus/base granular "
     << normal_model(model, p.stiffness, c.e_base) << base_tangential << " drive "
     << drive_shape_name(c.drive.shape()) << " " << number(c.drive.amplitude()) << " "
     << number(c.drive.frequency()) << " phase " << number(c.drive.phase()) << " zero "
     << number(c.drive.mean_height()) << " time_origin " << number(-start_time) << impact << "\n";
  in << "fix             walls all annulus/wall granular "
     << normal_model(model, p.stiffness, c.e_outer) << wall_tangential << " inner "
     << (c.geometry.inner_radius() > 0.0 ? number(c.geometry.inner_radius()) : std::string("none"))
     << " outer " << number(c.geometry.outer_radius());
  if (c.geometry.inner_radius() > 0.0) in << " restitution/inner " << number(c.e_inner);
  if (std::isfinite(c.lid_height))
    in << " lid " << number(c.lid_height) << " restitution/lid " << number(c.e_lid);
  in << impact << "\n\n";

  in << "compute         bins all annulus/bin wall walls z base " << number(b.z_hi) << " bin "
     << number(b.dr) << " " << number(b.dz) << " sigma diameter " << number(c.diameter)
     << (b.sectors > 1 ? " sectors " + std::to_string(b.sectors) : std::string())
     << (b.overlap_weighting ? " weighting overlap" : "") << "\n"
     << "fix             fields all annulus/ave " << sample_every << " bins file " << fields_file
     << " block " << b.block << " min_weight " << number(b.min_weight) << " band "
     << number(b.band_lo) << " " << number(b.band_hi) << " reduced " << (b.reduced ? "yes" : "no");
  const RollCriterion &r = scene.criterion;
  in << " wall_band " << number(r.wall_band) << " bulk_fraction " << number(r.bulk_fraction)
     << " height_fraction " << number(r.height_fraction) << " flux_fraction "
     << number(r.flux_fraction) << " significance " << number(r.significance)
     << " cell_significance " << number(r.cell_significance);
  if (b.reduced) in << " gravity " << number(c.gravity);
  in << "\n\n"
     << "compute         kinetic all ke\n"
     << "compute         rotational all erotate/sphere\n"
     << "variable        potential equal mass(all)*" << number(c.gravity) << "*xcm(all,z)\n"
     << "thermo_style    custom step time c_kinetic v_potential f_base[3] f_base[4] f_walls[1] "
        "f_walls[2] f_walls[3] c_rotational\n"
     << "thermo_modify   format float %.10g\n"
     << "thermo          " << thermo_every << "\n"
     << "run             " << steps << "\n";
  return in.str();
}

}    // namespace annulus::edmd::app
