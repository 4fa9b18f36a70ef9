// The reference engine: configuration, derived constants and start-up (edmd_engine_impl.h).
#include "edmd_engine_impl.h"

namespace annulus::edmd {

void Engine::Impl::validate_config()
{
  const EngineConfig &c = cfg;
  require(std::isfinite(c.diameter) && c.diameter > 0.0, "diameter must be positive");
  require(std::isfinite(c.mass) && c.mass > 0.0, "mass must be positive");
  require(std::isfinite(c.gravity) && c.gravity >= 0.0, "gravity must be >= 0");
  const double e[] = {c.e_grain, c.e_base, c.e_inner, c.e_outer, c.e_lid};
  const char *names[] = {"e_grain", "e_base", "e_inner", "e_outer", "e_lid"};
  for (int k = 0; k < 5; ++k) {
    std::ostringstream what;
    what << names[k] << " = " << e[k] << " must be finite and >= 0";
    require(std::isfinite(e[k]) && e[k] >= 0.0, what.str());
  }
  for (const ContactKind &k : kContactKinds) {
    const Roughness &r = c.*k.roughness;
    std::ostringstream what;
    what << k.name << " friction = " << r.friction << " must be finite and >= 0";
    require(std::isfinite(r.friction) && r.friction >= 0.0, what.str());
    std::ostringstream beta;
    beta << k.name << " tangential restitution = " << r.tangential_restitution
         << " must lie in [-1, 1]";
    require(r.tangential_restitution >= -1.0 && r.tangential_restitution <= 1.0, beta.str());
  }
  if (c.rotation()) {
    std::ostringstream what;
    what << "rough contacts need the grains' moment of inertia: inertia = " << c.inertia
         << " must be finite and > 0 (I = inertia m (sigma/2)^2, 0.4 for a solid sphere)";
    require(std::isfinite(c.inertia) && c.inertia > 0.0, what.str());
  }
  require(!std::isnan(c.tc), "tc is NaN");
  require(!std::isnan(c.stall_time), "stall_time is NaN");
  require(!std::isnan(c.speed_limit) && c.speed_limit != 0.0, "speed_limit must not be 0 or NaN");
  require(c.overlap_limit > 0.0, "overlap_limit must be > 0");
  if (c.domain == Domain::PeriodicBox) {
    require(c.gravity == 0.0, "gravity must be 0 in a periodic box");
    for (int k = 0; k < 3; ++k) {
      std::ostringstream what;
      what << "box[" << k << "] = " << c.box[k] << " must be at least 3 diameters";
      require(std::isfinite(c.box[k]) && c.box[k] >= 3.0 * c.diameter * (1.0 + kCellMargin),
              what.str());
    }
  } else {
    const AnnulusGeometry &g = c.geometry;
    require(std::isfinite(g.inner_radius()) && g.inner_radius() >= 0.0,
            "inner_radius must be >= 0");
    std::ostringstream axis;
    axis << "the walls' axis must be the z axis, got (x0, y0) = (" << g.x0() << ", " << g.y0()
         << "): move the grains and the walls together";
    require(g.x0() == 0.0 && g.y0() == 0.0, axis.str());
    std::ostringstream what;
    what << "outer_radius = " << g.outer_radius()
         << " must exceed inner_radius + diameter = " << g.inner_radius() + c.diameter;
    require(std::isfinite(g.outer_radius()) && g.outer_radius() > g.inner_radius() + c.diameter,
            what.str());
    const BaseDrive &d = c.drive;
    require(std::isfinite(d.amplitude()) && std::isfinite(d.mean_height()) &&
                std::isfinite(d.phase()),
            "drive amplitude, phase and mean height must be finite");
    require(d.amplitude() == 0.0 || (std::isfinite(d.frequency()) && d.frequency() > 0.0),
            "drive frequency must be positive");
    require(!(c.lid_height <= d.top() + c.diameter),
            "lid_height must be more than one diameter above the highest base position");
    require(!std::isnan(c.lid_height), "lid_height is NaN");
  }
}

void Engine::Impl::derive_constants()
{
  periodic = cfg.domain == Domain::PeriodicBox;
  sigma = cfg.diameter;
  sigma2 = sigma * sigma;
  half_sigma = 0.5 * sigma;
  mass = cfg.mass;
  gravity = periodic ? 0.0 : cfg.gravity;
  tc = cfg.tc < 0.0 ? Engine::default_tc(cfg) : cfg.tc;
  inertia = cfg.inertia;
  tangential_share = inertia / (1.0 + inertia);
  if (periodic) {
    for (int k = 0; k < 3; ++k) {
      box[k] = cfg.box[k];
      inv_box[k] = 1.0 / box[k];
    }
    return;
  }
  has_inner = cfg.geometry.has_inner();
  inner_contact = cfg.geometry.inner_radius() + half_sigma;
  outer_contact = cfg.geometry.outer_radius() - half_sigma;
  // A grain sliding along the concave outer wall (docs/annulus_edmd.rst,
  // "Grains sliding along the outer wall"): it leaves each impact at least
  // at this angle to the wall, so its chords stay within
  // kSlidingSagitta sigma of the wall and number v_t / (2 R alpha) per second.
  outer_slide_sine = std::sqrt(2.0 * kSlidingSagitta * sigma / outer_contact);
  has_lid = std::isfinite(cfg.lid_height);
  lid_contact = cfg.lid_height - half_sigma;
  const BaseDrive &d = cfg.drive;
  if (cfg.flat_base || d.amplitude() == 0.0) {
    base_shape = BaseShape::Static;
  } else if (d.shape() == DriveShape::Sine) {
    base_shape = BaseShape::Sine;
    const double omega = kTwoPi * d.frequency();
    // |g''| <= gravity + A omega^2; a little slack covers the round-off of
    // the evaluated function.
    base_curvature_bound = (gravity + std::fabs(d.amplitude()) * omega * omega) * (1.0 + 1e-6);
  } else {
    base_shape = BaseShape::Pieces;    // between the drive's turning points
  }
  // Safety net only (never reached in a regular run): a base or wall impact
  // leaves the grain separating at least this fast, so a degenerate contact
  // cannot repeat at the same instant.
  const double speed_scale = std::max(std::sqrt(gravity * sigma), d.peak_speed());
  min_separation_speed = 1e-12 * speed_scale;
  base_acceleration_bound = base_shape == BaseShape::Sine ? base_curvature_bound : gravity;
}

// The speed scale and the guards' limits; in a periodic box (or a static
// annulus without gravity) the scale is the rms speed of the initial state.
void Engine::Impl::derive_guards()
{
  speed_scale = 0.0;
  if (!periodic) speed_scale = std::max(std::sqrt(gravity * sigma), cfg.drive.peak_speed());
  speed_scale_of_state = !(speed_scale > 0.0);
  if (speed_scale_of_state) {
    double sum = 0.0;
    for (const Motion &m : motion) sum += m.vx * m.vx + m.vy * m.vy + m.vz * m.vz;
    speed_scale = std::sqrt(sum / motion.size());
  }
  const bool scaled = std::isfinite(speed_scale) && speed_scale > 0.0;
  stall_time = cfg.stall_time >= 0.0 ? cfg.stall_time : scaled ? 1e-3 * sigma / speed_scale : 0.0;
  speed_limit = cfg.speed_limit > 0.0 ? cfg.speed_limit : scaled ? 1e4 * speed_scale : kInf;
  speed_limit2 = speed_limit * speed_limit;
  overlap_limit = cfg.overlap_limit;
  stall_events =
      cfg.stall_events ? cfg.stall_events : std::max<std::uint64_t>(1000000, 100 * motion.size());
}

ParticleState Engine::Impl::state_at(int i, double t) const
{
  Motion q = motion[i];
  advance(q, t);
  ParticleState s;
  s.x = q.x;
  s.y = q.y;
  s.z = q.z;
  if (periodic) {
    s.x = wrap_coordinate(s.x, box[0]);
    s.y = wrap_coordinate(s.y, box[1]);
    s.z = wrap_coordinate(s.z, box[2]);
  }
  s.vx = q.vx;
  s.vy = q.vy;
  s.vz = q.vz;
  s.t_local = t;
  s.t_last_collision = grains[i].t_last_collision;
  s.collisions = q.collisions;
  if (!spin.empty()) {
    s.wx = spin[i].x;
    s.wy = spin[i].y;
    s.wz = spin[i].z;
  }
  return s;
}

void Engine::Impl::load(const std::vector<ParticleState> &states, bool keep_clocks)
{
  validate_config();
  derive_constants();
  // A start where the drive's clock no longer resolves its period (a time
  // far from the drive's time origin, e.g. of a corrupt snapshot).
  if (!periodic && (cfg.flat_base || cfg.drive.amplitude() != 0.0)) {
    const std::string problem = cfg.drive.clock_problem(time);
    require(problem.empty(), problem);
  }
  require(!states.empty(), "no particles");
  require(states.size() < static_cast<std::size_t>(std::numeric_limits<int>::max()),
          "too many particles");
  grains.resize(states.size());
  motion.resize(states.size());
  const bool rotation = cfg.rotation();
  spin.assign(rotation ? states.size() : 0, Spin{0.0, 0.0, 0.0});
  for (std::size_t i = 0; i < states.size(); ++i) {
    const ParticleState &s = states[i];
    Grain &p = grains[i];
    Motion &m = motion[i];
    const double values[] = {s.x, s.y, s.z, s.vx, s.vy, s.vz, s.wx, s.wy, s.wz};
    for (double v : values)
      if (!std::isfinite(v)) fail(particle_message(i, "non-finite position, velocity or spin"));
    // Between smooth contacts a spin never changes and couples to nothing:
    // it is not followed (state_now gives 0).
    if (rotation) spin[i] = Spin{s.wx, s.wy, s.wz};
    m.x = s.x;
    m.y = s.y;
    m.z = s.z;
    m.vx = s.vx;
    m.vy = s.vy;
    m.vz = s.vz;
    m.t = keep_clocks ? s.t_local : time;
    if (!(std::isfinite(m.t) && m.t <= time))
      fail(particle_message(i, "local clock after the snapshot time"));
    m.collisions = s.collisions;
    p.t_last_collision = s.t_last_collision;
    p.coll_time = kInf;
    p.kind = Kind::None;
    p.partner = -1;
    p.partner_collisions = 0;
    p.base_speed = 0.0;
  }
  std::vector<ParticleState> now(states.size());
  for (std::size_t i = 0; i < states.size(); ++i) now[i] = state_at(static_cast<int>(i), time);
  check_domain(now);
  build_grid(now);
  build_neighbour_tables();
  for (std::size_t i = 0; i < grains.size(); ++i) {
    assign_cell_from_state(static_cast<int>(i));
    replay_crossings(static_cast<int>(i));
    link(static_cast<int>(i));
  }
  check_overlaps(now);
  derive_guards();
  heap.reset(static_cast<int>(grains.size()));
  for (std::size_t i = 0; i < grains.size(); ++i) {
    predict_collisions(static_cast<int>(i), time);
    schedule(static_cast<int>(i));
  }
  start_energy = kinetic() + potential();
  start_tallies = tallies;
  take_checkpoint();
}

// Throws naming grain i, its position and the problem.
[[noreturn]] void Engine::Impl::reject(std::size_t i, double x, double y, double z,
                                       const char *problem)
{
  std::ostringstream what;
  what << "at (" << x << ", " << y << ", " << z << ") " << problem;
  fail(particle_message(i, what.str()));
}

void Engine::Impl::check_domain(const std::vector<ParticleState> &now) const
{
  for (std::size_t i = 0; i < now.size(); ++i) {
    const ParticleState &s = now[i];
    if (const char *problem = domain_problem(s, motion[i], kInputTolerance * sigma))
      reject(i, s.x, s.y, s.z, problem);
  }
}

void Engine::Impl::check_overlaps(const std::vector<ParticleState> &now) const
{
  Overlap o{};
  if (find_overlap(now, kInputTolerance, o)) {
    std::ostringstream what;
    what << "overlaps particle " << o.j << " (distance " << o.distance << ", diameter " << sigma
         << ")";
    fail(particle_message(o.i, what.str()));
  }
}

}    // namespace annulus::edmd
