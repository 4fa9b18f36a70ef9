/* ----------------------------------------------------------------------
   USER-ANNULUS: the boundary fixes' contact forces and run boundaries (see
   fix_annulus_boundary.h).
------------------------------------------------------------------------- */

#include "fix_annulus_boundary.h"

#include "annulus_contact_step.h"
#include "annulus_lammps_time.h"

#include "atom.h"
#include "error.h"
#include "gran_sub_mod_damping.h"
#include "granular_model.h"
#include "group.h"
#include "math_extra.h"
#include "neighbor.h"
#include "update.h"

#include <algorithm>
#include <cmath>

using namespace LAMMPS_NS;
using namespace Granular_NS;

namespace {
// Moment of inertia of a grain over m r^2: fix nve/sphere's solid sphere.
constexpr double kSphereInertia = 0.4;
}    // namespace

/* ----------------------------------------------------------------------
   Run boundaries. LAMMPS's setup of a run recomputes every force from the
   current state, and the velocity it holds then is the end-of-step one, not
   the half-step one the contact model and the end-of-step damping take,
   while the timing of a contact's first and last step (apply_contact(),
   end_contact()) is a property of the step, not of the state. A setup that
   re-evaluated the contacts would apply another force than the last step
   did, and a script of many short runs would get other physics than one
   run (issue 15, item 8). So each step records what it applied and the
   state it left (end_of_step()); at setup an atom whose position, velocity,
   angular velocity and time are those bit for bit gets the same force and
   torque again, as with "run N pre no", which keeps the forces. Any other
   atom (the first run, an atom moved, given a velocity or inserted between
   runs, a changed time) is evaluated afresh, with its velocity taken as the
   end-of-step velocity it is. A setup changes no contact's history, but
   forgets the contact of an atom moved out of it between runs.
------------------------------------------------------------------------- */

const std::vector<int> &FixAnnulusBoundary::begin_contacts()
{
  totals_valid = false;
  const int update_history = update->setupflag ? 0 : 1;
  for (auto &s : surfaces) {
    s.stored = 0.0;
    s.max_overlap = 0.0;
    s.contacts = 0.0;
    s.model->history_update = update_history;
  }
  const std::vector<int> &list = contact_candidates();
  if (!update->setupflag) {
    // This step's forces replace the last step's.
    for (int i : list)
      for (auto &s : surfaces)
        std::fill(s.history[i] + force_slot, s.history[i] + size_history, 0.0);
    return list;
  }

  replayed.assign(atom->nlocal, 0);
  const double now = annulus_simulation_time(lmp);
  double **x = atom->x, **v = atom->v, **omega = atom->omega;
  for (int i : list) {
    const double *state = last_state[i];
    if (state[kStateValid] == 0.0) continue;
    bool same = std::fabs(state[kStateTime] - now) <= 1.0e-9 * update->dt;
    for (int k = 0; k < 3 && same; k++)
      same = state[k] == x[i][k] && state[3 + k] == v[i][k] && state[6 + k] == omega[i][k];
    if (!same) continue;
    replayed[i] = 1;
    for (auto &s : surfaces)
      for (int k = 0; k < 3; k++) {
        atom->f[i][k] += s.history[i][force_slot + k];
        atom->torque[i][k] += s.history[i][torque_slot + k];
      }
  }
  return list;
}

/* ---------------------------------------------------------------------- */

void FixAnnulusBoundary::end_of_step()
{
  // The state this step left, for the next run's setup (see above); only
  // candidates can hold a force of this step.
  double **x = atom->x, **v = atom->v, **omega = atom->omega;
  const double now = annulus_simulation_time(lmp);
  for (int i : candidates) {
    double *state = last_state[i];
    for (int k = 0; k < 3; k++) {
      state[k] = x[i][k];
      state[3 + k] = v[i][k];
      state[6 + k] = omega[i][k];
    }
    state[kStateTime] = now;
    state[kStateValid] = 1.0;
  }
}

/* ---------------------------------------------------------------------- */

void FixAnnulusBoundary::apply_force(Surface &surface, int i, const double force[3],
                                     const double torque[3])
{
  if (replaying(i)) return;    // the setup gave it the last step's force already
  MathExtra::add3(atom->f[i], force, atom->f[i]);
  MathExtra::add3(atom->torque[i], torque, atom->torque[i]);
  if (update->setupflag) return;
  double *memory = surface.history[i];
  for (int k = 0; k < 3; k++) {
    memory[force_slot + k] += force[k];
    memory[torque_slot + k] += torque[k];
  }
}

/* ---------------------------------------------------------------------- */

