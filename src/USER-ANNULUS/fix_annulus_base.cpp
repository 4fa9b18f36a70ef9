/* ----------------------------------------------------------------------
   USER-ANNULUS: fix annulus/base (see the header and docs/fix_annulus_base.rst)
------------------------------------------------------------------------- */

#include "fix_annulus_base.h"

#include "annulus_args.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "gran_sub_mod_normal.h"
#include "granular_model.h"
#include "modify.h"
#include "neigh_list.h"
#include "pair_granular.h"
#include "update.h"

#include <cmath>
#include <cstring>
#include <stdexcept>

using namespace LAMMPS_NS;

namespace {
enum BaseOutput {
  POSITION,
  VELOCITY,
  WORK,
  DISSIPATED,
  CONTACTS,
  MAX_OVERLAP,
  STORED,
  ENERGY_RESIDUAL,
  ENERGY_EXCESS,
  RUN_MAX_OVERLAP,
  NUM_OUTPUTS
};

// The energy check (see annulus::EnergyBudget): the boundary tallies are
// first order in the timestep, measured at up to 1% of the energy they pass
// with friction (1e-4 without), so twice that is allowed per energy passed;
// the contacts in progress and round-off may add a few 1e-3 of the energy
// scale (kinetic + elastic + weight x diameter of every grain), and 1% of it
// is allowed.
constexpr double kTallyErrorFraction = 0.02;
constexpr double kEnergyScaleFraction = 0.01;
constexpr bigint kDefaultEnergyCheckEvery = 1000;
}    // namespace

/* ----------------------------------------------------------------------
   fix ID group annulus/base granular <model ...> drive <shape> A f [keywords]
------------------------------------------------------------------------- */

FixAnnulusBase::FixAnnulusBase(LAMMPS *lmp, int narg, char **arg) :
    FixAnnulusBoundary(lmp, narg, arg), impact_speed_set(false),
    energy_check_every(kDefaultEnergyCheckEvery), budget(kTallyErrorFraction, kEnergyScaleFraction),
    worst_energy_excess(0.0), energy_warned(false), pair_energy_counted(false), grains_counted(0.0)
{
  if (domain->zperiodic) error->all(FLERR, "Fix annulus/base cannot be used with a periodic z");

  int iarg = first_fix_keyword;
  if (iarg >= narg || strcmp(arg[iarg], "drive") != 0)
    error->all(FLERR, iarg < narg ? iarg : Error::NOPOINTER,
               "Fix annulus/base: expected 'drive <sawtooth|ramp|sine> <amplitude> <frequency>'"
               " after the contact model, got '{}'",
               iarg < narg ? arg[iarg] : "end of line");
  if (iarg + 4 > narg)
    error->all(FLERR, iarg,
               "Fix annulus/base: 'drive' needs a shape, an amplitude and a frequency");
  annulus::DriveShape shape;
  if (!annulus::parse_drive_shape(arg[iarg + 1], shape))
    error->all(FLERR, iarg + 1,
               "Fix annulus/base: unknown drive shape '{}' (use sawtooth, ramp or sine)",
               arg[iarg + 1]);
  const double amplitude = numeric_arg(narg, arg, iarg + 2, "drive amplitude");
  if (amplitude < 0.0)
    error->all(FLERR, iarg + 2, "Fix annulus/base: drive amplitude must be >= 0, got '{}'",
               arg[iarg + 2]);
  const double frequency = positive_arg(narg, arg, iarg + 3, "drive frequency");
  iarg += 4;

  // By default the drive's clock starts when the fix is defined.
  double phase = 0.0, mean_height = 0.0, time_origin = simulation_time();
  int time_origin_arg = -1;
  while (iarg < narg) {
    const std::string word = arg[iarg];
    if (word == "phase") {
      phase = numeric_arg(narg, arg, iarg + 1, "phase");
    } else if (word == "zero") {
      mean_height = numeric_arg(narg, arg, iarg + 1, "mean base height 'zero'");
    } else if (word == "time_origin") {
      time_origin = numeric_arg(narg, arg, iarg + 1, "time_origin");
      time_origin_arg = iarg + 1;
    } else if (word == "impact_speed") {
      impact_speed = positive_arg(narg, arg, iarg + 1, "impact_speed");
      impact_speed_set = true;
    } else if (word == "energy_check") {
      energy_check_every = AnnulusArgs::whole_number(lmp, "Fix annulus/base", narg, arg, iarg + 1,
                                                     "energy_check interval", 0, MAXSMALLINT);
    } else {
      error->all(FLERR, iarg, "Fix annulus/base: unknown keyword '{}'", word);
    }
    iarg += 2;
  }
  // The phase is taken modulo 2 pi; a time origin too far from t = 0 for
  // the drive's clock to resolve the period is refused.
  try {
    drive = annulus::BaseDrive(shape, amplitude, frequency, phase, mean_height, time_origin);
  } catch (std::invalid_argument &e) {
    error->all(FLERR, time_origin_arg >= 0 ? time_origin_arg : Error::NOPOINTER,
               "Fix annulus/base: {}", e.what());
  }
  if (!impact_speed_set) impact_speed = 2.0 * drive.peak_speed();

  add_surface("base", default_stiffness, default_restitution, 0.0);
  size_vector = NUM_OUTPUTS;
  extlist = new int[NUM_OUTPUTS]{0, 0, 1, 1, 1, 0, 1, 1, 0, 0};
}

