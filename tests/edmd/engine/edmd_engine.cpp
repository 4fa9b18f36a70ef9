// Event-driven hard-sphere engine (see edmd_engine.h): the public interface.
//
// Design:
// - One calendar entry per particle (EventHeap), keyed by the earlier of its
//   best collision candidate and its next cell crossing. A pair candidate
//   stores the partner's collision count at prediction time; when the entry
//   comes up and the partner has collided since, the entry is stale and the
//   particle is re-predicted (lazy invalidation, not counted as an event).
// - Local clocks: a particle's stored state changes only when it collides.
//   Cell crossings change only its cell, so every prediction is a pure
//   function of the stored states, which is what makes a restart from a
//   Snapshot continue identically.
// - Cell lists with cells slightly wider than sigma. In the annulus, layer 0
//   is every height from which a grain can reach the base (open below) and
//   the top layer is open above; only grains in layer 0 predict base impacts,
//   only cells touching a wall predict wall impacts. After a collision a
//   grain is re-predicted against its 27 neighbouring cells, after a cell
//   crossing only against the 9 that just became neighbours.
// - The hot loop (pair predictions) is branch-free and, with SSE2, times two
//   candidates at once: which candidates meet is unpredictable, and branch
//   mispredictions cost more than the arithmetic.
#include "edmd_engine_impl.h"

namespace annulus::edmd {

// ------------------------------------------------------------ the tallies --

double ContactTally::energy_weighted_restitution(double configured) const
{
  if (!(impact_energy > 0.0)) return configured;
  return std::sqrt(rebound_energy / impact_energy);
}

double ContactTally::collision_weighted_restitution(double configured) const
{
  if (impacts == 0) return configured;
  return configured + restitution_excess / static_cast<double>(impacts);
}

double ContactTally::tc_elastic_share() const
{
  return impacts ? static_cast<double>(tc_elastic) / static_cast<double>(impacts) : 0.0;
}

double ContactTally::graze_share() const
{
  return collisions ? static_cast<double>(grazes) / static_cast<double>(collisions) : 0.0;
}

double ContactTally::sliding_share() const
{
  return rough ? static_cast<double>(sliding) / static_cast<double>(rough) : 0.0;
}

ContactTally ContactTally::since(const ContactTally &start) const
{
  ContactTally d;
  d.collisions = collisions - start.collisions;
  d.impacts = impacts - start.impacts;
  d.grazes = grazes - start.grazes;
  d.tc_elastic = tc_elastic - start.tc_elastic;
  d.dissipated = dissipated - start.dissipated;
  d.impact_energy = impact_energy - start.impact_energy;
  d.rebound_energy = rebound_energy - start.rebound_energy;
  d.restitution_excess = restitution_excess - start.restitution_excess;
  d.rough = rough - start.rough;
  d.sliding = sliding - start.sliding;
  d.tangential_dissipated = tangential_dissipated - start.tangential_dissipated;
  return d;
}

std::uint64_t Tallies::collisions() const
{
  std::uint64_t sum = 0;
  for (const ContactKind &k : kContactKinds) sum += (this->*k.tally).collisions;
  return sum;
}

std::uint64_t Tallies::impacts() const
{
  std::uint64_t sum = 0;
  for (const ContactKind &k : kContactKinds) sum += (this->*k.tally).impacts;
  return sum;
}

std::uint64_t Tallies::tc_elastic() const
{
  std::uint64_t sum = 0;
  for (const ContactKind &k : kContactKinds) sum += (this->*k.tally).tc_elastic;
  return sum;
}

double Tallies::dissipated() const
{
  double sum = 0.0;
  for (const ContactKind &k : kContactKinds) sum += (this->*k.tally).dissipated;
  return sum;
}

Tallies Tallies::since(const Tallies &start) const
{
  Tallies d;
  d.events = events - start.events;
  d.cell_crossings = cell_crossings - start.cell_crossings;
  for (const ContactKind &k : kContactKinds) d.*k.tally = (this->*k.tally).since(start.*k.tally);
  d.work_base = work_base - start.work_base;
  d.grain_virial = grain_virial - start.grain_virial;
  return d;
}

std::vector<ContactSummary> contact_summaries(const Tallies &t, const EngineConfig &config)
{
  const bool annulus = config.domain == Domain::Annulus;
  const bool present[] = {true, annulus, annulus && config.geometry.inner_radius() > 0.0, annulus,
                          annulus && std::isfinite(config.lid_height)};
  std::vector<ContactSummary> out;
  for (std::size_t i = 0; i < std::size(kContactKinds); ++i) {
    if (!present[i]) continue;
    const ContactKind &k = kContactKinds[i];
    const ContactTally &c = t.*k.tally;
    const double e = config.*k.restitution;
    out.push_back({k.name, e, c.collisions, c.tc_elastic_share(), c.graze_share(), c.dissipated,
                   c.energy_weighted_restitution(e), c.collision_weighted_restitution(e)});
  }
  return out;
}

// ------------------------------------------------------------------ Engine --

Engine::Engine(const EngineConfig &config, const std::vector<ParticleState> &initial, double t0) :
    impl_(std::make_unique<Impl>())
{
  require(std::isfinite(t0), "t0 must be finite");
  impl_->cfg = config;
  impl_->time = t0;
  impl_->load(initial, false);
}

Engine::Engine(const EngineConfig &config, const Snapshot &snapshot) :
    impl_(std::make_unique<Impl>())
{
  require(std::isfinite(snapshot.time), "snapshot time must be finite");
  impl_->cfg = config;
  impl_->time = snapshot.time;
  impl_->tallies = snapshot.tallies;
  impl_->max_overlap = snapshot.max_overlap_seen;
  impl_->load(snapshot.particles, true);
}

Engine::~Engine() = default;

double Engine::memory_needed(const EngineConfig &config, std::size_t grains, double highest_z)
{
  const GridShape shape = grid_shape(config, grains, highest_z);
  // A cell block of 8 ints (the block size doubles only if a cell
  // overflows), a flag per column and layer; per grain its prediction and
  // motion records, its heap node and slot, and the two state vectors that
  // loading makes.
  const double per_grain =
      sizeof(Grain) + sizeof(Motion) + 16.0 + sizeof(int) + 2.0 * sizeof(ParticleState);
  return shape.cells() * 8.0 * sizeof(int) + shape.n[0] * shape.n[1] + shape.n[2] +
         static_cast<double>(grains) * per_grain;
}

bool Engine::run_until(double t_end, std::uint64_t max_events)
{
  return impl_->run_until(t_end, max_events);
}

double Engine::time() const
{
  return impl_->time;
}
const EngineConfig &Engine::config() const
{
  return impl_->cfg;
}
const Tallies &Engine::tallies() const
{
  return impl_->tallies;
}
std::size_t Engine::size() const
{
  return impl_->grains.size();
}

std::vector<ParticleState> Engine::state_now() const
{
  std::vector<ParticleState> out(impl_->grains.size());
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = impl_->state_at(static_cast<int>(i), impl_->time);
  return out;
}

ParticleState Engine::state_of(std::size_t i) const
{
  return impl_->state_at(static_cast<int>(i), impl_->time);
}

Snapshot Engine::snapshot() const
{
  Snapshot s;
  s.time = impl_->time;
  s.tallies = impl_->tallies;
  s.max_overlap_seen = impl_->max_overlap;
  s.particles.resize(impl_->grains.size());
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    const Motion &p = impl_->motion[i];
    ParticleState &q = s.particles[i];
    q.x = p.x;
    q.y = p.y;
    q.z = p.z;
    q.vx = p.vx;
    q.vy = p.vy;
    q.vz = p.vz;
    q.t_local = p.t;
    q.t_last_collision = impl_->grains[i].t_last_collision;
    q.collisions = p.collisions;
    if (!impl_->spin.empty()) {
      const Spin &w = impl_->spin[i];
      q.wx = w.x;
      q.wy = w.y;
      q.wz = w.z;
    }
  }
  return s;
}

