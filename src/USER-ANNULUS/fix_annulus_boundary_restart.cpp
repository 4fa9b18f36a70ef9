/* ----------------------------------------------------------------------
   USER-ANNULUS: the boundary fixes' per-atom data and restart files (see
   fix_annulus_boundary.h and annulus_restart_layout.h).
------------------------------------------------------------------------- */

#include "fix_annulus_boundary.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "gran_sub_mod.h"
#include "granular_model.h"
#include "memory.h"

#include <algorithm>
#include <stdexcept>

using namespace LAMMPS_NS;
using namespace Granular_NS;

/* ----------------------------------------------------------------------
   per-atom data: one block of size_history per surface (the model's
   history, the damping prefactor of the last step's contact, the force and
   torque of the last step), then the state the last step left
------------------------------------------------------------------------- */

double FixAnnulusBoundary::memory_usage()
{
  return (double) atom->nmax * (size_history * surfaces.size() + kStateSize) * sizeof(double);
}

void FixAnnulusBoundary::grow_arrays(int nmax)
{
  for (auto &s : surfaces) memory->grow(s.history, nmax, size_history, "annulus:history");
  memory->grow(last_state, nmax, kStateSize, "annulus:last_state");
}

void FixAnnulusBoundary::copy_arrays(int i, int j, int /*delflag*/)
{
  for (auto &s : surfaces)
    for (int m = 0; m < size_history; m++) s.history[j][m] = s.history[i][m];
  for (int m = 0; m < kStateSize; m++) last_state[j][m] = last_state[i][m];
}

void FixAnnulusBoundary::set_arrays(int i)
{
  for (auto &s : surfaces) forget_contact(s, i);
  std::fill(last_state[i], last_state[i] + kStateSize, 0.0);
}

int FixAnnulusBoundary::pack_exchange(int i, double *buf)
{
  int n = 0;
  for (auto &s : surfaces)
    for (int m = 0; m < size_history; m++) buf[n++] = s.history[i][m];
  for (int m = 0; m < kStateSize; m++) buf[n++] = last_state[i][m];
  return n;
}

int FixAnnulusBoundary::unpack_exchange(int nlocal, double *buf)
{
  int n = 0;
  for (auto &s : surfaces)
    for (int m = 0; m < size_history; m++) s.history[nlocal][m] = buf[n++];
  for (int m = 0; m < kStateSize; m++) last_state[nlocal][m] = buf[n++];
  return n;
}

int FixAnnulusBoundary::pack_restart(int i, double *buf)
{
  int n = 1;
  for (auto &s : surfaces)
    for (int m = 0; m < size_history; m++) buf[n++] = s.history[i][m];
  for (int m = 0; m < kStateSize; m++) buf[n++] = last_state[i][m];
  buf[0] = n;    // other fixes skip our block by this count
  return n;
}

void FixAnnulusBoundary::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[nlocal][m]);
  const int count = static_cast<int>(extra[nlocal][m]);
  const double *block = &extra[nlocal][m + 1];
  const int nsurfaces = static_cast<int>(surfaces.size());
  set_arrays(nlocal);

  // The layout of the file's blocks: from its global record (restart(),
  // called first) or, for files of the first format, the one of this fix
  // without the stored forces and state.
  const annulus::HistoryConversion conversion =
      restart_read ? restart_conversion : annulus::first_format_conversion(memory_slot);
  const bool forces = restart_read && restart_forces;
  const int expected = annulus::restart_block_count(conversion, nsurfaces, kStateSize);
  if (count != expected) {
    if (conversion.first_format)
      error->one(FLERR,
                 "Fix {}: the restart file holds {} contact-history values per grain and "
                 "surface, this fix's contact model keeps {}: the file was written with another "
                 "contact model (by an earlier version of the plugin, which did not store it); "
                 "give the model of the run that wrote it, or define the fix with another ID to "
                 "start without its contact histories and tallies",
                 style, (count - 1) / std::max(nsurfaces, 1) - 1, memory_slot);
    error->one(FLERR,
               "Fix {}: the restart file's per-atom block of atom {} has {} values where its "
               "layout gives {}: the file is damaged or was not written by this fix",
               style, atom->tag[nlocal], count, expected);
  }
  for (int k = 0; k < nsurfaces; k++)
    annulus::convert_history_block(conversion, block + k * conversion.size_block,
                                   surfaces[k].history[nlocal], memory_slot, kForceValues, forces);
  if (forces) {
    const double *state = block + nsurfaces * conversion.size_block;
    for (int j = 0; j < kStateSize; j++) last_state[nlocal][j] = state[j];
  }
}

