/* ----------------------------------------------------------------------
   USER-ANNULUS: compute annulus/bin (see docs/compute_annulus_bin.rst)
------------------------------------------------------------------------- */

#include "compute_annulus_bin.h"

#include "annulus_args.h"

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "fix_annulus_base.h"
#include "fix_annulus_wall.h"
#include "memory.h"
#include "modify.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

using namespace LAMMPS_NS;

namespace {

// Columns of the global array (1-based in LAMMPS: c_ID[bin][column]).
enum Column {
  COL_R,
  COL_Z,
  COL_COUNT,
  COL_ETA,
  COL_VR,
  COL_VTHETA,
  COL_VZ,
  COL_T2R,
  COL_T2THETA,
  COL_T2Z,
  COL_T2X,
  COL_TFR,
  COL_TFTHETA,
  COL_TFZ,
  COL_TFX,
  NUM_COLUMNS
};

double number(LAMMPS *lmp, int narg, char **arg, int iarg, const char *what)
{
  return AnnulusArgs::number(lmp, "Compute annulus/bin", narg, arg, iarg, what);
}

int count(LAMMPS *lmp, int narg, char **arg, int iarg, const char *what)
{
  return static_cast<int>(
      AnnulusArgs::whole_number(lmp, "Compute annulus/bin", narg, arg, iarg, what, 1, 100000));
}

}    // namespace

// The arguments of the compute, before the grid is made of them.
struct ComputeAnnulusBin::Arguments {
  double r_lo = -1.0, r_hi = -1.0, z_lo = 0.0, z_hi = 0.0, x0 = 0.0, y0 = 0.0;
  double dr = 0.0, dz = 0.0;
  bool have_radii = false, have_z = false, have_bin = false, have_axis = false;
  bool z_from_base = false, in_diameters = true, diameter_given = false;
  std::string base_id;
  int ntheta = 1, z_arg = -1, bin_arg = -1;
};

/* ----------------------------------------------------------------------
   one keyword at arg[iarg] into `a` (or the compute's own settings);
   returns the index of the next one
------------------------------------------------------------------------- */

int ComputeAnnulusBin::parse_keyword(int narg, char **arg, int iarg, Arguments &a)
{
  const std::string word = arg[iarg];
  if (word == "wall") {
    if (iarg + 1 >= narg) error->all(FLERR, "Compute annulus/bin: missing fix ID after 'wall'");
    wall_id = arg[iarg + 1];
    auto *wall = wall_fix();
    if (!wall)
      error->all(FLERR, iarg + 1, "Compute annulus/bin: '{}' is not a fix annulus/wall",
                 arg[iarg + 1]);
    a.r_lo = wall->get_geometry().inner_radius();
    a.r_hi = wall->get_geometry().outer_radius();
    if (!a.have_axis) {
      a.x0 = wall->get_geometry().x0();
      a.y0 = wall->get_geometry().y0();
    }
    a.have_radii = true;
    return iarg + 2;
  } else if (word == "radii") {
    a.r_lo = number(lmp, narg, arg, iarg + 1, "inner radius");
    a.r_hi = number(lmp, narg, arg, iarg + 2, "outer radius");
    if (a.r_lo < 0.0 || a.r_hi <= a.r_lo)
      error->all(FLERR, iarg + 1, "Compute annulus/bin: radii need 0 <= R_i < R_o, got {} {}",
                 arg[iarg + 1], arg[iarg + 2]);
    a.have_radii = true;
    return iarg + 3;
  } else if (word == "z") {
    if (iarg + 1 < narg && strcmp(arg[iarg + 1], "base") == 0) {
      a.z_from_base = true;
    } else {
      a.z_lo = number(lmp, narg, arg, iarg + 1, "z_lo");
    }
    a.z_hi = number(lmp, narg, arg, iarg + 2, "z_hi");
    a.z_arg = iarg + 2;
    a.have_z = true;
    return iarg + 3;
  } else if (word == "bin") {
    a.dr = number(lmp, narg, arg, iarg + 1, "radial bin width");
    a.dz = number(lmp, narg, arg, iarg + 2, "vertical bin width");
    if (a.dr <= 0.0 || a.dz <= 0.0)
      error->all(FLERR, iarg + 1, "Compute annulus/bin: bin widths must be > 0, got {} {}",
                 arg[iarg + 1], arg[iarg + 2]);
    if (iarg + 3 >= narg) error->all(FLERR, "Compute annulus/bin: 'bin' needs 'sigma' or 'box'");
    if (strcmp(arg[iarg + 3], "sigma") == 0)
      a.in_diameters = true;
    else if (strcmp(arg[iarg + 3], "box") == 0)
      a.in_diameters = false;
    else
      error->all(FLERR, iarg + 3, "Compute annulus/bin: bin units must be sigma or box, got '{}'",
                 arg[iarg + 3]);
    a.have_bin = true;
    a.bin_arg = iarg;
    return iarg + 4;
  } else if (word == "axis") {
    a.x0 = number(lmp, narg, arg, iarg + 1, "axis x0");
    a.y0 = number(lmp, narg, arg, iarg + 2, "axis y0");
    a.have_axis = true;
    return iarg + 3;
  } else if (word == "diameter") {
    diameter = number(lmp, narg, arg, iarg + 1, "diameter");
    if (diameter <= 0.0)
      error->all(FLERR, iarg + 1, "Compute annulus/bin: diameter must be > 0, got '{}'",
                 arg[iarg + 1]);
    a.diameter_given = true;
    return iarg + 2;
  } else if (word == "sectors") {
    a.ntheta = count(lmp, narg, arg, iarg + 1, "sectors");
    return iarg + 2;
  } else if (word == "weighting") {
    if (iarg + 1 >= narg) error->all(FLERR, "Compute annulus/bin: missing value for weighting");
    if (strcmp(arg[iarg + 1], "centre") == 0 || strcmp(arg[iarg + 1], "center") == 0)
      overlap = false;
    else if (strcmp(arg[iarg + 1], "overlap") == 0)
      overlap = true;
    else
      error->all(FLERR, iarg + 1,
                 "Compute annulus/bin: weighting must be centre or overlap, got '{}'",
                 arg[iarg + 1]);
    return iarg + 2;
  } else if (word == "base") {
    if (iarg + 1 >= narg) error->all(FLERR, "Compute annulus/bin: missing fix ID after 'base'");
    a.base_id = arg[iarg + 1];
    return iarg + 2;
  } else {
    error->all(FLERR, iarg, "Compute annulus/bin: unknown keyword '{}'", word);
  }
}