/* ---------------------------------------------------------------------- */

void FixAnnulusBase::init()
{
  // The box must hold the base's whole stroke: grains on the base follow it,
  // and LAMMPS loses the atoms that leave a fixed boundary.
  const double lowest = drive.mean_height() - std::fabs(drive.amplitude());
  const double highest = drive.mean_height() + std::fabs(drive.amplitude());
  if (domain->boundary[2][0] == 1 && lowest < domain->boxlo[2])
    error->all(FLERR,
               "Fix annulus/base: the base's lowest position z0 - A = {} is below the bottom of "
               "the box at z = {}: the grains on it would leave the box (LAMMPS's 'Lost "
               "atoms'); extend the box below it or make the lower z boundary shrink-wrapped "
               "(boundary ... m)",
               lowest, domain->boxlo[2]);
  if (domain->boundary[2][1] == 1 && highest >= domain->boxhi[2])
    error->all(FLERR,
               "Fix annulus/base: the base's highest position z0 + A = {} is not below the top "
               "of the box at z = {}: the grains on it would leave the box (LAMMPS's 'Lost "
               "atoms'); extend the box above it or make the upper z boundary shrink-wrapped",
               highest, domain->boxhi[2]);
  FixAnnulusBoundary::init();
  if (energy_check_every == 0) return;
  // The elastic energy of grain-grain contacts is counted for pair_style
  // granular with a Hooke or Hertz normal law; otherwise the check cannot
  // see it, and a dense bed's contacts would look like energy created.
  pair_energy_counted = (force->pair == nullptr);    // no pair style: no grain-grain contacts
  auto *pair = dynamic_cast<PairGranular *>(force->pair);
  if (pair && pair->nmodels > 0) {
    pair_energy_counted = true;
    for (int m = 0; m < pair->nmodels; m++) {
      const std::string &law = pair->models_list[m]->normal_model->name;
      if (law != "hooke" && law != "hertz" && law != "hertz/material") pair_energy_counted = false;
    }
  }
  if (!pair_energy_counted && comm->me == 0)
    error->warning(FLERR,
                   "Fix annulus/base: the energy check counts the elastic energy of grain-grain "
                   "contacts only for pair_style granular with hooke, hertz or hertz/material; "
                   "with pair style {} it is left out and the check is turned off "
                   "(energy_check 0 silences this)",
                   force->pair_style ? force->pair_style : "none");
}

/* ---------------------------------------------------------------------- */

void FixAnnulusBase::setup(int vflag)
{
  // The drive's clock must resolve the period over the whole run.
  const double end_time =
      simulation_time() +
      static_cast<double>(std::max<bigint>(update->laststep - update->ntimestep, 0)) * update->dt;
  for (double t : {simulation_time(), end_time}) {
    const std::string problem = drive.clock_problem(t);
    if (!problem.empty()) error->all(FLERR, "Fix annulus/base: {}", problem);
  }
  FixAnnulusBoundary::setup(vflag);
  // The budget starts at the end of the run's first step, when every
  // boundary fix has evaluated its contacts (setup order is fix order).
  budget = annulus::EnergyBudget(kTallyErrorFraction, kEnergyScaleFraction);
  worst_energy_excess = 0.0;
  energy_warned = false;
}

/* ---------------------------------------------------------------------- */