int FixAnnulusBoundary::size_restart(int /*nlocal*/)
{
  return 1 + size_history * static_cast<int>(surfaces.size()) + kStateSize;
}

int FixAnnulusBoundary::maxsize_restart()
{
  return size_restart(0);
}

/* ----------------------------------------------------------------------
   global restart: the cumulative tallies (summed over ranks), the layout of
   the per-atom contact history, a fingerprint of the model and geometry,
   and the derived fix's extras (annulus_restart_layout.h)
------------------------------------------------------------------------- */

annulus::HistoryLayout FixAnnulusBoundary::history_layout() const
{
  const GranularModel *m = surfaces.front().model;
  annulus::HistoryLayout layout;
  layout.size_block = size_history;
  layout.memory_slot = memory_slot;
  for (int k = 0; k < NSUBMODELS; k++) {
    const GranSubMod *sub = m->sub_models[k];
    layout.sub_models.push_back(
        sub ? annulus::SubModelHistory{sub->name, sub->size_history, sub->history_index}
            : annulus::SubModelHistory{"none", 0, 0});
  }
  return layout;
}

double FixAnnulusBoundary::restart_fingerprint() const
{
  std::string text = contact_model.description() + "; " + geometry_description();
  for (const auto &s : surfaces)
    text += fmt::format("; {} {:.17g} {:.17g} {:.17g}", s.name, s.stiffness(), s.restitution(),
                        s.curvature_radius);
  return annulus::text_fingerprint(text);
}

void FixAnnulusBoundary::write_restart(FILE *fp)
{
  annulus::RestartRecord record;
  for (int k = 0; k < static_cast<int>(surfaces.size()); k++)
    record.tallies.push_back({totals(k).work, totals(k).dissipated});
  record.layout = history_layout();
  record.fingerprint = restart_fingerprint();
  record.extras = restart_extra_values();
  const std::vector<double> list = annulus::write_restart_record(record);
  if (comm->me == 0) {
    const int size = static_cast<int>(list.size() * sizeof(double));
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list.data(), sizeof(double), list.size(), fp);
  }
}

void FixAnnulusBoundary::restart(char *buf)
{
  const auto *list = reinterpret_cast<const double *>(buf);
  annulus::RestartRecord record;
  std::vector<std::string> kinds;
  for (int k = 0; k < NSUBMODELS; k++) kinds.emplace_back(AnnulusContactModel::kind_name(k));
  try {
    record = annulus::read_restart_record(list, static_cast<int>(restart_extra_values().size()),
                                          AnnulusContactModel::registered_names(lmp));
  } catch (std::runtime_error &e) {
    error->all(FLERR, "Fix {}: {}", style, e.what());
  }
  const int n = static_cast<int>(record.tallies.size());
  if (n != static_cast<int>(surfaces.size()))
    error->all(FLERR, "Fix {}: restart file has {} surfaces, the fix defines {}", style, n,
               surfaces.size());
  for (int k = 0; k < n; k++) {
    // Totals live on rank 0 only, so that the sum over ranks is right.
    surfaces[k].work = (comm->me == 0) ? record.tallies[k][0] : 0.0;
    surfaces[k].dissipated = (comm->me == 0) ? record.tallies[k][1] : 0.0;
  }
  totals_valid = false;
  restart_read = record.format != 1;
  restart_forces = false;
  if (restart_read) {
    try {
      restart_conversion = annulus::plan_history_conversion(record.layout, history_layout(), kinds);
    } catch (std::runtime_error &e) {
      error->all(FLERR, "Fix {}: {}", style, e.what());
    }
  }
  read_restart_extra(record.extras.data());
  // The forces of the file's last step are this fix's only with the same
  // model and geometry; otherwise the first setup evaluates them afresh.
  restart_forces =
      restart_read && restart_conversion.same_layout && record.fingerprint == restart_fingerprint();
}
