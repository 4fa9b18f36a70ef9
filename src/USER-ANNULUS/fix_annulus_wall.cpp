/* ----------------------------------------------------------------------
   USER-ANNULUS: fix annulus/wall (see the header and docs/fix_annulus_wall.rst)
------------------------------------------------------------------------- */

#include "fix_annulus_wall.h"

#include "fix_annulus_base.h"

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using annulus::Wall;

namespace {
enum WallOutput {
  DISSIPATED_INNER,
  DISSIPATED_OUTER,
  DISSIPATED_LID,
  CONTACTS_INNER,
  CONTACTS_OUTER,
  CONTACTS_LID,
  MAX_OVERLAP,
  STORED,
  RUN_MAX_OVERLAP,
  NUM_OUTPUTS
};
}    // namespace

/* ----------------------------------------------------------------------
   fix ID group annulus/wall granular <model ...> inner R_i|none outer R_o
       [restitution/inner e] [restitution/outer e] [stiffness/inner k]
       [stiffness/outer k] [axis x0 y0] [lid z] [restitution/lid e]
       [stiffness/lid k] [impact_speed v] [base ID]
------------------------------------------------------------------------- */

FixAnnulusWall::FixAnnulusWall(LAMMPS *lmp, int narg, char **arg) :
    FixAnnulusBoundary(lmp, narg, arg), inner_index(-1), outer_index(-1), lid_index(-1),
    lid_height(0.0), impact_speed_set(false)
{
  if (domain->xperiodic || domain->yperiodic)
    error->all(FLERR, "Fix annulus/wall cannot be used with a periodic x or y");

  double inner_radius = -1.0, outer_radius = -1.0, x0 = 0.0, y0 = 0.0;
  const double e_default = contact_model.default_restitution();
  const double k_default = contact_model.default_stiffness();
  double e_inner = e_default, e_outer = e_default, e_lid = e_default;
  double k_inner = k_default, k_outer = k_default, k_lid = k_default;
  bool have_lid = false;
  int inner_arg = -1, lid_setting_arg = -1;

  int iarg = first_fix_keyword;
  while (iarg < narg) {
    const std::string word = arg[iarg];
    if (word == "inner") {
      if (iarg + 1 < narg && strcmp(arg[iarg + 1], "none") == 0) {
        inner_radius = 0.0;
      } else {
        inner_radius = numeric_arg(narg, arg, iarg + 1, "inner radius");
        if (inner_radius < 0.0)
          error->all(FLERR, iarg + 1, "Fix annulus/wall: inner radius must be >= 0, got '{}'",
                     arg[iarg + 1]);
      }
      inner_arg = iarg + 1;
      iarg += 2;
    } else if (word == "outer") {
      outer_radius = positive_arg(narg, arg, iarg + 1, "outer radius");
      iarg += 2;
    } else if (word == "restitution/inner") {
      e_inner = positive_arg(narg, arg, iarg + 1, "inner-wall restitution");
      iarg += 2;
    } else if (word == "restitution/outer") {
      e_outer = positive_arg(narg, arg, iarg + 1, "outer-wall restitution");
      iarg += 2;
    } else if (word == "restitution/lid") {
      e_lid = positive_arg(narg, arg, iarg + 1, "lid restitution");
      lid_setting_arg = iarg;
      iarg += 2;
    } else if (word == "stiffness/inner") {
      k_inner = positive_arg(narg, arg, iarg + 1, "inner-wall stiffness");
      iarg += 2;
    } else if (word == "stiffness/outer") {
      k_outer = positive_arg(narg, arg, iarg + 1, "outer-wall stiffness");
      iarg += 2;
    } else if (word == "stiffness/lid") {
      k_lid = positive_arg(narg, arg, iarg + 1, "lid stiffness");
      lid_setting_arg = iarg;
      iarg += 2;
    } else if (word == "axis") {
      x0 = numeric_arg(narg, arg, iarg + 1, "axis x0");
      y0 = numeric_arg(narg, arg, iarg + 2, "axis y0");
      iarg += 3;
    } else if (word == "lid") {
      lid_height = numeric_arg(narg, arg, iarg + 1, "lid height");
      have_lid = true;
      iarg += 2;
    } else if (word == "impact_speed") {
      impact_speed = positive_arg(narg, arg, iarg + 1, "impact_speed");
      impact_speed_set = true;
      iarg += 2;
    } else if (word == "base") {
      if (iarg + 1 >= narg) error->all(FLERR, "Fix annulus/wall: missing fix ID after 'base'");
      base_id = arg[iarg + 1];
      iarg += 2;
    } else {
      error->all(FLERR, iarg, "Fix annulus/wall: unknown keyword '{}'", word);
    }
  }
  if (!have_lid && lid_setting_arg >= 0)
    error->all(FLERR, lid_setting_arg, "Fix annulus/wall: '{}' given without 'lid'",
               arg[lid_setting_arg]);
  if (inner_radius < 0.0)
    error->all(FLERR, "Fix annulus/wall: missing 'inner R_i' (use 'inner none' for no inner wall)");
  if (outer_radius < 0.0) error->all(FLERR, "Fix annulus/wall: missing 'outer R_o'");
  if (inner_radius >= outer_radius)
    error->all(FLERR, inner_arg,
               "Fix annulus/wall: inner radius {} must be smaller than outer radius {}",
               inner_radius, outer_radius);

  geometry = annulus::AnnulusGeometry(inner_radius, outer_radius, x0, y0);
  // Curvature radii as the contact model takes them: convex +R, concave -R.
  if (geometry.has_inner()) {
    inner_index = static_cast<int>(surfaces.size());
    add_surface("inner wall", k_inner, e_inner, inner_radius);
  }
  outer_index = static_cast<int>(surfaces.size());
  add_surface("outer wall", k_outer, e_outer, -outer_radius);
  if (have_lid) {
    lid_index = static_cast<int>(surfaces.size());
    add_surface("lid", k_lid, e_lid, 0.0);
  }

  size_vector = NUM_OUTPUTS;
  extlist = new int[NUM_OUTPUTS]{1, 1, 1, 1, 1, 1, 0, 1, 0};
}

