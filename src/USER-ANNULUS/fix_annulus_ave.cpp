/* ----------------------------------------------------------------------
   USER-ANNULUS: fix annulus/ave (see docs/fix_annulus_ave.rst)
------------------------------------------------------------------------- */

#include "fix_annulus_ave.h"

#include "annulus_args.h"
#include "annulus_lammps_time.h"
#include "annulus_study.h"

#include "atom.h"
#include "comm.h"
#include "compute_annulus_bin.h"
#include "error.h"
#include "fix_annulus_base.h"
#include "fix_annulus_wall.h"
#include "group.h"
#include "modify.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {

enum AveOutput {
  ROLL_CLASS,
  STRENGTH,
  STRENGTH_ERROR,
  UPFLOW_RADIUS,
  SAMPLES,
  BLOCKS,
  PSI_MAX,
  PSI_MIN,
  ORDER,
  ORDER_ERROR,
  INNER_FLUX,
  OUTER_FLUX,
  CELLS,
  EDDIES,
  NUM_OUTPUTS
};

long whole_number(LAMMPS *lmp, int narg, char **arg, int iarg, const char *what, long lowest)
{
  return AnnulusArgs::whole_number(lmp, "Fix annulus/ave", narg, arg, iarg, what, lowest,
                                   1000000000L);
}

double number(LAMMPS *lmp, int narg, char **arg, int iarg, const char *what)
{
  return AnnulusArgs::number(lmp, "Fix annulus/ave", narg, arg, iarg, what);
}

}    // namespace

/* ----------------------------------------------------------------------
   fix ID group annulus/ave Nevery compute-ID file FILE [block N] [write N]
       [min_weight W] [band z1 z2] [reduced yes|no] [gravity g]
       [wall_band b] [bulk_fraction q] [height_fraction f] [flux_fraction p]
       [significance k] [cell_significance s] [base ID]
------------------------------------------------------------------------- */

FixAnnulusAve::FixAnnulusAve(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), destination(0), bins(nullptr), bins_group(0), gravity_given(false),
    band_given(false), write_every(0), analysed_samples(-1)
{
  if (narg < 7) utils::missing_cmd_args(FLERR, "fix annulus/ave", error);
  const long every = whole_number(lmp, narg, arg, 3, "Nevery", 1);
  if (every > 1000000000L) error->all(FLERR, 3, "Fix annulus/ave: Nevery {} is too large", arg[3]);
  nevery = static_cast<int>(every);
  compute_id = arg[4];
  bins = dynamic_cast<ComputeAnnulusBin *>(modify->get_compute_by_id(compute_id));
  if (!bins) error->all(FLERR, 4, "Fix annulus/ave: '{}' is not a compute annulus/bin", compute_id);
  bins_group = bins->igroup;
  if (strcmp(arg[5], "file") != 0)
    error->all(FLERR, 5, "Fix annulus/ave: expected 'file FILE' after the compute ID, got '{}'",
               arg[5]);
  path = arg[6];

  const Keywords given = parse_keywords(narg, arg);
  settle_units();
  configure_analysis(given);
  settle_destinations();

  vector_flag = 1;
  size_vector = NUM_OUTPUTS;
  global_freq = nevery;
  extvector = 0;
}

/* ----------------------------------------------------------------------
   the optional keywords after 'file FILE'
------------------------------------------------------------------------- */

FixAnnulusAve::Keywords FixAnnulusAve::parse_keywords(int narg, char **arg)
{
  Keywords given;
  settings.min_weight = 10.0;
  annulus::RollCriterion &criterion = settings.criterion;
  int iarg = 7;
  while (iarg < narg) {
    const std::string word = arg[iarg];
    if (word == "block") {
      given.samples_per_block =
          static_cast<int>(whole_number(lmp, narg, arg, iarg + 1, "block", 1));
      iarg += 2;
    } else if (word == "write") {
      write_every = whole_number(lmp, narg, arg, iarg + 1, "write", 1);
      // Files are written on sampling steps.
      if (write_every % nevery != 0)
        error->all(FLERR, iarg + 1, "Fix annulus/ave: write {} must be a multiple of Nevery {}",
                   arg[iarg + 1], nevery);
      iarg += 2;
    } else if (word == "min_weight") {
      settings.min_weight = number(lmp, narg, arg, iarg + 1, "min_weight");
      if (settings.min_weight < 0.0)
        error->all(FLERR, iarg + 1, "Fix annulus/ave: min_weight must be >= 0, got '{}'",
                   arg[iarg + 1]);
      iarg += 2;
    } else if (word == "band") {
      settings.band_lo = number(lmp, narg, arg, iarg + 1, "band z_from");
      settings.band_hi = number(lmp, narg, arg, iarg + 2, "band z_to");
      if (settings.band_hi <= settings.band_lo)
        error->all(FLERR, iarg + 1, "Fix annulus/ave: band needs z_from < z_to, got {} {}",
                   arg[iarg + 1], arg[iarg + 2]);
      band_given = true;
      iarg += 3;
    } else if (const annulus::CriterionKey *key = annulus::criterion_key(word)) {
      // A keyword of the roll criterion, checked by the core as it is read:
      // the keywords before were valid, so an error is this one's.
      criterion.*key->field = number(lmp, narg, arg, iarg + 1, word.c_str());
      if (key->field == &annulus::RollCriterion::wall_band) given.wall_band = true;
      const std::string invalid = annulus::criterion_error(criterion);
      if (!invalid.empty()) error->all(FLERR, iarg + 1, "Fix annulus/ave: {}", invalid);
      iarg += 2;
    } else if (word == "reduced") {
      if (iarg + 1 >= narg) error->all(FLERR, "Fix annulus/ave: missing value for reduced");
      settings.reduced = utils::logical(FLERR, arg[iarg + 1], false, lmp) != 0;
      iarg += 2;
    } else if (word == "gravity") {
      settings.gravity = number(lmp, narg, arg, iarg + 1, "gravity");
      if (settings.gravity <= 0.0)
        error->all(FLERR, iarg + 1, "Fix annulus/ave: gravity must be > 0, got '{}'",
                   arg[iarg + 1]);
      gravity_given = true;
      iarg += 2;
    } else if (word == "base") {
      if (iarg + 1 >= narg) error->all(FLERR, "Fix annulus/ave: missing fix ID after 'base'");
      base_id = arg[iarg + 1];
      iarg += 2;
    } else {
      error->all(FLERR, iarg, "Fix annulus/ave: unknown keyword '{}'", word);
    }
  }
  return given;
}

