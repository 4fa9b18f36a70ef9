/* -*- c++ -*- ----------------------------------------------------------
   USER-ANNULUS: argument parsing shared by the styles, with errors that
   name the style, the argument and the offending word.
------------------------------------------------------------------------- */

#ifndef LMP_ANNULUS_ARGS_H
#define LMP_ANNULUS_ARGS_H

#include <string>

namespace LAMMPS_NS {
class LAMMPS;

namespace AnnulusArgs {
  // arg[iarg] as a finite number; `command` is e.g. "Fix annulus/base". A
  // subnormal number is taken as it is; one that underflows to 0 is an error.
  double number(LAMMPS *lmp, const std::string &command, int narg, char **arg, int iarg,
                const std::string &what);
  // The same, > 0.
  double positive_number(LAMMPS *lmp, const std::string &command, int narg, char **arg, int iarg,
                         const std::string &what);
  // arg[iarg] as a whole number in [lowest, highest].
  long whole_number(LAMMPS *lmp, const std::string &command, int narg, char **arg, int iarg,
                    const std::string &what, long lowest, long highest);
}    // namespace AnnulusArgs

}    // namespace LAMMPS_NS

#endif
