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
  const bool out_of_range = errno == ERANGE;
  if (!std::isfinite(value))
    lmp->error->all(FLERR, iarg,
                    "{}: {} must be a finite number, got '{}' (beyond the range of a double, "
                    "about 1.8e308)",
                    command, what, arg[iarg]);
  // strtod reports ERANGE on underflow too: a subnormal number (below
  // 2.2e-308) is finite and taken as it is; a nonzero one that rounds to 0
  // (below 4.9e-324) is not representable.
  if (out_of_range && value == 0.0)
    lmp->error->all(FLERR, iarg,
                    "{}: {} '{}' is too close to 0 for a double (the smallest is about "
                    "4.9e-324); give 0 or a larger number",
                    command, what, arg[iarg]);
  return value;
}

double AnnulusArgs::positive_number(LAMMPS *lmp, const std::string &command, int narg, char **arg,
                                    int iarg, const std::string &what)
{
  const double value = number(lmp, command, narg, arg, iarg, what);
  if (value <= 0.0)
    lmp->error->all(FLERR, iarg, "{}: {} must be > 0, got '{}'", command, what, arg[iarg]);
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