/* ----------------------------------------------------------------------
   gravity of the reduced units: given, or g in SI or cgs units
------------------------------------------------------------------------- */

void FixAnnulusAve::settle_units()
{
  if (!settings.reduced || gravity_given) return;
  if (strcmp(update->unit_style, "si") == 0)
    settings.gravity = annulus::reference::kGravity;
  else if (strcmp(update->unit_style, "cgs") == 0)
    settings.gravity = annulus::reference::kGravityCgs;
  else
    error->all(FLERR, "Fix annulus/ave: reduced units need 'gravity g' with units {}",
               update->unit_style);
}

/* ----------------------------------------------------------------------
   the analysis settings from the compute's grid; the accumulator
------------------------------------------------------------------------- */

void FixAnnulusAve::configure_analysis(const Keywords &given)
{
  const annulus::CylindricalGrid &grid = bins->get_grid();
  settings.source = "LAMMPS fix annulus/ave";
  settings.diameter = bins->grain_diameter();
  settings.overlap_weighting = bins->overlap_weighting();
  settings.samples_per_block = given.samples_per_block;
  if (!band_given) {
    // The study's band: 2.5 to 5 grain diameters above the bottom of the grid.
    const annulus::HeightBand band =
        annulus::default_temperature_band(grid.spec().z_lo, settings.diameter);
    settings.band_lo = band.lo;
    settings.band_hi = band.hi;
  }
  // Wall bands that do not fit the grid: an error when asked for, else no
  // roll analysis (a grid for other fields), said once.
  const std::string unsuitable =
      annulus::criterion_error(settings.criterion, grid, settings.diameter);
  if (!unsuitable.empty()) {
    if (given.wall_band)
      error->all(FLERR, "Fix annulus/ave: {} of compute {}", unsuitable, compute_id);
    if (comm->me == 0)
      error->warning(FLERR, "Fix annulus/ave: no roll analysis: the default {} of compute {}",
                     unsuitable, compute_id);
  }
  accumulator = std::make_unique<annulus::FieldAccumulator>(grid, settings.overlap_weighting,
                                                            given.samples_per_block);
  if (grid.ntheta() > 1) sector_counts.assign(grid.ntheta(), 0.0);
}

/* ---------------------------------------------------------------------- */

int FixAnnulusAve::setmask()
{
  return END_OF_STEP;
}

/* ---------------------------------------------------------------------- */