void FixAnnulusBase::post_force(int /*vflag*/)
{
  const std::vector<int> &list = begin_contacts();
  const double t = simulation_time();
  const double base_height = drive.position(t);
  const double base_velocity[3] = {0.0, 0.0, drive.velocity(t)};

  double **x = atom->x;
  const double *radius = atom->radius;
  Surface &base = surfaces[0];

  for (int i : list) {
    const double gap = x[i][2] - base_height;
    if (gap >= radius[i]) {
      if (touched_last_step(base, i)) {
        const double wall_to_centre[3] = {0.0, 0.0, gap};
        end_contact(base, i, wall_to_centre, base_velocity);
      }
      continue;
    }
    if (gap < 0.0)
      error->one(FLERR,
                 "Fix annulus/base: atom {} at ({}, {}, {}) is below the base at z = {} "
                 "(step {}): the timestep is too large or the grain was placed there",
                 atom->tag[i], x[i][0], x[i][1], x[i][2], base_height, update->ntimestep);
    const double wall_to_centre[3] = {0.0, 0.0, gap};
    apply_contact(base, i, wall_to_centre, base_velocity);
  }
}

/* ----------------------------------------------------------------------
   elastic energy of the grain-grain contacts of pair_style granular
------------------------------------------------------------------------- */

double FixAnnulusBase::pair_elastic_energy(bool &finite)
{
  auto *pair = dynamic_cast<PairGranular *>(force->pair);
  NeighList *list = pair ? pair->list : nullptr;
  if (!pair || !list || !pair_energy_counted) return 0.0;
  double **x = atom->x;
  double *radius = atom->radius;
  const int *type = atom->type, *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const bool half_ghosts = force->newton_pair == 0;
  double energy = 0.0;
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    if (!(mask[i] & groupbit)) continue;
    const int *jlist = list->firstneigh[i];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      Granular_NS::GranularModel *m = pair->models_list[pair->types_indices[type[i]][type[j]]];
      m->xi = x[i];
      m->xj = x[j];
      m->radi = radius[i];
      m->radj = radius[j];
      if (!m->check_contact()) continue;
      m->r = std::sqrt(m->rsq);
      m->delta = m->radsum - m->r;
      m->dR = m->delta * m->Reff;
      m->contact_radius = m->normal_model->calculate_contact_radius();
      // F = k delta^p stores k delta^(p+1) / (p+1): p = 1 Hooke, 3/2 Hertz.
      const double exponent = (m->normal_model->name == "hooke") ? 1.0 : 1.5;
      double u = m->normal_model->calculate_forces() * m->delta / (exponent + 1.0);
      if (j >= nlocal && half_ghosts) u *= 0.5;
      energy += u;
    }
  }
  finite = finite && std::isfinite(energy);
  return energy;
}

/* ---------------------------------------------------------------------- */

FixAnnulusBase::SceneEnergy FixAnnulusBase::scene_energy()
{
  double **x = atom->x, **v = atom->v, **omega = atom->omega;
  const double *rmass = atom->rmass, *radius = atom->radius;
  const int *mask = atom->mask;
  // Gravity from every fix gravity, as its own potential -m g.x.
  std::vector<std::pair<const double *, int>> gravities;
  for (auto *fix : modify->get_fix_by_style("^gravity")) {
    int dim = 0;
    auto *gvec = static_cast<const double *>(fix->extract("gvec", dim));
    if (gvec) gravities.emplace_back(gvec, fix->groupbit);
  }
  double local[5] = {0.0, 0.0, 0.0, 0.0, 1.0};    // kinetic, gravitational, weight x diameter,
                                                  // grains, all finite
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double m = rmass[i];
    const double inertia = 0.4 * m * radius[i] * radius[i];
    local[0] +=
        0.5 * m * (v[i][0] * v[i][0] + v[i][1] * v[i][1] + v[i][2] * v[i][2]) +
        0.5 * inertia *
            (omega[i][0] * omega[i][0] + omega[i][1] * omega[i][1] + omega[i][2] * omega[i][2]);
    for (const auto &g : gravities)
      if (mask[i] & g.second) {
        const double *a = g.first;
        local[1] -= m * (a[0] * x[i][0] + a[1] * x[i][1] + a[2] * x[i][2]);
        local[2] += m * std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]) * 2.0 * radius[i];
      }
    local[3] += 1.0;
  }
  bool finite = std::isfinite(local[0]) && std::isfinite(local[1]);
  const double pair_energy = pair_elastic_energy(finite);
  double sums[5] = {local[0], local[1], local[2], local[3], pair_energy};
  double all[5];
  MPI_Allreduce(sums, all, 5, MPI_DOUBLE, MPI_SUM, world);
  int finite_local = finite ? 1 : 0, finite_all = 0;
  MPI_Allreduce(&finite_local, &finite_all, 1, MPI_INT, MPI_MIN, world);

  SceneEnergy e{};
  e.kinetic = all[0];
  e.elastic = all[4];
  e.work = e.dissipated = 0.0;
  // Every boundary fix of the package: this base, the walls, other bases.
  for (auto *fix : modify->get_fix_by_style("^annulus/")) {
    auto *boundary = dynamic_cast<FixAnnulusBoundary *>(fix);
    if (!boundary) continue;
    e.elastic += boundary->total_stored();
    e.work += boundary->total_work();
    e.dissipated += boundary->total_dissipated();
  }
  e.mechanical = e.kinetic + all[1] + e.elastic;
  e.scale = e.kinetic + e.elastic + all[2];
  e.finite = finite_all == 1 && std::isfinite(e.mechanical) && std::isfinite(e.work) &&
             std::isfinite(e.dissipated);
  grains_counted = all[3];
  return e;
}

