/* ----------------------------------------------------------------------
   USER-ANNULUS: common machinery of the boundary fixes (see the header):
   set-up, checks and tallies.
------------------------------------------------------------------------- */

#include "fix_annulus_boundary.h"

#include "annulus_args.h"
#include "annulus_stability.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "gran_sub_mod.h"
#include "granular_model.h"
#include "memory.h"
#include "modify.h"
#include "respa.h"
#include "update.h"

#include <algorithm>
#include <cmath>

using namespace LAMMPS_NS;
using namespace Granular_NS;
using namespace FixConst;

namespace {

// Estimated worst restitution error of a boundary contact above which the
// fixes warn at the start of a run (the estimate is from the measured
// stability limits, annulus_stability.h).
constexpr double kRestitutionErrorWarning = 0.005;

}    // namespace

/* ---------------------------------------------------------------------- */

FixAnnulusBoundary::FixAnnulusBoundary(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), contact_model(lmp, arg[2], narg, arg),
    first_fix_keyword(contact_model.first_fix_keyword()), impact_speed(0.0), dt(0.0),
    nlevels_respa(0), size_history(1 + kForceValues), memory_slot(0), force_slot(1), torque_slot(4),
    last_state(nullptr), totals_step(-1), totals_valid(false), history_callbacks(false),
    order_warned(false), restart_read(false), restart_forces(false)
{
  // The annulus, its grains and the drive are 3-d: in 2-d LAMMPS's grains
  // are discs in a periodic z, which the walls would treat as spheres.
  if (domain->dimension != 3)
    error->all(FLERR,
               "Fix {}: needs a 3-d simulation (spheres between cylinders on a horizontal "
               "base), got dimension {}",
               style, domain->dimension);
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR,
               "Fix {} requires atom attributes radius, rmass, omega and torque "
               "(atom_style sphere)",
               style);

  // Not time_depend: the fixes follow the simulation time, which
  // reset_timestep may change (the base then moves to the new time's
  // position), not the step count.
  restart_global = 1;
  // The scalar is the elastic energy stored in the surfaces' contacts:
  // fix_modify energy yes adds it to the potential energy.
  scalar_flag = 1;
  extscalar = 1;
  energy_global_flag = 1;
  vector_flag = 1;
  global_freq = 1;
  extvector = -1;    // the derived fix sets extlist
  dynamic_group_allow = 1;
}

/* ---------------------------------------------------------------------- */

FixAnnulusBoundary::~FixAnnulusBoundary()
{
  if (copymode) return;
  delete[] extlist;
  if (history_callbacks) {
    atom->delete_callback(id, Atom::GROW);
    atom->delete_callback(id, Atom::RESTART);
  }
  for (auto &s : surfaces) {
    delete s.model;
    memory->destroy(s.history);
  }
  memory->destroy(last_state);
}

/* ---------------------------------------------------------------------- */

FixAnnulusBoundary::Surface &FixAnnulusBoundary::add_surface(const std::string &name,
                                                             double stiffness, double restitution,
                                                             double curvature_radius)
{
  GranularModel *model = contact_model.build(name, stiffness, restitution);

  // History slots of the sub-models, laid out one after another.
  int next_index = 0;
  for (int m = 0; m < NSUBMODELS; m++) {
    model->sub_models[m]->history_index = next_index;
    next_index += model->sub_models[m]->size_history;
  }
  memory_slot = model->size_history;
  force_slot = memory_slot + 1;
  torque_slot = force_slot + 3;
  size_history = model->size_history + 1 + kForceValues;

  Surface s;
  s.name = name;
  s.curvature_radius = curvature_radius;
  s.model = model;
  restart_peratom = 1;
  if (!history_callbacks) {
    atom->add_callback(Atom::GROW);
    atom->add_callback(Atom::RESTART);
    history_callbacks = true;
    memory->create(last_state, std::max(atom->nmax, 1), kStateSize, "annulus:last_state");
    for (int i = 0; i < atom->nmax; i++) std::fill(last_state[i], last_state[i] + kStateSize, 0.0);
  }
  memory->create(s.history, std::max(atom->nmax, 1), size_history, "annulus:history");
  for (int i = 0; i < atom->nmax; i++) std::fill(s.history[i], s.history[i] + size_history, 0.0);
  surfaces.push_back(s);
  cached_totals.resize(surfaces.size());
  return surfaces.back();
}

/* ---------------------------------------------------------------------- */

int FixAnnulusBoundary::setmask()
{
  int mask = 0;
  mask |= POST_FORCE;
  mask |= POST_FORCE_RESPA;
  mask |= END_OF_STEP;    // records the state the step left, see run boundaries
  return mask;
}

/* ---------------------------------------------------------------------- */