/* ----------------------------------------------------------------------
   compute ID group annulus/bin (wall FIX-ID | radii R_i R_o) z (z_lo|base) z_hi
       bin dr dz (sigma|box) [axis x0 y0] [diameter d] [sectors N]
       [weighting centre|overlap] [base ID]
------------------------------------------------------------------------- */

ComputeAnnulusBin::ComputeAnnulusBin(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), diameter(0.0), overlap(false), table(nullptr), table_rows(0)
{
  if (!atom->radius_flag || !atom->rmass_flag)
    error->all(FLERR,
               "Compute annulus/bin requires atom attributes radius and rmass (atom_style sphere)");
  // The bins are rings of an annulus and their packing fraction that of
  // spheres in a volume: a 2-d simulation has neither.
  if (domain->dimension != 3)
    error->all(FLERR,
               "Compute annulus/bin: needs a 3-d simulation (annular bins, grains as spheres); "
               "got dimension {}",
               domain->dimension);

  Arguments a;
  for (int iarg = 3; iarg < narg;) iarg = parse_keyword(narg, arg, iarg, a);
  if (!a.have_radii)
    error->all(FLERR, "Compute annulus/bin: needs 'wall FIX-ID' or 'radii R_i R_o'");
  if (!a.have_z) error->all(FLERR, "Compute annulus/bin: needs 'z z_lo z_hi' (z_lo may be 'base')");
  if (!a.have_bin) error->all(FLERR, "Compute annulus/bin: needs 'bin dr dz sigma|box'");
  if (a.z_from_base || !a.base_id.empty()) {
    const FixAnnulusBase *base = FixAnnulusBase::find(lmp, "Compute annulus/bin", a.base_id);
    if (a.z_from_base && !base)
      error->all(FLERR, "Compute annulus/bin: 'z base' needs a fix annulus/base defined first");
    if (a.z_from_base) a.z_lo = base->get_drive().mean_height();
  }
  if (a.z_hi <= a.z_lo)
    error->all(FLERR, a.z_arg, "Compute annulus/bin: z_hi {} must be above z_lo {}", a.z_hi,
               a.z_lo);

  if (!a.diameter_given) {
    double local = 0.0;
    for (int i = 0; i < atom->nlocal; i++)
      if (atom->mask[i] & groupbit) local = std::max(local, 2.0 * atom->radius[i]);
    MPI_Allreduce(&local, &diameter, 1, MPI_DOUBLE, MPI_MAX, world);
    if (diameter <= 0.0)
      error->all(FLERR, "Compute annulus/bin: no grains in the group yet; give 'diameter d'");
  }
  if (a.in_diameters) {
    a.dr *= diameter;
    a.dz *= diameter;
  }

  // Whole bins: the widths are rounded so that the bins tile the ranges (the
  // core's one rule, which refuses widths that give too many bins).
  annulus::GridSpec spec;
  spec.r_lo = a.r_lo;
  spec.r_hi = a.r_hi;
  spec.z_lo = a.z_lo;
  spec.z_hi = a.z_hi;
  spec.ntheta = a.ntheta;
  spec.x0 = a.x0;
  spec.y0 = a.y0;
  const std::string bin_words =
      fmt::format("'bin {} {} {}'", arg[a.bin_arg + 1], arg[a.bin_arg + 2], arg[a.bin_arg + 3]);
  for (int k = 0; k < 2; ++k) {
    const char *what = k == 0 ? "radial" : "vertical";
    try {
      if (k == 0)
        spec.nr = annulus::bin_count(a.r_lo, a.r_hi, a.dr);
      else
        spec.nz = annulus::bin_count(a.z_lo, a.z_hi, a.dz);
    } catch (const std::invalid_argument &e) {
      error->all(FLERR, a.bin_arg + 1 + k, "Compute annulus/bin: {} bin width {} in {}{}: {}", what,
                 arg[a.bin_arg + 1 + k], bin_words,
                 a.in_diameters ? fmt::format(" (sigma {})", diameter) : std::string(), e.what());
    }
  }
  try {
    grid = annulus::CylindricalGrid(spec);
  } catch (const std::invalid_argument &e) {
    error->all(FLERR, a.bin_arg + 1, "Compute annulus/bin: {}: {}", bin_words, e.what());
  }

  array_flag = 1;
  size_array_rows = grid.nbins();
  size_array_cols = NUM_COLUMNS;
  extarray = 0;
  memory->create(table, size_array_rows, NUM_COLUMNS, "annulus/bin:table");
  array = table;
  table_rows = size_array_rows;
}