/* ---------------------------------------------------------------------- */

void FixAnnulusBase::end_of_step()
{
  FixAnnulusBoundary::end_of_step();
  if (energy_check_every == 0 || !pair_energy_counted) return;
  const bigint since = update->ntimestep - update->beginstep;
  if (budget.started() && since % energy_check_every != 0) return;
  const double grains_before = grains_counted;
  const SceneEnergy e = scene_energy();
  if (!e.finite)
    error->all(FLERR,
               "Fix annulus/base: the energy of the grains is not finite on step {} (kinetic {}, "
               "elastic {}, boundary work {}, dissipated {}): the run has blown up; reduce the "
               "timestep",
               update->ntimestep, e.kinetic, e.elastic, e.work, e.dissipated);
  // A grain added or lost changes the energy without any boundary doing so.
  if (!budget.started() || grains_counted != grains_before) {
    budget.start(e.mechanical, e.work, e.dissipated);
    return;
  }
  const double ratio = budget.check(e.mechanical, e.work, e.dissipated, e.scale);
  worst_energy_excess = std::max(worst_energy_excess, ratio);
  if (ratio > 1.0 && !energy_warned) {
    energy_warned = true;
    if (comm->me == 0)
      error->warning(FLERR,
                     "Fix annulus/base: energy was created on step {}: the grains' energy "
                     "changed by {:.4g} J since the run's first step while the boundaries "
                     "supplied {:.4g} J net; their difference rose {:.4g} J above its lowest "
                     "value (beyond the boundaries' tally error), over the tolerance {:.4g} J "
                     "(warned once per run); grain-grain contacts can "
                     "only dissipate, so the timestep is too large for the contacts or another "
                     "fix adds energy",
                     update->ntimestep, budget.energy_change(), budget.net_supplied(),
                     budget.excess(), budget.tolerance());
  }
}

/* ---------------------------------------------------------------------- */

bool FixAnnulusBase::may_touch(int i, double margin) const
{
  // The base never rises above its mean height plus the amplitude.
  const double highest = drive.mean_height() + std::fabs(drive.amplitude());
  return atom->x[i][2] - atom->radius[i] < highest + margin;
}

/* ---------------------------------------------------------------------- */

double FixAnnulusBase::compute_vector(int n)
{
  switch (n) {
  case POSITION:
    return drive.position(simulation_time());
  case VELOCITY:
    return drive.velocity(simulation_time());
  case WORK:
    return totals(0).work;
  case DISSIPATED:
    return totals(0).dissipated;
  case CONTACTS:
    return totals(0).contacts;
  case MAX_OVERLAP:
    return totals(0).max_overlap;
  case STORED:
    return totals(0).stored;
  case ENERGY_RESIDUAL:
    return budget.residual();
  case ENERGY_EXCESS:
    return worst_energy_excess;
  case RUN_MAX_OVERLAP:
    return totals(0).run_max_overlap;
  default:
    return 0.0;
  }
}

/* ---------------------------------------------------------------------- */

std::vector<double> FixAnnulusBase::restart_extra_values() const
{
  return {drive.time_origin()};
}

void FixAnnulusBase::read_restart_extra(const double *values)
{
  try {
    drive = drive.with_time_origin(values[0]);
  } catch (std::invalid_argument &e) {
    error->all(FLERR, "Fix annulus/base: restart file: {}", e.what());
  }
}

std::string FixAnnulusBase::geometry_description() const
{
  return fmt::format("base {} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g}",
                     annulus::drive_shape_name(drive.shape()), drive.amplitude(), drive.frequency(),
                     drive.phase(), drive.mean_height(), drive.time_origin());
}