double Engine::kinetic_energy() const
{
  return impl_->kinetic();
}

double Engine::rotational_energy() const
{
  return impl_->rotational();
}

double Engine::potential_energy() const
{
  return impl_->potential();
}

void Engine::check() const
{
  impl_->check_state();
}

double Engine::energy_residual() const
{
  return impl_->energy_residual();
}

double Engine::max_overlap_seen() const
{
  return impl_->max_overlap;
}

// Luding & McNamara (1998): a collision is elastic when a partner collided
// less than t_c ago, which stops inelastic collapse. The default was chosen
// by measurement (docs/benchmarks.rst, "The engine at dissipative walls"):
// swept from 1e-4 to 1e-7 s against soft spheres, which need no TC model,
// the fields of the monolayer and of four layers stop moving toward the
// soft ones at 1e-6 s (1e-5 s leaves T_x 2% off in the monolayer at
// e_ow = 0.2, eta(z) 0.7% in four layers), and in driven beds the cost does
// not depend on t_c. So t_c = 1e-6 s for the reference 5 mm beads, scaled as
// sqrt(sigma/g) to be the same in any units: t_c = 4.43e-5 sqrt(sigma/g).
// A periodic box has no gravity and hence no intrinsic time scale: the
// default there is 0 (off); set tc explicitly.
double Engine::default_tc(const EngineConfig &config)
{
  if (config.domain == Domain::PeriodicBox || !(config.gravity > 0.0) || !(config.diameter > 0.0))
    return 0.0;
  return 4.43e-5 * std::sqrt(config.diameter / config.gravity);
}

}    // namespace annulus::edmd
