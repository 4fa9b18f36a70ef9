// The reference event-driven engine for inelastic hard spheres, smooth or
// rough, in the vibrated annulus (docs/physics.rst sections 3, 4, 7 and 8): the interface shared by
// the engine (tests/edmd/engine) and its front end (tests/edmd/app).
// Units are those of the caller (SI in scene files); gravity is along -z.
#ifndef ANNULUS_EDMD_ENGINE_H
#define ANNULUS_EDMD_ENGINE_H

#include "annulus_drive.h"
#include "annulus_field_file.h"
#include "annulus_geometry.h"
#include "annulus_study.h"

#include <cstdint>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace annulus::edmd {

enum class Domain {
  Annulus,       // coaxial walls about a vertical axis, driven base, optional lid
  PeriodicBox    // bulk tests: periodic box [0, L)^3, no walls, no base
};

// The tangential half of a collision rule, Walton's (docs/physics.rst
// section 8): the tangential velocity of the contact points is reversed by
// beta = min(tangential_restitution, -1 + friction (1 + 1/q) J_n / (m_eff |g_t|)),
// sticking below the Coulomb limit and sliding at it. friction 0 (or a
// tangential restitution of -1) is the smooth, frictionless contact.
struct Roughness {
  double friction = 0.0;                   // Coulomb coefficient mu >= 0
  double tangential_restitution = -1.0;    // beta_0 in [-1, 1]
  bool rough() const { return friction > 0.0 && tangential_restitution > -1.0; }
};

struct EngineConfig {
  Domain domain = Domain::Annulus;
  double diameter = reference::kDiameter;    // sigma (monodisperse)
  double mass = reference::kMass;
  double gravity = reference::kGravity;    // along -z; must be 0 in a periodic box

  // Annulus. The walls (inner radius 0: no inner wall); the engine needs
  // their axis on the z axis (x0 = y0 = 0) and refuses another.
  AnnulusGeometry geometry{reference::kInnerRadius, reference::kOuterRadius};
  BaseDrive drive;    // base height z_b(t); amplitude 0 = static base
  double lid_height = std::numeric_limits<double>::infinity();    // infinite: no lid
  // Idealised base of zero amplitude (docs/physics.rst section 7, "zero amplitude sawtooth"):
  // the base stays at drive.mean_height() but an impact at time t sees the
  // base velocity drive.velocity(t) (e.g. the constant speed of a ramp).
  bool flat_base = false;
  // The highest and the lowest base heights: the drive's stroke, or its mean
  // height for a flat base.
  double base_top() const { return flat_base ? drive.mean_height() : drive.top(); }
  double base_bottom() const { return flat_base ? drive.mean_height() : drive.bottom(); }

  // Periodic box edge lengths
  double box[3] = {1.0, 1.0, 1.0};

  // Restitution coefficients (values above 1 accepted at the boundaries).
  double e_grain = 0.91, e_base = 0.91, e_inner = 0.79, e_outer = 0.79, e_lid = 1.0;
  // Friction of each kind of contact (all smooth by default). With any rough
  // kind the engine follows the grains' spins; rotation needs inertia > 0.
  Roughness rough_grain, rough_base, rough_inner, rough_outer, rough_lid;
  // Moment of inertia I = inertia m (sigma/2)^2: 2/5 for a solid sphere.
  double inertia = 0.4;
  bool rotation() const;    // any kind of contact is rough

  // TC model: a collision is elastic (and smooth) when either partner (a
  // boundary never counts as a partner) collided less than tc ago. 0 disables it.
  double tc = 0.0;    // the engine documents and applies its default when negative

  // Guards of a run (docs/annulus_edmd.rst, "Stress runs and failure modes"):
  // run_until throws RunFailure when one trips. v_ref, the speed scale, is the
  // larger of sqrt(g sigma) and the drive's peak speed (the initial rms speed
  // when both are 0).
  // Stall: every stall_events events (0: max(1e6, 100 N)) the clock must have
  // advanced by stall_time (negative: 1e-3 sigma / v_ref; 0: no check).
  std::uint64_t stall_events = 0;
  double stall_time = -1.0;
  // No grain faster than speed_limit after a collision (negative: 1e4 v_ref;
  // infinite: no check).
  double speed_limit = -1.0;
  // Largest overlap (in sigma) of two grains or of a grain with a boundary at
  // any event, and in check().
  double overlap_limit = 1e-8;
};

