/* -*- c++ -*- ----------------------------------------------------------
   USER-ANNULUS: common machinery of the boundary fixes annulus/base and
   annulus/wall. Not a style itself. Implemented in fix_annulus_boundary.cpp
   (set-up, checks, tallies), fix_annulus_boundary_contact.cpp (the contact
   forces and run boundaries) and fix_annulus_boundary_restart.cpp (per-atom
   data and restart files).

   Each fix owns one or more surfaces (base; inner wall, outer wall, lid).
   Every surface has its own LAMMPS GranularModel, built from the fix's
   "granular ..." words with that surface's stiffness and restitution, its
   own per-atom contact history (only when the model keeps one) and its own
   energy tallies.
------------------------------------------------------------------------- */

#ifndef LMP_FIX_ANNULUS_BOUNDARY_H
#define LMP_FIX_ANNULUS_BOUNDARY_H

#include "fix.h"

#include "annulus_restart_layout.h"
#include "fix_annulus_contact_model.h"

#include "update.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

namespace Granular_NS {
  class GranularModel;
}

class FixAnnulusBoundary : public Fix {
 public:
  FixAnnulusBoundary(class LAMMPS *, int, char **);
  ~FixAnnulusBoundary() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void end_of_step() override;
  void post_force_respa(int, int, int) override;
  void reset_dt() override;
  double compute_scalar() override;

  double memory_usage() override;
  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;

  void write_restart(FILE *) override;
  void restart(char *) override;

  // Impact speed used for the Hertz contact-time estimate; 0 when unknown.
  double get_impact_speed() const { return impact_speed; }
  // Energy budget of all surfaces of the fix, summed over ranks (collective
  // calls): work done on the grains, energy dissipated (both cumulative)
  // and elastic energy stored in the current contacts.
  double total_work();
  double total_dissipated();
  double total_stored() { return compute_scalar(); }

 protected:
  struct Surface {
    std::string name;    // "base", "inner wall", ...
    // Radius of curvature handed to the contact model as the wall's radius:
    // 0 for a plane, +R for a convex cylinder, -R for a concave one.
    double curvature_radius = 0.0;
    Granular_NS::GranularModel *model = nullptr;
    double **history = nullptr;
    // tallies: cumulative ones are per rank, summed on output
    double work = 0.0;               // done by the surface on the grains
    double dissipated = 0.0;         // by the non-conservative contact forces
    double stored = 0.0;             // elastic energy in current contacts
    double max_overlap = 0.0;        // largest overlap / grain diameter this step
    double run_max_overlap = 0.0;    // the same, largest since the run's setup
    double contacts = 0.0;           // grains in contact this step
    bool overlap_warned = false;     // this rank warned of a deep overlap in this run
    // The model holds the stiffness and restitution it was built with.
    double restitution() const { return AnnulusContactModel::restitution_of(model); }
    double stiffness() const { return AnnulusContactModel::stiffness_of(model); }
  };

  // Overlap (/ grain diameter) above which a contact is warned of, once per
  // run and surface: soft-sphere results then depart from the hard-sphere
  // limit by more than a few percent (the contact lasts a sizeable part of
  // the flight between collisions).
  static constexpr double kOverlapWarning = 0.05;

  // Adds a surface whose model is the fix's granular model with this
  // stiffness and restitution (the normal model's first two coefficients).
  Surface &add_surface(const std::string &name, double stiffness, double restitution,
                       double curvature_radius);

  // Call at the start of post_force(): resets the per-step tallies and
  // returns the local atoms of the group that may touch a surface before the
  // next reneighboring (LAMMPS rebuilds its lists before any atom has moved
  // half the skin, so an atom farther than the skin from every surface at
  // the last rebuild cannot touch one now; rebuilt when LAMMPS reneighbors,
  // every step when its neighbor settings give no such bound). At the setup
  // of a run it re-applies the force of the last step to the atoms whose
  // state is the one that step left (see "Run boundaries" in the .cpp).
  const std::vector<int> &begin_contacts();
  // True when local atom i is within `margin` of touching a surface of the
  // fix (or has crossed one), wherever the surfaces move before the next
  // reneighboring.
  virtual bool may_touch(int i, double margin) const = 0;
  // Force of the surface on local atom i, with wall_to_centre the vector from
  // the nearest point of the surface to the centre (|.| < radius) and
  // wall_velocity the surface's velocity there.
  void apply_contact(Surface &surface, int i, const double wall_to_centre[3],
                     const double wall_velocity[3]);
  // Atom i does not touch the surface now (wall_to_centre longer than its
  // radius). If it touched it on the last step, the contact ended during
  // this step: the damping of the part of the step still in contact is
  // applied, and the contact history is forgotten.
  void end_contact(Surface &surface, int i, const double wall_to_centre[3],
                   const double wall_velocity[3]);
  // True when atom i touched the surface on the last step.
  bool touched_last_step(const Surface &surface, int i) const
  {
    return surface.history[i][memory_slot] != 0.0;
  }
  // Forget everything about atom i's contact with the surface.
  void forget_contact(Surface &surface, int i);