/* ---------------------------------------------------------------------- */

void FixAnnulusWall::init()
{
  // Without a speed of its own, take the base's for the Hertz estimate (a
  // Hooke contact's time needs none).
  const bool needs_speed =
      !impact_speed_set && contact_model.normal_law() == annulus::NormalLaw::Hertz;
  if (needs_speed || !base_id.empty()) {
    const FixAnnulusBase *base = FixAnnulusBase::find(lmp, "Fix annulus/wall", base_id);
    if (base && !impact_speed_set) impact_speed = base->get_impact_speed();
  }

  double max_radius = 0.0, local_max = 0.0;
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->mask[i] & groupbit) local_max = std::max(local_max, atom->radius[i]);
  MPI_Allreduce(&local_max, &max_radius, 1, MPI_DOUBLE, MPI_MAX, world);
  if (geometry.outer_radius() - geometry.inner_radius() < 2.0 * max_radius)
    error->all(FLERR,
               "Fix annulus/wall: the annulus ({} to {}) is narrower than a grain of radius {}",
               geometry.inner_radius(), geometry.outer_radius(), max_radius);

  // The box must hold the outer wall and the lid: LAMMPS loses the grains
  // along them that leave a fixed boundary.
  const double axis[2] = {geometry.x0(), geometry.y0()};
  for (int d = 0; d < 2; d++) {
    const double reach[2] = {axis[d] - geometry.outer_radius(), axis[d] + geometry.outer_radius()};
    const bool outside[2] = {domain->boundary[d][0] == 1 && reach[0] < domain->boxlo[d],
                             domain->boundary[d][1] == 1 && reach[1] > domain->boxhi[d]};
    for (int side = 0; side < 2; side++)
      if (outside[side])
        error->all(FLERR,
                   "Fix annulus/wall: the outer wall (radius {} about the axis at ({}, {})) "
                   "reaches {} = {}, outside the box ({} to {}): the grains along it would leave "
                   "the box (LAMMPS's 'Lost atoms'); enlarge the box or move the axis",
                   geometry.outer_radius(), axis[0], axis[1], d == 0 ? "x" : "y", reach[side],
                   domain->boxlo[d], domain->boxhi[d]);
  }
  if (lid_index >= 0 && domain->boundary[2][1] == 1 && lid_height > domain->boxhi[2])
    error->all(FLERR,
               "Fix annulus/wall: the lid at z = {} is above the top of the box at z = {}: the "
               "grains under it would leave the box (LAMMPS's 'Lost atoms'); lower the lid or "
               "raise the box",
               lid_height, domain->boxhi[2]);

  FixAnnulusBoundary::init();
}

/* ---------------------------------------------------------------------- */