void FixAnnulusAve::init()
{
  bins = dynamic_cast<ComputeAnnulusBin *>(modify->get_compute_by_id(compute_id));
  if (!bins) error->all(FLERR, "Fix annulus/ave: compute {} no longer exists", compute_id);
  // A compute redefined under the same ID must bin as the one being
  // averaged: the same grid, sectors, weighting, diameter and group.
  std::string changed =
      annulus::grid_difference(accumulator->grid().spec(), bins->get_grid().spec());
  auto add = [&](const std::string &what) { changed += (changed.empty() ? "" : "; ") + what; };
  if (bins->overlap_weighting() != settings.overlap_weighting)
    add(fmt::format("weighting {}, now {}", settings.overlap_weighting ? "overlap" : "centre",
                    bins->overlap_weighting() ? "overlap" : "centre"));
  if (bins->grain_diameter() != settings.diameter)
    add(fmt::format("diameter {}, now {}", settings.diameter, bins->grain_diameter()));
  if (bins->igroup != bins_group)
    add(fmt::format("group {}, now {}", group->names[bins_group], group->names[bins->igroup]));
  if (!changed.empty())
    error->all(FLERR,
               "Fix annulus/ave: compute {} was replaced by one that bins otherwise ({}) since "
               "the fix was defined; define the fix again to average with it",
               compute_id, changed);

  recheck_destination();

  // Mean grain mass for the reduced units; the walls for Eq. (5).
  double local[2] = {0.0, 0.0}, total[2];
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->mask[i] & bins->groupbit) {
      local[0] += atom->rmass[i];
      local[1] += 1.0;
    }
  MPI_Allreduce(local, total, 2, MPI_DOUBLE, MPI_SUM, world);
  if (total[1] > 0.0) settings.mass = total[0] / total[1];
  // The classifier leaves out the rows the base sweeps.
  if (const FixAnnulusBase *base = FixAnnulusBase::find(lmp, "Fix annulus/ave", base_id))
    settings.roll_z_min = annulus::roll_rows_bottom(base->get_drive().top(), settings.diameter);
  if (auto *wall = bins->wall_fix()) {
    annulus::set_walls(settings, wall->get_geometry(), wall->get_restitution(annulus::Wall::Inner),
                       wall->get_restitution(annulus::Wall::Outer));
  }
}

/* ---------------------------------------------------------------------- */

void FixAnnulusAve::sample()
{
  // The window starts one sampling interval before its first sample, so
  // that its blocks tile it.
  const double interval = nevery * update->dt;
  if (accumulator->samples() == 0) settings.window_start = annulus_simulation_time(lmp) - interval;
  settings.block_duration = settings.samples_per_block * interval;
  std::vector<annulus::Grain> grains;
  bins->local_grains(grains);
  annulus::SampleSums sums = accumulator->empty_sums();
  accumulator->add_grains(grains, sums);
  annulus::SampleSums total = accumulator->empty_sums();
  MPI_Allreduce(sums.values.data(), total.values.data(), static_cast<int>(sums.values.size()),
                MPI_DOUBLE, MPI_SUM, world);
  accumulator->commit_sample(total);
  if (!sector_counts.empty()) {
    std::vector<double> local(sector_counts.size(), 0.0), all(sector_counts.size());
    annulus::add_sector_counts(accumulator->grid(), grains, local);
    MPI_Allreduce(local.data(), all.data(), static_cast<int>(all.size()), MPI_DOUBLE, MPI_SUM,
                  world);
    for (size_t k = 0; k < all.size(); k++) sector_counts[k] += all[k];
  }
}

/* ---------------------------------------------------------------------- */

void FixAnnulusAve::end_of_step()
{
  sample();
  if (write_every > 0 && update->ntimestep % write_every == 0) write_files();
}

/* ---------------------------------------------------------------------- */

void FixAnnulusAve::post_run()
{
  if (accumulator->samples() > 0) write_files();
}

/* ---------------------------------------------------------------------- */

const annulus::FieldAnalysis &FixAnnulusAve::current_analysis()
{
  if (analysed_samples != accumulator->samples()) {
    try {
      analysis = annulus::analyse_fields(*accumulator, settings, sector_counts);
    } catch (std::exception &e) {
      error->all(FLERR, "Fix annulus/ave: {}", e.what());
    }
    analysed_samples = accumulator->samples();
  }
  return analysis;
}

/* ---------------------------------------------------------------------- */

double FixAnnulusAve::compute_vector(int n)
{
  const annulus::FieldAnalysis &a = current_analysis();
  const double stream_scale =
      settings.reduced ? std::sqrt(settings.diameter / settings.gravity) : 1.0;
  const double length_scale = settings.reduced ? 1.0 / settings.diameter : 1.0;
  switch (n) {
  case ROLL_CLASS:
    return static_cast<double>(a.rolls.roll_class);
  case STRENGTH:
    return a.rolls.strength * stream_scale;
  case STRENGTH_ERROR:
    return a.rolls.strength_error * stream_scale;
  case UPFLOW_RADIUS:
    return a.rolls.upflow_radius * length_scale;
  case SAMPLES:
    return static_cast<double>(accumulator->samples());
  case BLOCKS:
    return static_cast<double>(accumulator->complete_blocks());
  case PSI_MAX:
    return a.rolls.positive.psi * stream_scale;
  case PSI_MIN:
    return a.rolls.negative.psi * stream_scale;
  case ORDER:
    return a.rolls.order;
  case ORDER_ERROR:
    return a.rolls.order_error;
  case INNER_FLUX:
    return a.rolls.inner.mean_flux * stream_scale;
  case OUTER_FLUX:
    return a.rolls.outer.mean_flux * stream_scale;
  case CELLS:
    return static_cast<double>(a.rolls.cells.size());
  case EDDIES:
    return static_cast<double>(
        std::count_if(a.rolls.cells.begin(), a.rolls.cells.end(), [](const annulus::RollCell &c) {
          return c.kind == annulus::CellKind::Eddy;
        }));
  default:
    return 0.0;
  }
}