const std::vector<int> &FixAnnulusBoundary::contact_candidates()
{
  // The bound on displacements holds only when LAMMPS checks them every
  // step and rebuilds when needed (not with neigh_modify once yes), and the
  // list only while group membership cannot change.
  const bool bounded = neighbor->dist_check && neighbor->every == 1 && neighbor->delay == 0 &&
                       !neighbor->build_once && !group->dynamic[igroup];
  const bool stale = !bounded || update->setupflag || neighbor->ago == 0 || candidates_step < 0 ||
                     candidates_nlocal != atom->nlocal;
  if (!stale) return candidates;

  const double margin = bounded ? neighbor->skin : 0.0;
  const int *mask = atom->mask;
  double **x = atom->x, **v = atom->v;
  const double *radius = atom->radius, *rmass = atom->rmass;
  candidates.clear();
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    // A NaN position defeats every geometric test (and LAMMPS's neighbor
    // check, so that it stays put): stop here rather than let it spread.
    if (!(std::isfinite(x[i][0]) && std::isfinite(x[i][1]) && std::isfinite(x[i][2]) &&
          std::isfinite(v[i][0]) && std::isfinite(v[i][1]) && std::isfinite(v[i][2])))
      error->one(FLERR,
                 "Fix {}: atom {} has a non-finite position ({}, {}, {}) or velocity "
                 "({}, {}, {}) on step {}",
                 style, atom->tag[i], x[i][0], x[i][1], x[i][2], v[i][0], v[i][1], v[i][2],
                 update->ntimestep);
    // A point particle never touches a surface (it would pass through it
    // and be reported as crossing it), and a massless one has no dynamics.
    if (!(radius[i] > 0.0 && std::isfinite(radius[i]) && rmass[i] > 0.0 && std::isfinite(rmass[i])))
      error->one(FLERR,
                 "Fix {}: atom {} has radius {} and mass {}: the boundary fixes need grains "
                 "of finite radius > 0 and mass > 0 (set their diameter and mass or density)",
                 style, atom->tag[i], radius[i], rmass[i]);
    // Atoms that touched a surface on the last step stay: their contact's
    // end is settled this step.
    bool touched = false;
    for (const auto &s : surfaces) touched = touched || touched_last_step(s, i);
    if (touched || may_touch(i, margin)) {
      candidates.push_back(i);
    } else {
      for (auto &s : surfaces) forget_contact(s, i);
      last_state[i][kStateValid] = 0.0;
    }
  }
  candidates_step = update->ntimestep;
  candidates_nlocal = atom->nlocal;
  return candidates;
}

/* ---------------------------------------------------------------------- */

void FixAnnulusBoundary::forget_contact(Surface &surface, int i)
{
  std::fill(surface.history[i], surface.history[i] + size_history, 0.0);
}

/* ---------------------------------------------------------------------- */

void FixAnnulusBoundary::end_contact(Surface &surface, int i, const double wall_to_centre[3],
                                     const double wall_velocity[3])
{
  const double damping = surface.history[i][memory_slot];
  forget_contact(surface, i);
  // At a setup this is an atom moved out of a contact between runs (one
  // left as the last step left it is still in contact): nothing to credit.
  if (damping == 0.0 || update->setupflag) return;

  // The contact ended between the last step and this one: the part of the
  // step still in contact is damped (annulus::contact_end_weight).
  const double distance = MathExtra::len3(wall_to_centre);
  double normal[3];
  MathExtra::scale3(1.0 / distance, wall_to_centre, normal);
  const double gap = distance - atom->radius[i];
  double relative[3];
  MathExtra::sub3(atom->v[i], wall_velocity, relative);
  const double separating = MathExtra::dot3(relative, normal);
  if (separating <= 0.0) return;
  const double c = damping * annulus::contact_end_weight(gap, separating, dt);
  const double end_speed = annulus::end_of_step_normal_speed(
      separating, MathExtra::dot3(atom->f[i], normal), c, atom->rmass[i], dt);
  const double force = -c * end_speed;
  double applied[3];
  const double no_torque[3] = {0.0, 0.0, 0.0};
  MathExtra::scale3(force, normal, applied);
  apply_force(surface, i, applied, no_torque);
  surface.work += dt * force * MathExtra::dot3(normal, wall_velocity);
  surface.dissipated -= dt * force * end_speed;
}

/* ---------------------------------------------------------------------- */