double FixAnnulusBoundary::contact_time(const Surface &surface, double min_mass,
                                        double max_radius) const
{
  // Measure the law's stiffness from the model itself, so that every normal
  // model (and hertz/material's mixing) is covered.
  GranularModel *m = surface.model;
  const double probe_overlap = 1.0e-3 * max_radius;
  double zero[3] = {0.0, 0.0, 0.0};
  std::vector<double> scratch(std::max(size_history, 1), 0.0);
  m->dx[0] = m->dx[1] = 0.0;
  m->dx[2] = max_radius - probe_overlap;
  m->radi = max_radius;
  m->radj = surface.curvature_radius;
  m->meff = min_mass;
  m->vi = m->vj = m->omegai = m->omegaj = zero;
  m->history = scratch.data();
  m->history_update = 0;
  if (!m->check_contact()) return 0.0;
  m->calculate_forces();
  const double force = m->Fnormal;
  if (contact_model.normal_law() == annulus::NormalLaw::Hooke) {
    const double k = force / probe_overlap;
    return annulus::hooke_contact_time(k, min_mass,
                                       annulus::hooke_gamma_n(surface.restitution(), k, min_mass));
  }
  if (impact_speed <= 0.0) return 0.0;
  const double k_hertz = force / std::pow(probe_overlap, 1.5);
  return annulus::hertz_contact_time(k_hertz, min_mass, impact_speed, surface.restitution());
}

/* ---------------------------------------------------------------------- */

void FixAnnulusBoundary::init()
{
  dt = update->dt;
  for (auto &s : surfaces) s.model->dt = dt;
  if (utils::strmatch(update->integrate_style, "^respa"))
    nlevels_respa = (dynamic_cast<Respa *>(update->integrate))->nlevels;
  warn_of_later_force_fixes();
  warn_of_unintegrated_rotation();

  // Stability: how many steps resolve the shortest contact of each surface.
  double local[2] = {1.0e300, 0.0};    // smallest mass, largest radius
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->mask[i] & groupbit) {
      local[0] = std::min(local[0], atom->rmass[i]);
      local[1] = std::max(local[1], atom->radius[i]);
    }
  double min_mass, max_radius;
  MPI_Allreduce(&local[0], &min_mass, 1, MPI_DOUBLE, MPI_MIN, world);
  MPI_Allreduce(&local[1], &max_radius, 1, MPI_DOUBLE, MPI_MAX, world);
  if (max_radius <= 0.0 || min_mass <= 0.0 || comm->me != 0) return;
  if (contact_model.normal_law() == annulus::NormalLaw::Hertz && impact_speed <= 0.0) {
    error->warning(FLERR,
                   "Fix {}: cannot estimate the Hertz contact time without an impact speed; "
                   "set the impact_speed keyword",
                   style);
    return;
  }
  for (const auto &s : surfaces) {
    const double t_c = contact_time(s, min_mass, max_radius);
    if (std::isinf(t_c)) {
      error->warning(FLERR,
                     "Fix {}: a contact with the {} (restitution {:.3g}, {} law) is so strongly "
                     "damped that it does not end within 1e9 of its elastic time scales: grains "
                     "stick to it, and no timestep resolves its restitution",
                     style, s.name, s.restitution(),
                     contact_model.normal_law() == annulus::NormalLaw::Hooke ? "hooke" : "hertz");
      continue;
    }
    if (!(t_c > 0.0)) continue;
    const double steps = t_c / dt;
    const double error_estimate =
        annulus::restitution_error_estimate(contact_model.normal_law(), s.restitution(), steps);
    // Beyond 10% the estimate extrapolates far past the measurements.
    const std::string how_much = error_estimate > 0.1
                                     ? std::string("more than 10%")
                                     : fmt::format("about {:.2g}%", 100.0 * error_estimate);
    if (error_estimate > kRestitutionErrorWarning)
      error->warning(FLERR,
                     "Fix {}: the timestep resolves a contact with the {} in only {:.1f} steps "
                     "(t_c = {:.4g}, dt = {:.4g}): its restitution {:.3g} may be off by {} "
                     "({} law, measured); {:.0f} steps keep it below {:.2g}%",
                     style, s.name, steps, t_c, dt, s.restitution(), how_much,
                     contact_model.normal_law() == annulus::NormalLaw::Hooke ? "hooke" : "hertz",
                     std::ceil(annulus::steps_for_restitution_error(
                         contact_model.normal_law(), s.restitution(), kRestitutionErrorWarning)),
                     100.0 * kRestitutionErrorWarning);
  }
}

/* ----------------------------------------------------------------------
   The end-of-step damping solves for the velocity at the end of the step
   from the forces already on the grain: those of fixes defined later are
   added after it and missed (a grain resting on the base under gravity
   defined later settles too deep, and its contact restitution drifts).
------------------------------------------------------------------------- */

void FixAnnulusBoundary::warn_of_later_force_fixes()
{
  if (order_warned || comm->me != 0) return;
  const auto &fixes = modify->get_fix_list();
  bool after = false;
  for (int k = 0; k < static_cast<int>(fixes.size()); k++) {
    Fix *fix = fixes[k];
    if (fix == this) {
      after = true;
      continue;
    }
    if (!after || !(modify->fmask[k] & POST_FORCE)) continue;
    // The other boundary fixes of the package push along other normals (or
    // cannot touch the same grain at once), and are told of in their turn.
    if (utils::strmatch(fix->style, "^annulus/")) continue;
    order_warned = true;
    error->warning(FLERR,
                   "Fix {}: fix {} (style {}) is defined after this fix, so its forces are added "
                   "after it and the end-of-step damping of the contacts does not see them{}; "
                   "define fix {} before fix {} (fixes add their forces in the order they are "
                   "defined)",
                   style, fix->id, fix->style,
                   utils::strmatch(fix->style, "^gravity")
                       ? " (a grain resting on a surface settles too deep)"
                       : "",
                   fix->id, id);
    return;
  }
}

