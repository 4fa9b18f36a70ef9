/* ----------------------------------------------------------------------
   USER-ANNULUS: fix annulus/ave, writing the field files: the destination
   in use and its fallbacks (see docs/fix_annulus_ave.rst)
------------------------------------------------------------------------- */

#include "fix_annulus_ave.h"

#include "annulus_lammps_time.h"

#include "comm.h"
#include "error.h"

using namespace LAMMPS_NS;

/* ----------------------------------------------------------------------
   FILE is checked when the fix is defined, not after the run: every file
   of its set (only the first processor writes them). The fallbacks of a
   writing that fails are fixed now too (named after the fix ID, in the
   working directory and the system's temporary directory).
------------------------------------------------------------------------- */

void FixAnnulusAve::settle_destinations()
{
  const std::string problem =
      on_first_rank(comm->me == 0 ? annulus::field_files_problem(path, modes()) : "");
  if (!problem.empty())
    error->all(FLERR, 6, "Fix annulus/ave: cannot write file '{}': {}", path, problem);
  destinations = annulus::field_file_destinations(path, "annulus-ave-" + std::string(id) + ".txt");
}

/* ----------------------------------------------------------------------
   The files may have become unwritable since the last run (a directory
   removed): an error while there is nothing to lose, else the averages go
   to a fallback at once.
------------------------------------------------------------------------- */

void FixAnnulusAve::recheck_destination()
{
  const std::string problem = on_first_rank(
      comm->me == 0 ? annulus::field_files_problem(destinations[destination], modes()) : "");
  if (!problem.empty()) {
    if (accumulator->samples() == 0)
      error->all(FLERR, "Fix annulus/ave: cannot write file '{}': {}", destinations[destination],
                 problem);
    write_files(problem);
  }
}

/* ---------------------------------------------------------------------- */

std::string FixAnnulusAve::on_first_rank(const std::string &text) const
{
  int size = comm->me == 0 ? static_cast<int>(text.size()) : 0;
  MPI_Bcast(&size, 1, MPI_INT, 0, world);
  std::string result = comm->me == 0 ? text : std::string(size, ' ');
  if (size > 0) MPI_Bcast(result.data(), size, MPI_CHAR, 0, world);
  return result;
}

/* ----------------------------------------------------------------------
   Writes the whole set to the destination in use, or else to the first
   fallback that takes it, moving there for good (and saying so). With
   current_unwritable, the destination in use is known not to be writable.
   Only when no destination takes the set are the averages lost: an error.
------------------------------------------------------------------------- */

void FixAnnulusAve::write_files(const std::string &current_unwritable)
{
  settings.time = annulus_simulation_time(lmp);
  const annulus::FieldAnalysis &a = current_analysis();
  int first = destination;
  std::string failures;
  if (!current_unwritable.empty()) {
    failures = fmt::format("cannot write {}: {}", destinations[first], current_unwritable);
    ++first;
  }
  int written = -1;
  if (comm->me == 0 && first < static_cast<int>(destinations.size())) {
    const std::vector<std::string> tried(destinations.begin() + first, destinations.end());
    const annulus::FieldFilesWritten outcome =
        annulus::write_field_files_to_first(tried, *accumulator, a, settings);
    if (outcome.index >= 0) written = first + outcome.index;
    for (const std::string &failure : outcome.failures)
      failures += (failures.empty() ? "" : "; ") + failure;
  }
  MPI_Bcast(&written, 1, MPI_INT, 0, world);
  if (written < 0)
    error->all(FLERR, "Fix annulus/ave: the averages of {} samples are lost: {}",
               accumulator->samples(), failures);
  if (written != destination) {
    destination = written;
    if (comm->me == 0)
      error->warning(
          FLERR,
          "Fix annulus/ave: {}; the averages are written to {} instead (the whole "
          "set: {}), and there from now on",
          failures, destinations[destination],
          utils::join_words(annulus::field_file_paths(destinations[destination], modes()), " "));
  }
}