// A run that cannot go on correctly: inelastic collapse or another stall, a
// grain beyond a boundary or overlapping another, a runaway speed, a
// non-finite value. The engine is left at the last fully processed event
// (time()): its state and tallies may still be read (and written to a file),
// but it should not be run further.
class RunFailure : public std::runtime_error {
 public:
  RunFailure(const std::string &what, double time, std::vector<std::size_t> particles) :
      std::runtime_error(what), time_(time), particles_(std::move(particles))
  {}
  double time() const { return time_; }
  // The grains involved, most involved first.
  const std::vector<std::size_t> &particles() const { return particles_; }

 private:
  double time_;
  std::vector<std::size_t> particles_;
};

// Per-particle state. Positions are stored at the particle's local time
// t_local (a particle is advanced only when an event touches it).
struct ParticleState {
  double x, y, z, vx, vy, vz;
  double wx = 0.0, wy = 0.0, wz = 0.0;    // angular velocity (kept only when rough)
  double t_local = 0.0;
  // The TC model's clock: the last collision of any kind; -inf: never.
  double t_last_collision = -std::numeric_limits<double>::infinity();
  std::uint64_t collisions = 0;    // of every kind
};

// The collisions of one kind: between grains, or of grains with one
// boundary (docs/annulus_edmd.rst, "Per-boundary diagnostics").
struct ContactTally {
  std::uint64_t collisions = 0;
  // Collisions whose rebound the restitution law set: those the impact
  // statistics below are taken over.
  std::uint64_t impacts = 0;
  // Collisions whose rebound a boundary's speed floor set instead (the
  // separation speed that keeps a grain from sinking into a boundary by
  // round-off): a grain sliding along the concave outer wall in
  // ever-shorter chords, or lying on the base.
  std::uint64_t grazes = 0;
  std::uint64_t tc_elastic = 0;    // made elastic by the TC model (when e != 1)
  // Kinetic energy lost (negative when a restitution above 1 injects it),
  // the tangential losses of rough contacts included
  double dissipated = 0.0;
  // Rough contacts: the collisions given a tangential impulse, those of them
  // at the Coulomb limit (sliding), and the energy the tangential impulses took.
  std::uint64_t rough = 0, sliding = 0;
  double tangential_dissipated = 0.0;
  // Sums over the impacts of the normal kinetic energy before and after
  // (1/2 m_eff u^2, m_eff = m at a boundary, m / 2 between grains), and of
  // the excess of the rebound ratio u_after / u_before over the configured
  // restitution (kept as an excess so that a run without TC activity gives
  // the configured value to rounding).
  double impact_energy = 0.0, rebound_energy = 0.0, restitution_excess = 0.0;

  // The restitution the grains actually met: energy-weighted,
  // sqrt(rebound / impact energy), and collision-weighted, the mean rebound
  // ratio; `configured` when there was no impact.
  double energy_weighted_restitution(double configured) const;
  double collision_weighted_restitution(double configured) const;
  double tc_elastic_share() const;    // of the impacts (0 without)
  double graze_share() const;         // of the collisions (0 without)
  double sliding_share() const;       // of the rough collisions (0 without)
  ContactTally since(const ContactTally &start) const;
};

struct Tallies {
  std::uint64_t events = 0;    // every processed event, cell crossings included
  std::uint64_t cell_crossings = 0;
  ContactTally grain, base, inner, outer, lid;
  double work_base = 0.0;    // energy given to the grains by the base
  // Sum over grain collisions of r_ij . dp_j (= sigma times the impulse): the
  // collisional virial, p V = N T + grain_virial / (3 elapsed time).
  double grain_virial = 0.0;

  std::uint64_t collisions() const;    // of every kind
  std::uint64_t impacts() const;
  std::uint64_t tc_elastic() const;
  double dissipated() const;
  Tallies since(const Tallies &start) const;    // what happened after `start`
};