/* ----------------------------------------------------------------------
   Friction, rolling and twisting act through torques: without an
   integrator of the spins (fix nve/sphere and its kin, or a rigid-body fix)
   the grains never turn and the contacts stay sliding.
------------------------------------------------------------------------- */

void FixAnnulusBoundary::warn_of_unintegrated_rotation()
{
  if (rotation_warned || comm->me != 0 || !contact_model.turns_grains()) return;
  for (Fix *fix : modify->get_fix_list())
    if (std::string(fix->style).find("sphere") != std::string::npos ||
        utils::strmatch(fix->style, "^rigid"))
      return;
  rotation_warned = true;
  error->warning(FLERR,
                 "Fix {}: its contact model exerts torques (friction, rolling or twisting), but "
                 "no fix integrates the grains' rotation: use fix nve/sphere instead of fix nve",
                 style);
}

/* ---------------------------------------------------------------------- */

void FixAnnulusBoundary::setup(int vflag)
{
  for (auto &s : surfaces) {
    s.overlap_warned = false;
    s.run_max_overlap = 0.0;
  }
  if (utils::strmatch(update->integrate_style, "^verlet")) {
    post_force(vflag);
  } else {
    auto *respa = dynamic_cast<Respa *>(update->integrate);
    respa->copy_flevel_f(nlevels_respa - 1);
    post_force_respa(vflag, nlevels_respa - 1, 0);
    respa->copy_f_flevel(nlevels_respa - 1);
  }
}

/* ---------------------------------------------------------------------- */

void FixAnnulusBoundary::post_force_respa(int vflag, int ilevel, int /*iloop*/)
{
  if (ilevel == nlevels_respa - 1) post_force(vflag);
}

/* ---------------------------------------------------------------------- */

void FixAnnulusBoundary::reset_dt()
{
  dt = update->dt;
  for (auto &s : surfaces) s.model->dt = dt;
}

/* ---------------------------------------------------------------------- */

const FixAnnulusBoundary::Totals &FixAnnulusBoundary::totals(int surface_index)
{
  if (!totals_valid || totals_step != update->ntimestep) {
    const int n = static_cast<int>(surfaces.size());
    std::vector<double> sums(4 * n), sums_all(4 * n), maxima(2 * n), maxima_all(2 * n);
    for (int k = 0; k < n; k++) {
      sums[4 * k + 0] = surfaces[k].work;
      sums[4 * k + 1] = surfaces[k].dissipated;
      sums[4 * k + 2] = surfaces[k].stored;
      sums[4 * k + 3] = surfaces[k].contacts;
      maxima[2 * k] = surfaces[k].max_overlap;
      maxima[2 * k + 1] = surfaces[k].run_max_overlap;
    }
    MPI_Allreduce(sums.data(), sums_all.data(), 4 * n, MPI_DOUBLE, MPI_SUM, world);
    MPI_Allreduce(maxima.data(), maxima_all.data(), 2 * n, MPI_DOUBLE, MPI_MAX, world);
    for (int k = 0; k < n; k++)
      cached_totals[k] = {sums_all[4 * k + 0], sums_all[4 * k + 1], sums_all[4 * k + 2],
                          maxima_all[2 * k],   sums_all[4 * k + 3], maxima_all[2 * k + 1]};
    totals_step = update->ntimestep;
    totals_valid = true;
  }
  return cached_totals[surface_index];
}

/* ---------------------------------------------------------------------- */

double FixAnnulusBoundary::compute_scalar()
{
  double stored = 0.0;
  for (int k = 0; k < static_cast<int>(surfaces.size()); k++) stored += totals(k).stored;
  return stored;
}

double FixAnnulusBoundary::total_work()
{
  double work = 0.0;
  for (int k = 0; k < static_cast<int>(surfaces.size()); k++) work += totals(k).work;
  return work;
}

double FixAnnulusBoundary::total_dissipated()
{
  double dissipated = 0.0;
  for (int k = 0; k < static_cast<int>(surfaces.size()); k++) dissipated += totals(k).dissipated;
  return dissipated;
}

/* ---------------------------------------------------------------------- */

double FixAnnulusBoundary::numeric_arg(int narg, char **arg, int iarg, const std::string &what)
{
  return AnnulusArgs::number(lmp, std::string("Fix ") + style, narg, arg, iarg, what);
}

double FixAnnulusBoundary::positive_arg(int narg, char **arg, int iarg, const std::string &what)
{
  return AnnulusArgs::positive_number(lmp, std::string("Fix ") + style, narg, arg, iarg, what);
}
