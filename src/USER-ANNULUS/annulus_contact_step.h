// The timing of a boundary contact's damping within a velocity-Verlet step,
// LAMMPS-free. LAMMPS's granular models apply the damping force -c v_n with
// the half-step velocity v_n(t + dt/2) over the step's whole interval
// [t - dt/2, t + dt/2]; two first-order errors follow, which the boundary
// fixes correct with these functions:
// - velocity Verlet proper needs the velocity at the end of the step,
//   v_n(t + dt) = v_n(t + dt/2) + dt/(2m) [F - c v_n(t + dt)] (F every
//   other normal force), linear in v_n(t + dt) and solved exactly;
// - a contact begins and ends inside a step, not at its edges: its first
//   and last steps are credited with the part of the interval in contact.
// Together they take the worst restitution error at e = 0.2, dt = t_c/100
// from 2.4% to 0.1% (Hooke) and from 1.6% to 0.4% (Hertz); see
// bench/restitution.
#ifndef ANNULUS_CONTACT_STEP_H
#define ANNULUS_CONTACT_STEP_H

namespace annulus {

// The part of the step's interval in contact, in units of dt, for a contact
// that is on at time t with overlap `overlap` and normal speed `normal_speed`
// (< 0 approaching, the half-step one; the position moved by it times dt):
// 1 in the middle of a contact. On its first step (`first_step`, no contact
// on the last one) an approaching contact began overlap / |v_n| before t,
// credited instead of the first half step (at most one step before t).
double contact_start_weight(bool first_step, double overlap, double normal_speed, double dt);

// The part of the step's interval still in contact, in units of dt, on the
// step after a contact's last one: the grain at `gap` from the surface,
// separating at `separating_speed` > 0 (the half-step one), left it
// gap / v_n before t, so dt/2 - gap / v_n of [t - dt/2, t + dt/2] was in
// contact; when negative (down to -1/2) the last step's interval was not all
// in contact either, and the excess of its damping impulse is taken back.
double contact_end_weight(double gap, double separating_speed, double dt);

// The normal speed at the end of the step, v_n(t + dt), from the half-step
// one, every other normal force `force` on the grain and the damping
// coefficient `damping` (F_damp = -damping v_n(t + dt)) of a grain of mass
// `mass`: the exact solution of the velocity-Verlet half kick.
double end_of_step_normal_speed(double half_step_speed, double force, double damping, double mass,
                                double dt);

// The damped normal force F_el - damping v_n; with `limit_damping` (LAMMPS's
// keyword) never attractive.
double damped_normal_force(double elastic_force, double damping, double normal_speed,
                           bool limit_damping);

}    // namespace annulus

#endif
