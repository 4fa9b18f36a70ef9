/* ----------------------------------------------------------------------
   USER-ANNULUS: fix annulus/base (see the header and docs/fix_annulus_base.rst)
------------------------------------------------------------------------- */

#include "fix_annulus_base.h"

#include "annulus_args.h"
#include "annulus_lammps_time.h"

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "modify.h"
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
}    // namespace

/* ----------------------------------------------------------------------
   fix ID group annulus/base granular <model ...> drive <shape> A f [keywords]
------------------------------------------------------------------------- */

FixAnnulusBase::FixAnnulusBase(LAMMPS *lmp, int narg, char **arg) :
    FixAnnulusBoundary(lmp, narg, arg), impact_speed_set(false), audit(lmp, groupbit)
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
  double phase = 0.0, mean_height = 0.0, time_origin = annulus_simulation_time(lmp);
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
      audit.set_interval(AnnulusArgs::whole_number(lmp, "Fix annulus/base", narg, arg, iarg + 1,
                                                   "energy_check interval", 0, MAXSMALLINT));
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

  add_surface("base", contact_model.default_stiffness(), contact_model.default_restitution(), 0.0);
  size_vector = NUM_OUTPUTS;
  extlist = new int[NUM_OUTPUTS]{0, 0, 1, 1, 1, 0, 1, 1, 0, 0};
}

/* ---------------------------------------------------------------------- */

void FixAnnulusBase::init()
{
  // The box must hold the base's whole stroke: grains on the base follow it,
  // and LAMMPS loses the atoms that leave a fixed boundary.
  const double lowest = drive.bottom();
  const double highest = drive.top();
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
  audit.init();
}

/* ---------------------------------------------------------------------- */

void FixAnnulusBase::setup(int vflag)
{
  // The drive's clock must resolve the period over the whole run.
  const double end_time =
      annulus_simulation_time(lmp) +
      static_cast<double>(std::max<bigint>(update->laststep - update->ntimestep, 0)) * update->dt;
  for (double t : {annulus_simulation_time(lmp), end_time}) {
    const std::string problem = drive.clock_problem(t);
    if (!problem.empty()) error->all(FLERR, "Fix annulus/base: {}", problem);
  }
  FixAnnulusBoundary::setup(vflag);
  audit.start_run();
}

/* ---------------------------------------------------------------------- */

void FixAnnulusBase::post_force(int /*vflag*/)
{
  const std::vector<int> &list = begin_contacts();
  const double t = annulus_simulation_time(lmp);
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

/* ---------------------------------------------------------------------- */

void FixAnnulusBase::end_of_step()
{
  FixAnnulusBoundary::end_of_step();
  audit.end_of_step();
}

/* ---------------------------------------------------------------------- */

FixAnnulusBase *FixAnnulusBase::find(LAMMPS *lmp, const std::string &command, const std::string &id)
{
  if (!id.empty()) {
    Fix *fix = lmp->modify->get_fix_by_id(id);
    if (!fix)
      lmp->error->all(FLERR, "{}: base '{}' is not the ID of a fix (keyword 'base ID')", command,
                      id);
    auto *base = dynamic_cast<FixAnnulusBase *>(fix);
    if (!base)
      lmp->error->all(FLERR,
                      "{}: base '{}' is a fix {}, not a fix annulus/base (keyword 'base ID')",
                      command, id, fix->style);
    return base;
  }
  std::vector<FixAnnulusBase *> bases;
  std::string ids;
  for (Fix *fix : lmp->modify->get_fix_list())
    if (auto *base = dynamic_cast<FixAnnulusBase *>(fix)) {
      bases.push_back(base);
      ids += (ids.empty() ? "" : ", ") + std::string(fix->id);
    }
  if (bases.size() > 1)
    lmp->error->all(FLERR,
                    "{}: there are {} fixes annulus/base ({}): choose one with the keyword "
                    "'base ID'",
                    command, bases.size(), ids);
  return bases.empty() ? nullptr : bases.front();
}

/* ---------------------------------------------------------------------- */

bool FixAnnulusBase::may_touch(int i, double margin) const
{
  // The base never rises above its mean height plus the amplitude.
  const double highest = drive.top();
  return atom->x[i][2] - atom->radius[i] < highest + margin;
}

/* ---------------------------------------------------------------------- */

double FixAnnulusBase::compute_vector(int n)
{
  switch (n) {
  case POSITION:
    return drive.position(annulus_simulation_time(lmp));
  case VELOCITY:
    return drive.velocity(annulus_simulation_time(lmp));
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
    return audit.residual();
  case ENERGY_EXCESS:
    return audit.worst_excess();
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
