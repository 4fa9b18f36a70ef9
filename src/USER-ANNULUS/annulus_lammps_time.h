/* -*- c++ -*- ----------------------------------------------------------
   USER-ANNULUS: the simulation time of the current timestep, for every
   style (one definition, so that the drive, the contacts and the averages
   agree on it).
------------------------------------------------------------------------- */

#ifndef LMP_ANNULUS_LAMMPS_TIME_H
#define LMP_ANNULUS_LAMMPS_TIME_H

#include "lammps.h"
#include "update.h"

namespace LAMMPS_NS {

// The time accumulated up to the last timestep change (update->atime, at
// step atimestep) plus the steps since, so that a changed timestep size
// does not rescale the past.
inline double annulus_simulation_time(const LAMMPS *lmp)
{
  const Update *update = lmp->update;
  return update->atime + static_cast<double>(update->ntimestep - update->atimestep) * update->dt;
}

}    // namespace LAMMPS_NS

#endif