/* ---------------------------------------------------------------------- */

ComputeAnnulusBin::~ComputeAnnulusBin()
{
  memory->destroy(table);
}

/* ---------------------------------------------------------------------- */

void ComputeAnnulusBin::init()
{
  if (!wall_id.empty() && !wall_fix())
    error->all(FLERR, "Compute annulus/bin: fix {} no longer exists", wall_id);
}

/* ---------------------------------------------------------------------- */

FixAnnulusWall *ComputeAnnulusBin::wall_fix() const
{
  if (wall_id.empty()) return nullptr;
  return dynamic_cast<FixAnnulusWall *>(modify->get_fix_by_id(wall_id));
}

/* ---------------------------------------------------------------------- */

void ComputeAnnulusBin::local_grains(std::vector<annulus::Grain> &grains) const
{
  grains.clear();
  double **x = atom->x, **v = atom->v;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    const annulus::Grain g{x[i][0], x[i][1], x[i][2],        v[i][0],
                           v[i][1], v[i][2], atom->rmass[i], atom->radius[i]};
    // One NaN would poison every average it enters; stop before it does.
    if (!(std::isfinite(g.x) && std::isfinite(g.y) && std::isfinite(g.z) && std::isfinite(g.vx) &&
          std::isfinite(g.vy) && std::isfinite(g.vz)))
      error->one(FLERR,
                 "Compute annulus/bin: atom {} has a non-finite position ({}, {}, {}) or "
                 "velocity ({}, {}, {}) on step {}",
                 atom->tag[i], g.x, g.y, g.z, g.vx, g.vy, g.vz, update->ntimestep);
    grains.push_back(g);
  }
}

/* ---------------------------------------------------------------------- */

void ComputeAnnulusBin::compute_array()
{
  invoked_array = update->ntimestep;
  using annulus::SampleSums;
  annulus::FieldAccumulator one(grid, overlap, 1);
  std::vector<annulus::Grain> grains;
  local_grains(grains);
  SampleSums sums = one.empty_sums();
  one.add_grains(grains, sums);
  std::vector<double> total(sums.values.size());
  MPI_Allreduce(sums.values.data(), total.data(), static_cast<int>(total.size()), MPI_DOUBLE,
                MPI_SUM, world);

  for (int b = 0; b < grid.nbins(); b++) {
    const double *s = &total[static_cast<size_t>(b) * SampleSums::kPerBin];
    double *row = table[b];
    const int ir = b % grid.nr(), iz = b / grid.nr();
    row[COL_R] = grid.r_centre(ir);
    row[COL_Z] = grid.z_centre(iz);
    const double w = s[SampleSums::kWeight], wm = s[SampleSums::kMass];
    row[COL_COUNT] = w;
    row[COL_ETA] = s[SampleSums::kVolume] / grid.bin_volume(b);
    for (int c = 0; c < 3; c++) row[COL_VR + c] = w > 0.0 ? s[SampleSums::kVelocity + c] / w : 0.0;
    const annulus::BinTemperatures t = annulus::bin_temperatures(s);
    for (int c = 0; c < 4; c++) {
      row[COL_T2R + c] = w > 0.0 ? t.second_moment[c] : 0.0;
      row[COL_TFR + c] = (w > 0.0 && wm > 0.0) ? t.fluctuation[c] : 0.0;
    }
  }
  array = table;
}

/* ---------------------------------------------------------------------- */

double ComputeAnnulusBin::memory_usage()
{
  return static_cast<double>(table_rows) * NUM_COLUMNS * sizeof(double);
}