void FixAnnulusWall::contact_with_wall(Wall wall, int surface_index, int i)
{
  double **x = atom->x;
  const double radius = atom->radius[i];
  const annulus::WallContact c = geometry.contact(wall, x[i][0], x[i][1], radius);
  if (c.overlap > radius)
    error->one(FLERR,
               "Fix annulus/wall: atom {} at ({}, {}, {}) is outside the annulus (r = {}, "
               "walls at {} and {}; step {})",
               atom->tag[i], x[i][0], x[i][1], x[i][2], c.radial_distance, geometry.inner_radius(),
               geometry.outer_radius(), update->ntimestep);
  const double distance = radius - c.overlap;
  const double wall_to_centre[3] = {c.normal[0] * distance, c.normal[1] * distance, 0.0};
  const double at_rest[3] = {0.0, 0.0, 0.0};
  if (c.overlap > 0.0)
    apply_contact(surfaces[surface_index], i, wall_to_centre, at_rest);
  else
    end_contact(surfaces[surface_index], i, wall_to_centre, at_rest);
}

/* ---------------------------------------------------------------------- */

void FixAnnulusWall::post_force(int /*vflag*/)
{
  const std::vector<int> &list = begin_contacts();
  double **x = atom->x;
  const double *radius = atom->radius;
  const double at_rest[3] = {0.0, 0.0, 0.0};

  for (int i : list) {
    const double rsq = geometry.radial_distance_squared(x[i][0], x[i][1]);
    if (inner_index >= 0 && (geometry.touches(Wall::Inner, rsq, radius[i]) ||
                             touched_last_step(surfaces[inner_index], i)))
      contact_with_wall(Wall::Inner, inner_index, i);
    if (geometry.touches(Wall::Outer, rsq, radius[i]) ||
        touched_last_step(surfaces[outer_index], i))
      contact_with_wall(Wall::Outer, outer_index, i);
    if (lid_index >= 0) {
      const double gap = lid_height - x[i][2];
      const double wall_to_centre[3] = {0.0, 0.0, -gap};
      if (gap < radius[i]) {
        if (gap < 0.0)
          error->one(FLERR,
                     "Fix annulus/wall: atom {} at ({}, {}, {}) is above the lid at z = {} "
                     "(step {})",
                     atom->tag[i], x[i][0], x[i][1], x[i][2], lid_height, update->ntimestep);
        apply_contact(surfaces[lid_index], i, wall_to_centre, at_rest);
      } else if (touched_last_step(surfaces[lid_index], i)) {
        end_contact(surfaces[lid_index], i, wall_to_centre, at_rest);
      }
    }
  }
}

/* ---------------------------------------------------------------------- */

std::string FixAnnulusWall::geometry_description() const
{
  return fmt::format("walls {:.17g} {:.17g} axis {:.17g} {:.17g} lid {} {:.17g}",
                     geometry.inner_radius(), geometry.outer_radius(), geometry.x0(), geometry.y0(),
                     lid_index >= 0 ? 1 : 0, lid_height);
}

/* ---------------------------------------------------------------------- */

double FixAnnulusWall::get_restitution(Wall wall) const
{
  const int k = (wall == Wall::Inner) ? inner_index : outer_index;
  return k >= 0 ? surfaces[k].restitution() : 0.0;
}

/* ---------------------------------------------------------------------- */

bool FixAnnulusWall::may_touch(int i, double margin) const
{
  const double *x = atom->x[i];
  const double reach = atom->radius[i] + margin;
  const double rsq = geometry.radial_distance_squared(x[0], x[1]);
  if (geometry.touches(Wall::Inner, rsq, reach) || geometry.touches(Wall::Outer, rsq, reach))
    return true;
  return lid_index >= 0 && x[2] + reach > lid_height;
}

/* ---------------------------------------------------------------------- */

double FixAnnulusWall::compute_vector(int n)
{
  auto dissipated = [this](int k) { return k >= 0 ? totals(k).dissipated : 0.0; };
  auto contacts = [this](int k) { return k >= 0 ? totals(k).contacts : 0.0; };
  switch (n) {
  case DISSIPATED_INNER:
    return dissipated(inner_index);
  case DISSIPATED_OUTER:
    return dissipated(outer_index);
  case DISSIPATED_LID:
    return dissipated(lid_index);
  case CONTACTS_INNER:
    return contacts(inner_index);
  case CONTACTS_OUTER:
    return contacts(outer_index);
  case CONTACTS_LID:
    return contacts(lid_index);
  case MAX_OVERLAP: {
    double largest = 0.0;
    for (int k = 0; k < static_cast<int>(surfaces.size()); k++)
      largest = std::max(largest, totals(k).max_overlap);
    return largest;
  }
  case RUN_MAX_OVERLAP: {
    double largest = 0.0;
    for (int k = 0; k < static_cast<int>(surfaces.size()); k++)
      largest = std::max(largest, totals(k).run_max_overlap);
    return largest;
  }
  case STORED: {
    double sum = 0.0;
    for (int k = 0; k < static_cast<int>(surfaces.size()); k++) sum += totals(k).stored;
    return sum;
  }
  default:
    return 0.0;
  }
}
