// The reference engine: the guards of a run, its energies and its failure messages
// (edmd_engine_impl.h).
#include "edmd_engine_impl.h"

namespace annulus::edmd {

// What is wrong with grain s at time() (a static string), or null: a
// position beyond a boundary by more than `tolerance` (absolute), or (at
// run time) a value that is not finite.
const char *Engine::Impl::domain_problem(const ParticleState &s, const Motion &m,
                                         double tolerance) const
{
  if (!std::isfinite(s.x + s.y + s.z + s.vx + s.vy + s.vz + s.wx + s.wy + s.wz))
    return "has a position, velocity or spin that is not finite";
  if (periodic) {
    // The stored positions (wrapped at every collision), not the
    // extrapolated ones, which state_at wraps.
    const double c[3] = {m.x, m.y, m.z};
    for (int k = 0; k < 3; ++k)
      if (!(c[k] >= 0.0 && c[k] < box[k])) return "lies outside the periodic box";
    return nullptr;
  }
  const double r = std::hypot(s.x, s.y);
  if (!(r <= outer_contact + tolerance)) return "overlaps or lies outside the outer wall";
  if (has_inner && !(r >= inner_contact - tolerance))
    return "overlaps or lies inside the inner wall";
  if (!(s.z - half_sigma >= base_height(time) - tolerance))
    return "overlaps or lies below the base";
  if (has_lid && !(s.z <= lid_contact + tolerance)) return "overlaps or lies above the lid";
  return nullptr;
}

// The first pair of grains closer than sigma (1 - relative), from their
// cells.
bool Engine::Impl::find_overlap(const std::vector<ParticleState> &now, double relative,
                                Overlap &found) const
{
  const double limit = sigma2 * (1.0 - relative) * (1.0 - relative);
  for (std::size_t i = 0; i < grains.size(); ++i) {
    const Grain &p = grains[i];
    bool hit = false;
    for_neighbour_cells(p, -1, 0, [&](int cell) {
      for (int k = 0; k < cell_size(cell) && !hit; ++k) {
        const int j = cell_begin(cell)[k];
        if (static_cast<std::size_t>(j) <= i) continue;
        double d[3] = {now[j].x - now[i].x, now[j].y - now[i].y, now[j].z - now[i].z};
        if (periodic)
          for (int a = 0; a < 3; ++a) d[a] = minimum_image(d[a], box[a], inv_box[a]);
        const double r2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
        if (r2 < limit) {
          found = {i, static_cast<std::size_t>(j), std::sqrt(r2)};
          hit = true;
        }
      }
    });
    if (hit) return true;
  }
  return false;
}

std::vector<ParticleState> Engine::Impl::states_now() const
{
  std::vector<ParticleState> now(grains.size());
  for (std::size_t i = 0; i < now.size(); ++i) now[i] = state_at(static_cast<int>(i), time);
  return now;
}

double Engine::Impl::kinetic() const
{
  double sum = 0.0;
  for (const Motion &p : motion) {
    const double vz = p.vz - gravity * (time - p.t);
    sum += p.vx * p.vx + p.vy * p.vy + vz * vz;
  }
  return 0.5 * mass * sum + rotational();
}

double Engine::Impl::rotational() const
{
  double sum = 0.0;
  for (const Spin &w : spin) sum += w.x * w.x + w.y * w.y + w.z * w.z;
  return 0.5 * inertia * mass * half_sigma * half_sigma * sum;
}

double Engine::Impl::potential() const
{
  if (gravity == 0.0) return 0.0;
  double sum = 0.0;
  for (const Motion &p : motion) {
    const double dt = time - p.t;
    sum += p.z + (p.vz - 0.5 * gravity * dt) * dt;
  }
  return mass * gravity * sum;
}

double Engine::Impl::energy_residual() const
{
  const double energy = kinetic() + potential();
  const Tallies change = tallies.since(start_tallies);
  const double work = change.work_base;
  double dissipated = 0.0, scale = std::fabs(start_energy) + std::fabs(energy) + std::fabs(work);
  for (const ContactKind &k : kContactKinds) {
    const double d = (change.*k.tally).dissipated;
    dissipated += d;
    scale += std::fabs(d);
  }
  const double residual = energy - start_energy - (work - dissipated);
  return scale > 0.0 ? residual / scale : residual;
}

std::string Engine::Impl::time_text() const
{
  std::ostringstream out;
  out << "t = " << time << " s";
  return out.str();
}

const char *Engine::Impl::boundary_name(Kind kind)
{
  switch (kind) {
  case Kind::Inner:
    return "the inner wall";
  case Kind::Outer:
    return "the outer wall";
  case Kind::Base:
    return "the base";
  case Kind::Lid:
    return "the lid";
  default:
    return "nothing";
  }
}

std::string Engine::Impl::partner_name(Kind kind, int partner) const
{
  if (kind == Kind::Pair && partner >= 0) return "particle " + std::to_string(partner);
  return boundary_name(kind);
}

// The boundaries whose restitution exceeds 1, e.g. "outer 1.5, base 1.2".
std::string Engine::Impl::heating_boundaries() const
{
  std::ostringstream out;
  const char *names[] = {"base", "inner", "outer", "lid"};
  const double e[] = {periodic ? 0.0 : cfg.e_base, has_inner ? cfg.e_inner : 0.0,
                      periodic ? 0.0 : cfg.e_outer, has_lid ? cfg.e_lid : 0.0};
  for (int k = 0; k < 4; ++k)
    if (e[k] > 1.0) out << (out.tellp() > 0 ? ", " : "") << names[k] << " " << e[k];
  return out.str();
}

// Records the first failure of an event; run_until throws it once the
// event is complete.
void Engine::Impl::flag(const std::string &what, std::vector<std::size_t> particles)
{
  if (failed) return;
  failed = true;
  failure = "edmd engine: " + what;
  failure_particles = std::move(particles);
  events_since_check = stall_events - 1;    // run_until checks at the end of the event
}

void Engine::Impl::throw_failure() const
{
  throw RunFailure(failure, time, failure_particles);
}

void Engine::Impl::overlap_failure(double relative, int a, int b, Kind with)
{
  std::ostringstream what;
  if (b >= 0) {
    what << "particles " << a << " and " << b << " overlap by " << relative << " sigma at "
         << time_text();
  } else {
    what << "particle " << a << " is " << relative << " sigma beyond " << boundary_name(with)
         << " at " << time_text() << " (a grain escaping the container)";
  }
  what << ", more than overlap_limit = " << overlap_limit
       << " sigma: the event times have lost their precision";
  flag(what.str(), b >= 0 ? std::vector<std::size_t>{std::size_t(a), std::size_t(b)}
                          : std::vector<std::size_t>{std::size_t(a)});
}

void Engine::Impl::motion_failure(int i, double t, Kind with, int partner, double speed)
{
  std::ostringstream what;
  what << "particle " << i << " after its collision with " << partner_name(with, partner)
       << " at t = " << t << " s ";
  if (!std::isfinite(speed) || !std::isfinite(motion[i].x + motion[i].y + motion[i].z)) {
    what << "has a position or velocity that is not finite";
  } else {
    what << "moves at speed " << speed << ", faster than the speed limit " << speed_limit;
    if (!(cfg.speed_limit > 0.0))
      what << " (10^4 times the speed scale " << speed_scale
           << (speed_scale_of_state ? ", the initial rms speed)"
                                    : ", the larger of sqrt(g sigma) and the drive's peak speed)");
  }
  const std::string heating = heating_boundaries();
  if (!heating.empty())
    what << ": runaway heating by the restitutions above 1 (" << heating
         << "), which inject energy faster than the grains dissipate it";
  flag(what.str(), partner >= 0 ? std::vector<std::size_t>{std::size_t(i), std::size_t(partner)}
                                : std::vector<std::size_t>{std::size_t(i)});
}

// The calendar's next time is not a number (possible only without a speed
// limit): reported instead of ending the run.
void Engine::Impl::calendar_failure()
{
  prediction_failure(heap.top());
  throw_failure();
}

void Engine::Impl::prediction_failure(int i)
{
  std::ostringstream what;
  what << "particle " << i << " at " << time_text()
       << ": its next event time is not a number (position and velocity (" << motion[i].x << ", "
       << motion[i].y << ", " << motion[i].z << "), (" << motion[i].vx << ", " << motion[i].vy
       << ", " << motion[i].vz << "))";
  flag(what.str(), {std::size_t(i)});
}

void Engine::Impl::take_checkpoint()
{
  check_time = time;
  check_tallies = tallies;
  events_since_check = 0;
  check_collisions.resize(motion.size());
  for (std::size_t i = 0; i < motion.size(); ++i) check_collisions[i] = motion[i].collisions;
}

// Every stall_events events: the clock must have moved on by stall_time,
// and the state must pass check().
void Engine::Impl::check_progress()
{
  if (failed) throw_failure();
  const double advanced = time - check_time;
  if (stall_time > 0.0 && !(advanced >= stall_time)) stall_failure(advanced);
  check_state();
  take_checkpoint();
}

void Engine::Impl::stall_failure(double advanced) const
{
  // The grains that collided most since the last check, most first.
  std::vector<std::size_t> order(motion.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  auto count = [&](std::size_t i) { return motion[i].collisions - check_collisions[i]; };
  const std::size_t shown = std::min<std::size_t>(5, order.size());
  std::partial_sort(order.begin(), order.begin() + shown, order.end(),
                    [&](std::size_t a, std::size_t b) {
                      return count(a) > count(b) || (count(a) == count(b) && a < b);
                    });
  // Only those that collided at least a hundredth as often as the first.
  std::size_t kept = 0;
  while (kept < shown && count(order[kept]) > 0 && 100 * count(order[kept]) >= count(order[0]))
    ++kept;
  order.resize(kept);
  const Tallies change = tallies.since(check_tallies);
  std::ostringstream what;
  what << "the clock has stalled at " << time_text() << ": the last " << events_since_check
       << " events advanced it by " << advanced << " s, less than stall_time = " << stall_time
       << " s; collisions since t = " << check_time << " s: " << change.grain.collisions
       << " grain-grain, " << change.base.collisions << " base, " << change.inner.collisions
       << " inner wall, " << change.outer.collisions << " outer wall, " << change.lid.collisions
       << " lid; the grains colliding most:";
  for (std::size_t k = 0; k < order.size(); ++k) {
    const std::size_t i = order[k];
    const Grain &g = grains[i];
    what << (k ? ", " : " ") << "particle " << i << " (" << count(i) << " collisions, next with "
         << partner_name(g.kind, g.partner) << ")";
  }
  const std::string heating = heating_boundaries();
  if (tc == 0.0)
    what << "; inelastic collapse: the TC model is off (tc = 0), give tc a positive value (its "
            "default) to make collisions in quick succession elastic";
  else if (!heating.empty())
    what << "; restitutions above 1 (" << heating << ") may be heating the grains without bound";
  else
    what << "; the collisions come faster than the TC model (tc = " << tc
         << " s) resolves: a jammed or overdriven bed";
  throw RunFailure("edmd engine: " + what.str(), time, order);
}

void Engine::Impl::check_state() const
{
  const std::vector<ParticleState> now = states_now();
  const double tolerance = overlap_limit * sigma;
  for (std::size_t i = 0; i < now.size(); ++i) {
    if (const char *problem = domain_problem(now[i], motion[i], tolerance)) {
      std::ostringstream what;
      what << "particle " << i << " at " << time_text() << " at (" << now[i].x << ", " << now[i].y
           << ", " << now[i].z << ") " << problem << " (tolerance " << overlap_limit << " sigma)";
      throw RunFailure("edmd engine: " + what.str(), time, {i});
    }
  }
  Overlap o{};
  if (find_overlap(now, overlap_limit, o)) {
    std::ostringstream what;
    what << "particles " << o.i << " and " << o.j << " overlap at " << time_text() << " (distance "
         << o.distance << ", diameter " << sigma << ", more than overlap_limit = " << overlap_limit
         << " sigma)";
    throw RunFailure("edmd engine: " + what.str(), time, {o.i, o.j});
  }
  const double residual = energy_residual();
  if (!(std::fabs(residual) <= Engine::kEnergyTolerance)) {
    std::ostringstream what;
    what << "the energy balance does not close at " << time_text()
         << ": E - E(start) - (W_base - "
            "dissipation) is "
         << residual << " of the energies involved (tolerance " << Engine::kEnergyTolerance
         << "; kinetic energy " << kinetic() << " J)";
    throw RunFailure("edmd engine: " + what.str(), time, {});
  }
}

}    // namespace annulus::edmd