// The kinds of collision in a fixed order (log and field-file lines), with
// their names and configured restitutions.
struct ContactKind {
  const char *name;
  ContactTally Tallies::*tally;
  double EngineConfig::*restitution;
  Roughness EngineConfig::*roughness;
};
inline constexpr ContactKind kContactKinds[] = {
    {"grains", &Tallies::grain, &EngineConfig::e_grain, &EngineConfig::rough_grain},
    {"base", &Tallies::base, &EngineConfig::e_base, &EngineConfig::rough_base},
    {"inner", &Tallies::inner, &EngineConfig::e_inner, &EngineConfig::rough_inner},
    {"outer", &Tallies::outer, &EngineConfig::e_outer, &EngineConfig::rough_outer},
    {"lid", &Tallies::lid, &EngineConfig::e_lid, &EngineConfig::rough_lid}};

inline bool EngineConfig::rotation() const
{
  for (const ContactKind &k : kContactKinds)
    if ((this->*k.roughness).rough()) return true;
  return false;
}

// The kinds the configuration has (grains always; the base and the outer
// wall in the annulus, the inner wall with a radius > 0, the lid when finite)
// with their collisions in `t`, for the log and the field files.
std::vector<ContactSummary> contact_summaries(const Tallies &t, const EngineConfig &config);

// The whole state needed for a bitwise-identical continuation.
struct Snapshot {
  double time = 0.0;
  std::vector<ParticleState> particles;
  Tallies tallies;
  double max_overlap_seen = 0.0;    // in sigma, carried over by a restart
};

class Engine {
 public:
  // Throws std::invalid_argument with a message naming the particle (index)
  // when the configuration is invalid or a grain overlaps another grain, a
  // wall, the base or the lid, or lies outside the domain.
  // The initial positions and velocities are taken at t0 (their t_local is
  // ignored); a snapshot's particles keep their own local clocks.
  Engine(const EngineConfig &config, const std::vector<ParticleState> &initial, double t0 = 0.0);
  Engine(const EngineConfig &config, const Snapshot &snapshot);
  ~Engine();
  Engine(const Engine &) = delete;
  Engine &operator=(const Engine &) = delete;

  // Processes every event before t_end, then sets time() = t_end (particles
  // keep their local clocks). Returns false if max_events was reached first;
  // time() is then the time of the last processed event. Throws RunFailure
  // when a guard of EngineConfig trips: at the event for speeds and
  // overlaps, at the next stall check (every stall_events events) for a
  // stall; check() runs at every stall check too.
  bool run_until(double t_end, std::uint64_t max_events = UINT64_MAX);

  // Throws RunFailure naming the grain(s) when a position or velocity is not
  // finite, a grain lies beyond a boundary or overlaps another grain by more
  // than overlap_limit, or the energy balance is off by more than
  // kEnergyTolerance (energy_residual()).
  void check() const;
  // E(t) - E(start) - (W_base - sum of the dissipations since the start),
  // relative to the energies involved (|E(start)| + |E(t)| + |W| + sum |D|);
  // the start is the construction of this engine.
  double energy_residual() const;
  static constexpr double kEnergyTolerance = 1e-9;

  double time() const;
  const EngineConfig &config() const;
  const Tallies &tallies() const;
  std::size_t size() const;
  // Position and velocity of every particle at time() (no state change).
  // ParticleState::t_local of the result is time().
  std::vector<ParticleState> state_now() const;
  // The same for one particle (index < size()), without the others.
  ParticleState state_of(std::size_t i) const;
  Snapshot snapshot() const;

  double kinetic_energy() const;       // at time(), rotation included
  double rotational_energy() const;    // at time() (0 when smooth)
  double potential_energy() const;     // m g z summed, at time()
  // Largest overlap (in units of sigma) seen at any processed event.
  double max_overlap_seen() const;
  // TC default used when EngineConfig::tc < 0: in the annulus
  // 4.43e-5 sqrt(sigma / g), i.e. 1e-6 s for the 5 mm reference beads (the
  // measured choice, see default_tc in edmd_engine.cpp); 0 (off) in the
  // periodic box, which has no time scale of its own.
  static double default_tc(const EngineConfig &config);
  // About the memory (bytes) an engine takes for `grains` grains whose
  // centres reach up to highest_z (annulus; ignored in a periodic box): its
  // cell grid, which grows with the domain, and its per-grain tables. For
  // refusing a domain or a count that does not fit before building the
  // engine; the constructor itself refuses a grid of 2^31 cells or more (the
  // cells are numbered by int) with std::invalid_argument.
  static double memory_needed(const EngineConfig &config, std::size_t grains, double highest_z);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}    // namespace annulus::edmd

#endif