  // Sums of the tallies over all ranks (cumulative and per step), cached
  // until the next post_force().
  struct Totals {
    double work, dissipated, stored, max_overlap, contacts, run_max_overlap;
  };
  const Totals &totals(int surface_index);

  // Number parsing with errors that name the style and the offending word.
  double numeric_arg(int narg, char **arg, int iarg, const std::string &what);
  double positive_arg(int narg, char **arg, int iarg, const std::string &what);

  // Extra global restart values of the derived fix, written after the tallies.
  virtual std::vector<double> restart_extra_values() const { return {}; }
  virtual void read_restart_extra(const double * /*values*/) {}
  // The derived fix's geometry (surface positions, drive), as text: with the
  // contact model it tells whether the forces stored in a restart file are
  // those this fix would apply.
  virtual std::string geometry_description() const = 0;

  // Smallest contact duration on a surface, for the stability check.
  double contact_time(const Surface &surface, double min_mass, double min_radius) const;

  // The fix's granular model, from its "granular ..." words.
  const AnnulusContactModel contact_model;
  std::vector<Surface> surfaces;
  int first_fix_keyword;    // index of the first argument after the granular model
  double impact_speed;      // for the Hertz contact-time estimate, 0 if unknown
  double dt;
  int nlevels_respa;

 private:
  // Per-atom state the fix keeps to replay the last step's force at a run's
  // setup: x (3), v (3), omega (3), time, valid flag.
  static constexpr int kStateSize = 11;
  static constexpr int kStateTime = 9;
  static constexpr int kStateValid = 10;
  // Force (3) and torque (3) of the last step in each surface's block, after
  // the model's history and the damping prefactor.
  static constexpr int kForceValues = 6;

  // Per atom and surface the fixes keep the contact model's history and, in
  // the last slot, the damping prefactor of the last step's contact (0 when
  // there was none), which times the damping of a contact's first and last
  // step.
  //
  // A run's setup re-evaluates the forces, with the full-step velocity and
  // without the last step's contact timing: to make a run boundary invisible
  // to the contacts (the same physics as "run N pre no"), each block also
  // keeps the force and torque the surface applied at the last step, and
  // per atom the fix keeps the state that step left (position, velocity,
  // angular velocity, time). At setup, an atom whose state is unchanged gets
  // the same force again; any other atom is evaluated afresh, with its
  // velocity taken as the end-of-step one it is.
  int size_history;              // per atom and surface: model history + 7
  int memory_slot;               // the damping prefactor of the last step's contact
  int force_slot;                // 3 values: force applied at the last step
  int torque_slot;               // 3 values: torque applied at the last step
  double **last_state;           // per atom: x, v, omega (9), time, valid flag
  std::vector<char> replayed;    // at setup: local atom i got its last force again
  std::vector<Totals> cached_totals;
  bigint totals_step;
  bool totals_valid;
  bool history_callbacks;
  bool order_warned;
  bool rotation_warned = false;
  // How the contact histories of the restart file being read convert into
  // this fix's (see restart() and unpack_restart()).
  bool restart_read;    // a record with a layout was read
  annulus::HistoryConversion restart_conversion;
  bool restart_forces;    // the file's last forces apply here
  std::vector<int> candidates;
  bigint candidates_step = -1;    // when the candidates were found, -1 for never
  int candidates_nlocal = 0;

  const std::vector<int> &contact_candidates();
  // Warns (once) of a fix defined after this one that adds forces.
  void warn_of_later_force_fixes();
  void warn_of_unintegrated_rotation();
  // The contact-history layout of the fix's model and a fingerprint of the
  // model and geometry, as written to restart files.
  annulus::HistoryLayout history_layout() const;
  double restart_fingerprint() const;
  bool replaying(int i) const { return update->setupflag && replayed[i]; }
  void apply_force(Surface &surface, int i, const double force[3], const double torque[3]);
};

}    // namespace LAMMPS_NS

#endif
