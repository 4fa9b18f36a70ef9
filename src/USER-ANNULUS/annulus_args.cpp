#include "annulus_args.h"

#include "error.h"
#include "lammps.h"
#include "utils.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>

using namespace LAMMPS_NS;

double AnnulusArgs::number(LAMMPS *lmp, const std::string &command, int narg, char **arg, int iarg,
                           const std::string &what)
{
  if (iarg >= narg) lmp->error->all(FLERR, "{}: missing value for {}", command, what);
  if (!utils::is_double(arg[iarg]))
    lmp->error->all(FLERR, iarg, "{}: {} must be a number, got '{}'", command, what, arg[iarg]);
  // strtod rather than utils::numeric, whose range error names neither the
  // style nor the argument.
  errno = 0;
  const double value = std::strtod(arg[iarg], nullptr);
  if (errno == ERANGE || !std::isfinite(value))
    lmp->error->all(FLERR, iarg, "{}: {} must be a finite number, got '{}'", command, what,
                    arg[iarg]);
  return value;
}

long AnnulusArgs::whole_number(LAMMPS *lmp, const std::string &command, int narg, char **arg,
                               int iarg, const std::string &what, long lowest, long highest)
{
  if (iarg >= narg) lmp->error->all(FLERR, "{}: missing value for {}", command, what);
  errno = 0;
  const long value = std::strtol(arg[iarg], nullptr, 10);
  if (!utils::is_integer(arg[iarg]) || errno == ERANGE || value < lowest || value > highest)
    lmp->error->all(FLERR, iarg, "{}: {} must be a whole number from {} to {}, got '{}'", command,
                    what, lowest, highest, arg[iarg]);
  return value;
}
