/* ----------------------------------------------------------------------
   USER-ANNULUS: fix annulus/base (see the header and docs/fix_annulus_base.rst)
------------------------------------------------------------------------- */

#include "fix_annulus_base.h"

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "update.h"

#include <cmath>
#include <cstring>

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
  NUM_OUTPUTS
};

double simulation_time(const Update *update)
{
  return update->atime + static_cast<double>(update->ntimestep - update->atimestep) * update->dt;
}
}    // namespace

/* ----------------------------------------------------------------------
   fix ID group annulus/base granular <model ...> drive <shape> A f [keywords]
------------------------------------------------------------------------- */

FixAnnulusBase::FixAnnulusBase(LAMMPS *lmp, int narg, char **arg) :
    FixAnnulusBoundary(lmp, narg, arg), time_origin(simulation_time(update)),
    impact_speed_set(false)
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

  double phase = 0.0, mean_height = 0.0;
  while (iarg < narg) {
    const std::string word = arg[iarg];
    if (word == "phase") {
      phase = numeric_arg(narg, arg, iarg + 1, "phase");
    } else if (word == "zero") {
      mean_height = numeric_arg(narg, arg, iarg + 1, "mean base height 'zero'");
    } else if (word == "time_origin") {
      time_origin = numeric_arg(narg, arg, iarg + 1, "time_origin");
    } else if (word == "impact_speed") {
      impact_speed = positive_arg(narg, arg, iarg + 1, "impact_speed");
      impact_speed_set = true;
    } else {
      error->all(FLERR, iarg, "Fix annulus/base: unknown keyword '{}'", word);
    }
    iarg += 2;
  }
  drive = annulus::BaseDrive(shape, amplitude, frequency, phase, mean_height);
  if (!impact_speed_set) impact_speed = 2.0 * drive.peak_speed();

  add_surface("base", default_stiffness, default_restitution, 0.0);
  size_vector = NUM_OUTPUTS;
  extlist = new int[NUM_OUTPUTS]{0, 0, 1, 1, 1, 0, 1};
}

/* ---------------------------------------------------------------------- */

double FixAnnulusBase::drive_time() const
{
  return simulation_time(update) - time_origin;
}

/* ---------------------------------------------------------------------- */

void FixAnnulusBase::post_force(int /*vflag*/)
{
  begin_contacts();
  const double t = drive_time();
  const double base_height = drive.position(t);
  const double base_velocity[3] = {0.0, 0.0, drive.velocity(t)};

  double **x = atom->x;
  const double *radius = atom->radius;
  Surface &base = surfaces[0];

  for (int i : contact_candidates()) {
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
    return drive.position(drive_time());
  case VELOCITY:
    return drive.velocity(drive_time());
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
  default:
    return 0.0;
  }
}

/* ---------------------------------------------------------------------- */

std::vector<double> FixAnnulusBase::restart_extra_values() const
{
  return {time_origin};
}

void FixAnnulusBase::read_restart_extra(const double *values)
{
  time_origin = values[0];
}
