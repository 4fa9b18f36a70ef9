// The reference engine: wall, lid and base impacts (edmd_engine_impl.h).
#include "edmd_engine_impl.h"

namespace annulus::edmd {

double Engine::Impl::inner_time(const Motion &p, double now) const
{
  const double bb = p.x * p.vx + p.y * p.vy;
  if (bb >= 0.0) return kInf;
  const double cc = p.x * p.x + p.y * p.y - inner_contact * inner_contact;
  if (cc <= 0.0) return std::max(p.t, now);
  const double aa = p.vx * p.vx + p.vy * p.vy;
  const double disc = bb * bb - aa * cc;
  if (disc < 0.0) return kInf;
  return std::max(p.t + cc / (std::sqrt(disc) - bb), now);
}

double Engine::Impl::outer_time(const Motion &p, double now) const
{
  const double aa = p.vx * p.vx + p.vy * p.vy;
  if (aa == 0.0) return kInf;
  const double bb = p.x * p.vx + p.y * p.vy;
  const double cc = p.x * p.x + p.y * p.y - outer_contact * outer_contact;
  const double disc = bb * bb - aa * cc;
  // Touching or (round-off) outside, and leaving or never coming back in.
  if (cc >= 0.0 && (bb > 0.0 || disc < 0.0)) return std::max(p.t, now);
  if (disc < 0.0) return kInf;
  const double root = std::sqrt(disc);
  const double tau = bb >= 0.0 ? -cc / (bb + root) : (root - bb) / aa;    // the larger root
  return std::max(p.t + tau, now);
}

double Engine::Impl::lid_time(const Motion &p, double now) const
{
  if (p.vz <= 0.0) return kInf;    // gravity can only turn it down
  const double cc = lid_contact - p.z;
  if (cc <= 0.0) return std::max(p.t, now);
  const double disc = p.vz * p.vz - 2.0 * gravity * cc;
  if (disc < 0.0) return kInf;
  return std::max(p.t + 2.0 * cc / (p.vz + std::sqrt(disc)), now);
}

// First time in [lo, hi] at which f(tau) = c0 + c1 tau - g tau^2 / 2
// (tau = t - t0, the gap to a linear base piece) is <= 0 and decreasing;
// infinite if none.
double Engine::Impl::piece_contact(double c0, double c1, double t0, double lo, double hi) const
{
  double t;
  if (gravity > 0.0) {
    const double disc = c1 * c1 + 2.0 * gravity * c0;
    if (disc < 0.0) {
      // Below the base line throughout (round-off): collide once approaching.
      t = std::max(lo, t0 + c1 / gravity);
    } else {
      const double root = std::sqrt(disc);
      const double tau = c1 >= 0.0 ? (c1 + root) / gravity : 2.0 * c0 / (root - c1);
      t = std::max(t0 + tau, lo);    // past the descending root: below and approaching
    }
  } else {
    if (c1 >= 0.0) return kInf;
    t = std::max(t0 + c0 / (-c1), lo);
  }
  return t <= hi ? t : kInf;
}

double Engine::Impl::base_time(const Motion &p, double now, double &speed) const
{
  const BaseDrive &d = cfg.drive;
  const double t_start = std::max(p.t, now);
  if (base_shape == BaseShape::Static) {
    const double t = piece_contact(p.z - half_sigma - d.mean_height(), p.vz, p.t, t_start, kInf);
    speed = cfg.flat_base && t < kInf ? d.velocity(t) : 0.0;
    return t;
  }
  if (base_shape == BaseShape::Sine) return sine_base_time(p, t_start, speed);
  // The sawtooth's and the ramp's linear pieces run between the drive's
  // turning points.
  double k = d.last_turning_point(t_start);
  // A grain in layer 0 lands within its flight; the bound only guards
  // against a grain that never comes down (no gravity, moving away).
  for (int searched = 0; searched < 1000000; ++searched, k += 1.0) {
    const double ta = d.turning_point(k), tb = d.turning_point(k + 1.0);
    const double mid = 0.5 * (ta + tb);
    const double z_mid = d.position(mid), v = d.velocity(mid);
    const double c0 = p.z - half_sigma - (z_mid + v * (p.t - mid));
    const double t = piece_contact(c0, p.vz - v, p.t, std::max(t_start, ta), tb);
    if (t < kInf) {
      speed = v;
      return t;
    }
  }
  return kInf;
}

// Sine base: gap g(t) = grain bottom - base, with |g''| <= K. From a point
// with g >= 0 the lower bound g + g' s - K s^2 / 2 stays positive for
// s < (g' + sqrt(g'^2 + 2 K g)) / K, so a step of that size never skips a
// root (near a simple root it is a Newton step from the safe side). Steps
// are at least ds_min = sqrt(8 tol / K): a dip below zero between two
// points with g >= 0 that far apart is at most K ds_min^2 / 8 = tol deep,
// so at worst a graze of depth tol = kGrazeTolerance sigma is missed. The
// first sign change is then bisected to adjacent doubles.
double Engine::Impl::sine_base_time(const Motion &p, double t_start, double &speed) const
{
  const BaseDrive &d = cfg.drive;
  const double k_bound = base_curvature_bound;
  auto gap = [&](double t) {
    const double tau = t - p.t;
    return p.z - half_sigma + (p.vz - 0.5 * gravity * tau) * tau - d.position(t);
  };
  auto gap_rate = [&](double t) { return p.vz - gravity * (t - p.t) - d.velocity(t); };
  const double ds_min = std::sqrt(8.0 * kGrazeTolerance * sigma / k_bound);
  const double t_give_up = t_start + 1e4 * d.period();
  double t = t_start, g = gap(t);
  for (long step = 0; step < 100000000L; ++step) {
    const double rate = gap_rate(t);
    if (g <= 0.0) {
      // Touching or (round-off) inside the base: a contact once approaching;
      // while receding the gap can only grow for rate / K, so step that far
      // (at least to the next double) until it opens or turns back: the
      // contact is then never deeper than here.
      if (rate < 0.0) {
        speed = d.velocity(t);
        return t;
      }
      t = std::max(t + rate / k_bound, std::nextafter(t, kInf));
      if (t > t_give_up) return kInf;
      g = gap(t);
      continue;
    }
    const double safe = (rate + std::sqrt(rate * rate + 2.0 * k_bound * g)) / k_bound;
    const double t_next = t + std::max(safe, ds_min);
    if (t_next > t_give_up) return kInf;
    const double g_next = gap(t_next);
    if (g_next <= 0.0) {
      double a = t, b = t_next;
      for (;;) {    // bisect to adjacent doubles; b keeps g <= 0
        const double m = a + 0.5 * (b - a);
        if (m <= a || m >= b) break;
        if (gap(m) > 0.0)
          a = m;
        else
          b = m;
      }
      speed = d.velocity(b);
      return b;
    }
    t = t_next;
    g = g_next;
  }
  return kInf;
}

// Reflects the velocity component along the unit normal (nx, ny, nz)
// pointing from the boundary into the domain, in the frame of a boundary
// moving at boundary_speed along that normal, leaving the grain separating
// at least at floor_speed, with the boundary's restitution e or, when the
// TC model makes the collision elastic, 1, then gives a rough contact its
// tangential impulse; records it in `tally`. Returns the energy the normal
// impulse dissipated (the base's work needs it apart).
double Engine::Impl::reflect(int i, double nx, double ny, double nz, double boundary_speed,
                             double e, bool elastic, double floor_speed, const Roughness &roughness,
                             ContactTally &tally)
{
  Motion &p = motion[i];
  const double u = p.vx * nx + p.vy * ny + p.vz * nz - boundary_speed;    // < 0: approaching
  double u_after = -(elastic ? 1.0 : e) * u;
  const bool grazing = u_after < floor_speed;
  if (grazing) u_after = floor_speed;
  const double dv = u_after - u;
  p.vx += dv * nx;
  p.vy += dv * ny;
  p.vz += dv * nz;
  const double lost = 0.5 * mass * (u * u - u_after * u_after);
  ++tally.collisions;
  if (grazing) {
    ++tally.grazes;
  } else {
    if (elastic && e != 1.0) ++tally.tc_elastic;
    record_impact(tally, mass, -u, u_after, e);
  }
  tally.dissipated += lost;
  if (!spin.empty() && !elastic && roughness.rough()) {
    const double n[3] = {nx, ny, nz};
    tally.dissipated += rough_impulse(i, -1, n, dv, roughness, tally);
  }
  return lost;
}

double Engine::Impl::rough_impulse(int i, int j, const double n[3], double normal_impulse,
                                   const Roughness &roughness, ContactTally &tally)
{
  // Contact-point velocity of grain i relative to its partner: v - h w x n
  // at a boundary (contact at -h n), v_i - v_j + h (w_i + w_j) x n between
  // grains (contact at +h n from i). The normal velocity of a boundary has
  // no tangential part.
  Motion &a = motion[i];
  Spin &wa = spin[i];
  const bool pair = j >= 0;    // (indexed as j >= 0 below, which cppcheck follows)
  double w[3] = {wa.x, wa.y, wa.z}, g[3] = {a.vx, a.vy, a.vz};
  if (j >= 0) {
    const Motion &b = motion[j];
    const Spin &wb = spin[j];
    w[0] = -(w[0] + wb.x);
    w[1] = -(w[1] + wb.y);
    w[2] = -(w[2] + wb.z);
    g[0] -= b.vx;
    g[1] -= b.vy;
    g[2] -= b.vz;
  }
  g[0] -= half_sigma * (w[1] * n[2] - w[2] * n[1]);
  g[1] -= half_sigma * (w[2] * n[0] - w[0] * n[2]);
  g[2] -= half_sigma * (w[0] * n[1] - w[1] * n[0]);
  const double gn = g[0] * n[0] + g[1] * n[1] + g[2] * n[2];
  const double gt[3] = {g[0] - gn * n[0], g[1] - gn * n[1], g[2] - gn * n[2]};
  const double speed = std::sqrt(gt[0] * gt[0] + gt[1] * gt[1] + gt[2] * gt[2]);
  ++tally.rough;
  if (!(speed > 0.0)) return 0.0;
  // The tangential impulse per unit mass on i is -(1 + beta) s g_t, with
  // s = q / (1 + q) at a boundary and half of it between grains; Coulomb
  // bounds it by mu times the normal one.
  const double share = pair ? 0.5 * tangential_share : tangential_share;
  const double coulomb = -1.0 + roughness.friction * normal_impulse / (share * speed);
  double beta = roughness.tangential_restitution;
  if (coulomb < beta) {
    beta = coulomb;
    ++tally.sliding;
  }
  const double k = (1.0 + beta) * share;
  const double p[3] = {-k * gt[0], -k * gt[1], -k * gt[2]};
  // Spin change: (+-h n) x (m p) / I = +-(n x p) / (q h), the same for both
  // grains of a pair (their contact points sit at +h n and -h n, with
  // opposite impulses).
  const double turn = (pair ? 1.0 : -1.0) / (inertia * half_sigma);
  const double dw[3] = {turn * (n[1] * p[2] - n[2] * p[1]), turn * (n[2] * p[0] - n[0] * p[2]),
                        turn * (n[0] * p[1] - n[1] * p[0])};
  a.vx += p[0];
  a.vy += p[1];
  a.vz += p[2];
  wa.x += dw[0];
  wa.y += dw[1];
  wa.z += dw[2];
  if (j >= 0) {
    Motion &b = motion[j];
    Spin &wb = spin[j];
    b.vx -= p[0];
    b.vy -= p[1];
    b.vz -= p[2];
    wb.x += dw[0];
    wb.y += dw[1];
    wb.z += dw[2];
  }
  const double lost = 0.5 * mass * share * (1.0 - beta * beta) * speed * speed;
  tally.tangential_dissipated += lost;
  return lost;
}

void Engine::Impl::record_impact(ContactTally &tally, double effective_mass, double speed_before,
                                 double speed_after, double configured)
{
  ++tally.impacts;
  tally.impact_energy += 0.5 * effective_mass * speed_before * speed_before;
  tally.rebound_energy += 0.5 * effective_mass * speed_after * speed_after;
  tally.restitution_excess += speed_after / speed_before - configured;
}

void Engine::Impl::collide_boundary(int i, double t)
{
  const Grain &g = grains[i];
  Motion &p = motion[i];
  advance(p, t);
  const bool elastic = tc_elastic(g, t);
  switch (g.kind) {
  case Kind::Inner:
  case Kind::Outer: {
    const double r = std::hypot(p.x, p.y);
    const double sign = g.kind == Kind::Inner ? 1.0 : -1.0;    // normal into the annulus
    const double nx = r > 0.0 ? sign * p.x / r : 1.0, ny = r > 0.0 ? sign * p.y / r : 0.0;
    // A floor on the normal speed after the impact, as a share of the
    // tangential one. At the outer wall it makes a grain sliding along it
    // leave on chords of a least angle (kSlidingSagitta). At the inner
    // wall, which a tangent leaves, it only brings back a grain left on the
    // wall by round-off (up to ~1e-16 R outside): 1e-7 (1e-14 of the
    // energy) does that, even for e = 0.
    const bool inner = g.kind == Kind::Inner;
    const double normal = p.vx * nx + p.vy * ny;
    const double tangential = std::sqrt(std::max(p.vx * p.vx + p.vy * p.vy - normal * normal, 0.0));
    const double floor_speed =
        std::max(min_separation_speed, (inner ? 1e-7 : outer_slide_sine) * tangential);
    note_overlap(inner ? inner_contact - r : r - outer_contact, i, -1, g.kind);
    ContactTally &tally = inner ? tallies.inner : tallies.outer;
    const double e = inner ? cfg.e_inner : cfg.e_outer;
    reflect(i, nx, ny, 0.0, 0.0, e, elastic, floor_speed, inner ? cfg.rough_inner : cfg.rough_outer,
            tally);
    break;
  }
  case Kind::Lid:
    note_overlap(p.z - lid_contact, i, -1, Kind::Lid);
    reflect(i, 0.0, 0.0, -1.0, 0.0, cfg.e_lid, elastic, min_separation_speed, cfg.rough_lid,
            tallies.lid);
    break;
  case Kind::Base: {
    const double depth = base_height(t) + half_sigma - p.z;
    note_overlap(depth, i, -1, Kind::Base);
    // A grain left inside the base by round-off must get out before the
    // base (or gravity) catches it again: twice the escape speed from that
    // depth against the largest relative acceleration.
    const double escape = 2.0 * std::sqrt(2.0 * base_acceleration_bound * std::max(depth, 0.0));
    const double ke_before = 0.5 * mass * p.vz * p.vz;
    // The base moves along its normal: only the normal impulse works (a
    // tangential one changes no vertical speed).
    const double lost =
        reflect(i, 0.0, 0.0, 1.0, g.base_speed, cfg.e_base, elastic,
                std::max(min_separation_speed, escape), cfg.rough_base, tallies.base);
    tallies.work_base += 0.5 * mass * p.vz * p.vz - ke_before + lost;
    break;
  }
  default:
    break;
  }
  after_collision(i, t, g.kind, -1);
  predict_collisions(i, t);
  schedule(i);
}

}    // namespace annulus::edmd