void FixAnnulusBoundary::apply_contact(Surface &surface, int i, const double wall_to_centre[3],
                                       const double wall_velocity[3])
{
  GranularModel *m = surface.model;
  double vwall[3] = {wall_velocity[0], wall_velocity[1], wall_velocity[2]};
  double zero[3] = {0.0, 0.0, 0.0};
  const double radius = atom->radius[i];
  const bool setup = update->setupflag != 0;

  m->dx[0] = wall_to_centre[0];
  m->dx[1] = wall_to_centre[1];
  m->dx[2] = wall_to_centre[2];
  m->radi = radius;
  m->radj = surface.curvature_radius;
  if (!m->check_contact()) {
    end_contact(surface, i, wall_to_centre, wall_velocity);
    return;
  }
  m->meff = atom->rmass[i];
  m->vi = atom->v[i];
  m->vj = vwall;
  m->omegai = atom->omega[i];
  m->omegaj = zero;
  double *memory = surface.history[i];
  // The model's slots come first. A setup works on a copy: some sub-models
  // (twisting, the Coulomb limit of the tangential ones) rewrite the history
  // even when told not to update it.
  std::vector<double> scratch;
  if (setup) {
    scratch.assign(memory, memory + size_history);
    m->history = scratch.data();
  } else {
    m->history = memory;
  }
  // The model integrates its springs (tangential, rolling, twisting) over
  // the model's dt. A contact's first step has been in contact only since
  // the contact began, overlap / |v_n| ago (as its damping is timed):
  // integrating over the whole step would start the springs one slip of up
  // to a step too far, a first-order error in the tangential restitution.
  const bool first_step = memory[memory_slot] == 0.0;
  if (first_step && !setup) {
    double relative[3];
    MathExtra::sub3(atom->v[i], vwall, relative);
    const double distance = MathExtra::len3(wall_to_centre);
    const double approach = -MathExtra::dot3(relative, wall_to_centre) / distance;
    const double overlap = radius - distance;
    if (approach > 0.0) m->dt = std::min(dt, overlap / approach);
  }
  m->calculate_forces();
  m->dt = dt;

  // LAMMPS damps with the half-step velocity over the whole step; the
  // end-of-step velocity and the timing of the contact's first step are
  // taken instead (annulus_contact_step.h), the contact's end is credited by
  // end_contact() on the step after the last one. At a setup evaluated
  // afresh the velocity is already the end-of-step one: no solve.
  double force[3] = {m->forces[0], m->forces[1], m->forces[2]};
  const double damping = m->damping_model->get_damp_prefactor();    // F_damp = -c v_n
  double normal_speed = m->vnnr;
  double normal_force = m->Fntot;
  if (damping != 0.0) {
    const double c = damping * annulus::contact_start_weight(first_step, m->delta, m->vnnr, dt);
    const double other_force = MathExtra::dot3(atom->f[i], m->nx);
    if (!setup)
      normal_speed =
          annulus::end_of_step_normal_speed(m->vnnr, m->Fnormal + other_force, c, m->meff, dt);
    normal_force = annulus::damped_normal_force(m->Fnormal, c, normal_speed, m->limit_damping);
    const double change = normal_force - m->Fntot;
    for (int k = 0; k < 3; k++) force[k] += change * m->nx[k];
  }
  apply_force(surface, i, force, m->torquesi);
  // Remember the contact for the next step (a setup keeps the last step's).
  if (!setup) memory[memory_slot] = (damping != 0.0) ? damping : 1.0e-300;

  surface.contacts += 1.0;
  const double overlap = m->delta / (2.0 * radius);
  surface.max_overlap = std::max(surface.max_overlap, overlap);
  surface.run_max_overlap = std::max(surface.run_max_overlap, overlap);
  if (overlap > kOverlapWarning && !surface.overlap_warned) {
    surface.overlap_warned = true;
    error->warning(FLERR,
                   "Fix {}: atom {} overlaps the {} by {:.3g} of its diameter on step {} "
                   "(warned above {:.3g}, once per run): the contact is too soft, the grain "
                   "started inside the surface, or the timestep is too large",
                   style, atom->tag[i], surface.name, overlap, update->ntimestep, kOverlapWarning);
  }
  surface.stored += m->Fnormal * m->delta / (contact_model.force_exponent() + 1.0);
  if (!setup) {
    surface.work += dt * MathExtra::dot3(force, vwall);
    // Dissipation is the power of everything but the elastic normal force:
    // normal damping, and the tangential force and the torques (friction,
    // rolling, twisting) against the grain's motion relative to the surface,
    // at the end of the step, as the normal damping: v + dt/(2m) f and
    // omega + dt/(2I) torque, nve/sphere's last half kick with the forces on
    // the grain so far (this contact's included). A step's force changes the
    // kinetic energy by exactly dt F . v(t + dt) between the half steps; with
    // the half-step velocities the friction tally was first order in dt (5%
    // of the dissipation at t_c/28).
    const double half_kick = 0.5 * dt / atom->rmass[i];
    const double half_spin_kick = half_kick / (kSphereInertia * radius * radius);
    double tangential[3], relative[3], spin[3];
    for (int k = 0; k < 3; k++) {
      tangential[k] = force[k] - normal_force * m->nx[k];
      relative[k] = atom->v[i][k] + half_kick * atom->f[i][k] - vwall[k];
      spin[k] = atom->omega[i][k] + half_spin_kick * atom->torque[i][k];
    }
    surface.dissipated -=
        dt * ((normal_force - m->Fnormal) * normal_speed + MathExtra::dot3(tangential, relative) +
              MathExtra::dot3(m->torquesi, spin));
  }
}
