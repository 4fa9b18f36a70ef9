/* ----------------------------------------------------------------------
   USER-ANNULUS: the energy check of fix annulus/base (see the header)
------------------------------------------------------------------------- */

#include "fix_annulus_base_audit.h"

#include "fix_annulus_boundary.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix.h"
#include "force.h"
#include "gran_sub_mod_normal.h"
#include "granular_model.h"
#include "modify.h"
#include "neigh_list.h"
#include "pair_granular.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

using namespace LAMMPS_NS;

namespace {

// The energy check (see annulus::EnergyBudget): the boundary tallies are
// first order in the timestep, measured at up to 1% of the energy they pass
// with friction (1e-4 without), so twice that is allowed per energy passed;
// the contacts in progress and round-off may add a few 1e-3 of the energy
// scale (kinetic + elastic + weight x diameter of every grain), and 1% of it
// is allowed.
constexpr double kTallyErrorFraction = 0.02;
constexpr double kEnergyScaleFraction = 0.01;

}    // namespace

/* ---------------------------------------------------------------------- */

AnnulusEnergyAudit::AnnulusEnergyAudit(LAMMPS *lmp, int groupbit) :
    Pointers(lmp), groupbit(groupbit), budget(kTallyErrorFraction, kEnergyScaleFraction)
{}

/* ---------------------------------------------------------------------- */

void AnnulusEnergyAudit::init()
{
  if (every == 0) return;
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

void AnnulusEnergyAudit::start_run()
{
  // The budget starts at the end of the run's first step, when every
  // boundary fix has evaluated its contacts (setup order is fix order).
  budget = annulus::EnergyBudget(kTallyErrorFraction, kEnergyScaleFraction);
  worst_excess_ = 0.0;
  warned = false;
}

/* ----------------------------------------------------------------------
   elastic energy of the grain-grain contacts of pair_style granular
------------------------------------------------------------------------- */

double AnnulusEnergyAudit::pair_elastic_energy(bool &finite)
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

AnnulusEnergyAudit::SceneEnergy AnnulusEnergyAudit::scene_energy()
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

void AnnulusEnergyAudit::end_of_step()
{
  if (every == 0 || !pair_energy_counted) return;
  const bigint since = update->ntimestep - update->beginstep;
  if (budget.started() && since % every != 0) return;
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
  worst_excess_ = std::max(worst_excess_, ratio);
  if (ratio > 1.0 && !warned) {
    warned = true;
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
