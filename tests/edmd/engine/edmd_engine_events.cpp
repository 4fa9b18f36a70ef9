// The reference engine: collision predictions and event processing, the hot loop
// (edmd_engine_impl.h).
#include "edmd_engine_impl.h"

namespace annulus::edmd {

// Cell of a grain from its stored position, then its next crossing.
void Engine::Impl::assign_cell_from_state(int i)
{
  Grain &p = grains[i];
  const Motion &m = motion[i];
  p.ix = coordinate_index(0, m.x);
  p.iy = coordinate_index(1, m.y);
  p.iz = coordinate_index(2, m.z);
  p.last_axis = -1;
  p.last_dir = 0;
  update_cell_index(p);
  predict_crossing(i, m.t);
}

// Next cell crossing of a grain in its current cell, not before now.
void Engine::Impl::predict_crossing(int i, double now)
{
  Grain &g = grains[i];
  const Motion &p = motion[i];
  double best = kInf;
  int axis = -1, dir = 0;
  const double pos[3] = {p.x, p.y, p.z}, vel[3] = {p.vx, p.vy, p.vz};
  const int idx[3] = {g.ix, g.iy, g.iz};
  const int linear_axes = periodic || gravity == 0.0 ? 3 : 2;
  for (int k = 0; k < linear_axes; ++k) {
    double t = kInf;
    int d = 0;
    if (vel[k] > 0.0 && (periodic || idx[k] < n[k] - 1)) {
      t = p.t + (upper(k, idx[k]) - pos[k]) / vel[k];
      d = 1;
    } else if (vel[k] < 0.0 && (periodic || idx[k] > 0)) {
      t = p.t + (lower(k, idx[k]) - pos[k]) / vel[k];
      d = -1;
    }
    t = std::max(t, now);
    if (t < best) {
      best = t;
      axis = k;
      dir = d;
    }
  }
  if (linear_axes == 2) {
    // Parabola z(tau) = z + vz tau - g tau^2 / 2 against the layer bounds.
    if (g.iz < n[2] - 1 && p.vz > 0.0 && !(g.last_axis == 2 && g.last_dir == -1)) {
      const double cc = upper(2, g.iz) - p.z;
      const double disc = p.vz * p.vz - 2.0 * gravity * cc;
      if (disc > 0.0) {
        const double t = p.t + 2.0 * cc / (p.vz + std::sqrt(disc));    // ascending root
        if (t >= now && t < best) {
          best = t;
          axis = 2;
          dir = 1;
        }
      }
    }
    if (g.iz > 0) {
      const double cc = p.z - lower(2, g.iz);
      const double disc = p.vz * p.vz + 2.0 * gravity * cc;
      double t = now;    // disc < 0: below the bound already (round-off)
      if (disc >= 0.0) {
        const double root = std::sqrt(disc);
        t = p.t + (p.vz >= 0.0 ? (p.vz + root) / gravity : 2.0 * cc / (root - p.vz));
      }
      t = std::max(t, now);
      if (t < best) {
        best = t;
        axis = 2;
        dir = -1;
      }
    }
  }
  g.cross_time = best;
  g.cross_axis = static_cast<std::int8_t>(axis);
  g.cross_dir = static_cast<std::int8_t>(dir);
}

// A boundary candidate replaces the current one only if strictly earlier.
void Engine::Impl::consider_boundary(Grain &p, double t, Kind kind)
{
  if (t < p.coll_time) {
    p.coll_time = t;
    p.kind = kind;
    p.partner = -1;
  }
}

// Candidates of grain i against the grains in the cells visited by
// for_cells (a for_neighbour_cells call), gathered into one list first.
// With the usual blocks of 8 (or 16) the grain slots of a cell are copied
// whole, a fixed-size branch-free copy (the counts are unpredictable).
template <class ForCells>
Engine::Impl::PairCandidate Engine::Impl::best_pair(int i, double now, ForCells for_cells)
{
  const std::size_t room = 27 * static_cast<std::size_t>(block_size) + 8;
  if (candidates.size() < room) candidates.resize(room);
  int *buffer = candidates.data();
  int count = 0;
  const int *blocks = this->blocks();
  auto copy_whole = [&](auto size) __attribute__((always_inline))
  {    // size: the block size, a constant
    for_cells([&](int cell) __attribute__((always_inline)) {
      const int *block = blocks + size * static_cast<std::size_t>(cell);
      __builtin_memcpy(buffer + count, block + 1, (size - 1) * sizeof(int));
      count += block[0];
    });
  };
  if (block_size == 8) {
    copy_whole(std::integral_constant<int, 8>());
  } else if (block_size == 16) {    // dense beds, after a cell once held 8 grains
    copy_whole(std::integral_constant<int, 16>());
  } else {
    const std::size_t size = block_size;
    for_cells([&](int cell) {
      const int *block = blocks + size * cell;
      for (int k = 0; k < block[0]; ++k) buffer[count++] = block[1 + k];
    });
  }
  return periodic ? best_of<true>(i, buffer, count, now) : best_of<false>(i, buffer, count, now);
}

// Minimum with ties to the lower index. Most candidates never meet
// (infinity), so the branch is rarely taken.
void Engine::Impl::keep_best(double t, int j, double &best_time, int &best_partner)
{
  if (t <= best_time && (t < best_time || j < best_partner)) {
    best_time = t;
    best_partner = j;
  }
}

#if defined(__SSE2__)
// pair_time for two partners at once, lane by lane the same operations
// (and so the same bits) as the scalar version.
template <bool Periodic> __m128d Engine::Impl::pair_times(const Motion &a, const Motion &b0,
                                                          const Motion &b1, double now) const
{
  const __m128d zero = _mm_setzero_pd();
  const __m128d at = _mm_set1_pd(a.t), bt = _mm_set_pd(b1.t, b0.t);
  const __m128d tm = _mm_max_pd(at, bt);
  const __m128d da = _mm_sub_pd(tm, at), db = _mm_sub_pd(tm, bt);
  auto moved = [](double x, double v, __m128d dt) {
    return _mm_add_pd(_mm_set1_pd(x), _mm_mul_pd(_mm_set1_pd(v), dt));
  };
  auto moved2 = [](double x0, double x1, double v0, double v1, __m128d dt) {
    return _mm_add_pd(_mm_set_pd(x1, x0), _mm_mul_pd(_mm_set_pd(v1, v0), dt));
  };
  __m128d dx = _mm_sub_pd(moved2(b0.x, b1.x, b0.vx, b1.vx, db), moved(a.x, a.vx, da));
  __m128d dy = _mm_sub_pd(moved2(b0.y, b1.y, b0.vy, b1.vy, db), moved(a.y, a.vy, da));
  __m128d dz, dvz;
  const __m128d bvz = _mm_set_pd(b1.vz, b0.vz), avz = _mm_set1_pd(a.vz);
  if (Periodic) {
    dz = _mm_sub_pd(moved2(b0.z, b1.z, b0.vz, b1.vz, db), moved(a.z, a.vz, da));
    dvz = _mm_sub_pd(bvz, avz);
  } else {
    const __m128d half_g = _mm_set1_pd(0.5 * gravity), g = _mm_set1_pd(gravity);
    const __m128d zb =
        _mm_add_pd(_mm_set_pd(b1.z, b0.z), _mm_mul_pd(_mm_sub_pd(bvz, _mm_mul_pd(half_g, db)), db));
    const __m128d za =
        _mm_add_pd(_mm_set1_pd(a.z), _mm_mul_pd(_mm_sub_pd(avz, _mm_mul_pd(half_g, da)), da));
    dz = _mm_sub_pd(zb, za);
    dvz = _mm_sub_pd(_mm_sub_pd(bvz, _mm_mul_pd(g, db)), _mm_sub_pd(avz, _mm_mul_pd(g, da)));
  }
  const __m128d dvx = _mm_sub_pd(_mm_set_pd(b1.vx, b0.vx), _mm_set1_pd(a.vx));
  const __m128d dvy = _mm_sub_pd(_mm_set_pd(b1.vy, b0.vy), _mm_set1_pd(a.vy));
  if (Periodic) {
    // The image nearest at now, as in pair_time (round_nearest lane by lane).
    const __m128d ahead = _mm_sub_pd(_mm_set1_pd(now), tm);
    auto image = [&](__m128d d, __m128d dv, double length, double inverse) {
      const __m128d shift = _mm_set1_pd(kRoundingShift);
      const __m128d ahead_d = _mm_add_pd(d, _mm_mul_pd(dv, ahead));
      const __m128d q =
          _mm_sub_pd(_mm_add_pd(_mm_mul_pd(ahead_d, _mm_set1_pd(inverse)), shift), shift);
      return _mm_sub_pd(d, _mm_mul_pd(_mm_set1_pd(length), q));
    };
    dx = image(dx, dvx, box[0], inv_box[0]);
    dy = image(dy, dvy, box[1], inv_box[1]);
    dz = image(dz, dvz, box[2], inv_box[2]);
  }
  auto dot = [](__m128d x0, __m128d y0, __m128d z0, __m128d x1, __m128d y1, __m128d z1) {
    return _mm_add_pd(_mm_add_pd(_mm_mul_pd(x0, x1), _mm_mul_pd(y0, y1)), _mm_mul_pd(z0, z1));
  };
  const __m128d bb = dot(dx, dy, dz, dvx, dvy, dvz);
  const __m128d cc = _mm_sub_pd(dot(dx, dy, dz, dx, dy, dz), _mm_set1_pd(sigma2));
  const __m128d aa = dot(dvx, dvy, dvz, dvx, dvy, dvz);
  const __m128d disc = _mm_sub_pd(_mm_mul_pd(bb, bb), _mm_mul_pd(aa, cc));
  const __m128d root = _mm_sqrt_pd(_mm_max_pd(disc, zero));
  const __m128d tau = _mm_max_pd(_mm_div_pd(cc, _mm_sub_pd(root, bb)), zero);
  const __m128d t = _mm_max_pd(_mm_add_pd(tm, tau), _mm_set1_pd(now));
  const __m128d valid = _mm_and_pd(_mm_cmplt_pd(bb, zero), _mm_cmpge_pd(disc, zero));
  return _mm_or_pd(_mm_and_pd(valid, t), _mm_andnot_pd(valid, _mm_set1_pd(kInf)));
}
#endif

// The candidates two at a time where SSE2 is available; an odd count is
// padded with grain i itself, which never meets itself (bb = 0).
template <bool Periodic>
Engine::Impl::PairCandidate Engine::Impl::best_of(int i, int *buffer, int count, double now) const
{
  const Motion mi = motion[i];
  double best_time = kInf;
  int best_partner = -1;
#if defined(__SSE2__)
  if (count & 1) buffer[count++] = i;
  for (int k = 0; k < count; k += 2) {
    const int j0 = buffer[k], j1 = buffer[k + 1];
    const __m128d t = pair_times<Periodic>(mi, motion[j0], motion[j1], now);
    keep_best(_mm_cvtsd_f64(t), j0, best_time, best_partner);
    keep_best(_mm_cvtsd_f64(_mm_unpackhi_pd(t, t)), j1, best_time, best_partner);
  }
#else
  for (int k = 0; k < count; ++k)
    keep_best(pair_time<Periodic>(mi, motion[buffer[k]], now), buffer[k], best_time, best_partner);
#endif
  return {best_time, best_partner};
}

// Earliest contact of two grains from their stored states. Exactly
// symmetric in (a, b): swapping them negates every difference exactly, which
// leaves the products and so the result unchanged bit for bit. Periodic:
// the periodic box (no gravity; with gravity 0 the general expressions
// give the same bits).
template <bool Periodic>
inline double Engine::Impl::pair_time(const Motion &a, const Motion &b, double now) const
{
  const double tm = max_of(a.t, b.t);
  const double da = tm - a.t, db = tm - b.t;
  double dx = (b.x + b.vx * db) - (a.x + a.vx * da);
  double dy = (b.y + b.vy * db) - (a.y + a.vy * da);
  double dz, dvz;
  if (Periodic) {
    dz = (b.z + b.vz * db) - (a.z + a.vz * da);
    dvz = b.vz - a.vz;
  } else {
    dz = (b.z + (b.vz - 0.5 * gravity * db) * db) - (a.z + (a.vz - 0.5 * gravity * da) * da);
    dvz = (b.vz - gravity * db) - (a.vz - gravity * da);
  }
  const double dvx = b.vx - a.vx, dvy = b.vy - a.vy;
  if (Periodic) {
    // The image is the one nearest at `now`, where the two are neighbours,
    // not at tm: since the older local clock the relative motion may have
    // carried them more than half a box (long flights in a dilute gas).
    // Only the (integer) image depends on now, so a restart predicts the
    // same bits.
    const double ahead = now - tm;
    dx -= box[0] * round_nearest((dx + dvx * ahead) * inv_box[0]);
    dy -= box[1] * round_nearest((dy + dvy * ahead) * inv_box[1]);
    dz -= box[2] * round_nearest((dz + dvz * ahead) * inv_box[2]);
  }
  // Computed without branches (the outcome is unpredictable, half the
  // neighbours recede), then selected: receding or tangential (bb >= 0) or
  // missing (disc < 0) pairs never meet; touching or overlapping ones that
  // approach (cc <= 0) meet at once.
  const double bb = dx * dvx + dy * dvy + dz * dvz;
  const double cc = dx * dx + dy * dy + dz * dz - sigma2;
  const double aa = dvx * dvx + dvy * dvy + dvz * dvz;
  const double disc = bb * bb - aa * cc;
  // cc <= 0 (and bb < 0) gives tau <= 0, clamped to 0: contact at once.
  const double tau = max_of(cc / (std::sqrt(max_of(disc, 0.0)) - bb), 0.0);
  const double t = max_of(tm + tau, now);
  return select((bb < 0.0) & (disc >= 0.0), t, kInf);
}

// Replaces the collision candidate of grain p by a better pair candidate.
void Engine::Impl::take_pair(Grain &p, const Engine::Impl::PairCandidate &best)
{
  if (best.partner < 0) return;
  if (best.time < p.coll_time ||
      (best.time == p.coll_time && p.kind == Kind::Pair && best.partner < p.partner)) {
    p.coll_time = best.time;
    p.kind = Kind::Pair;
    p.partner = best.partner;
    p.partner_collisions = motion[best.partner].collisions;
  }
}

void Engine::Impl::predict_boundaries(int i, double now, bool walls, bool base, bool lid)
{
  if (periodic) return;
  Grain &p = grains[i];
  const Motion &m = motion[i];
  const std::uint8_t flags = column_flags[p.iy * n[0] + p.ix];
  if (walls && (flags & kNearInner)) consider_boundary(p, inner_time(m, now), Kind::Inner);
  if (walls && (flags & kNearOuter)) consider_boundary(p, outer_time(m, now), Kind::Outer);
  if (lid && layer_near_lid[p.iz]) consider_boundary(p, lid_time(m, now), Kind::Lid);
  if (base && p.iz == 0) {
    double speed = 0.0;
    const double t = base_time(m, now, speed);
    if (t < p.coll_time) {
      p.coll_time = t;
      p.kind = Kind::Base;
      p.partner = -1;
      p.base_speed = speed;
    }
  }
}

// Best collision candidate from scratch (the crossing is kept).
void Engine::Impl::predict_collisions(int i, double now)
{
  Grain &p = grains[i];
  p.coll_time = kInf;
  p.kind = Kind::None;
  p.partner = -1;
  take_pair(p, best_pair(i, now, [&](auto visit) { for_neighbour_cells(p, -1, 0, visit); }));
  predict_boundaries(i, now, true, true, true);
}

// After its velocity changed in a collision with grain `partner` or (< 0)
// the boundary `with`: guards, wrap, new cell, new crossing.
void Engine::Impl::after_collision(int i, double t, Kind with, int partner)
{
  Motion &p = motion[i];
  // A speed below the limit (not NaN) keeps every later position and event
  // time finite; check() looks at the positions.
  const double speed2 = p.vx * p.vx + p.vy * p.vy + p.vz * p.vz;
  if (!(speed2 <= speed_limit2)) motion_failure(i, t, with, partner, std::sqrt(speed2));
  ++p.collisions;
  grains[i].t_last_collision = t;
  if (periodic) {
    p.x = wrap_coordinate(p.x, box[0]);
    p.y = wrap_coordinate(p.y, box[1]);
    p.z = wrap_coordinate(p.z, box[2]);
  }
  unlink(i);
  assign_cell_from_state(i);
  link(i);
}

void Engine::Impl::collide_pair(int ia, int ib, double t)
{
  if (ia > ib) std::swap(ia, ib);
  Motion &a = motion[ia], &b = motion[ib];
  advance(a, t);
  advance(b, t);
  double dx = b.x - a.x, dy = b.y - a.y, dz = b.z - a.z;
  if (periodic) {
    dx = minimum_image(dx, box[0], inv_box[0]);
    dy = minimum_image(dy, box[1], inv_box[1]);
    dz = minimum_image(dz, box[2], inv_box[2]);
  }
  const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
  note_overlap(sigma - r, ia, ib, Kind::Pair);
  const double nx = dx / r, ny = dy / r, nz = dz / r;
  const double approach = (a.vx - b.vx) * nx + (a.vy - b.vy) * ny + (a.vz - b.vz) * nz;
  ContactTally &tally = tallies.grain;
  double e = cfg.e_grain;
  const bool elastic = tc_elastic(grains[ia], t) || tc_elastic(grains[ib], t);
  if (elastic) {
    if (e != 1.0) ++tally.tc_elastic;
    e = 1.0;
  }
  if (approach > 0.0) {
    const double j = 0.5 * (1.0 + e) * approach;
    a.vx -= j * nx;
    a.vy -= j * ny;
    a.vz -= j * nz;
    b.vx += j * nx;
    b.vy += j * ny;
    b.vz += j * nz;
    tally.dissipated += 0.25 * mass * (1.0 - e * e) * approach * approach;
    tallies.grain_virial += mass * j * r;
    record_impact(tally, 0.5 * mass, approach, e * approach, cfg.e_grain);
    if (!spin.empty() && !elastic && cfg.rough_grain.rough()) {
      const double n[3] = {nx, ny, nz};
      tally.dissipated += rough_impulse(ia, ib, n, j, cfg.rough_grain, tally);
    }
  }
  ++tally.collisions;
  after_collision(ia, t, Kind::Pair, ib);
  after_collision(ib, t, Kind::Pair, ia);
  predict_collisions(ia, t);
  predict_collisions(ib, t);
  schedule(ia);
  schedule(ib);
}

void Engine::Impl::cross_cell(int i, double t)
{
  Grain &p = grains[i];
  const int axis = p.cross_axis, dir = p.cross_dir;
  const bool was_base = p.iz == 0;
  const std::uint8_t old_flags = periodic ? 0 : column_flags[p.iy * n[0] + p.ix];
  const bool was_lid = !periodic && layer_near_lid[p.iz];
  unlink(i);
  int *idx[3] = {&p.ix, &p.iy, &p.iz};
  *idx[axis] += dir;
  update_cell_index(p);
  link(i);
  p.last_axis = static_cast<std::int8_t>(axis);
  p.last_dir = static_cast<std::int8_t>(dir);
  predict_crossing(i, t);
  ++tallies.cell_crossings;

  // Only the plane of cells that just became neighbours is new.
  const int wrapped[3] = {p.cx, p.cy, p.cz};
  int plane = wrapped[axis] + dir;
  if (periodic) plane = wrap_index(plane, n[axis]);
  if (plane >= 0 && plane < n[axis]) {
    take_pair(p, best_pair(i, t, [&](auto visit) { for_neighbour_cells(p, axis, plane, visit); }));
  }
  if (!periodic) {
    const std::uint8_t flags = column_flags[p.iy * n[0] + p.ix];
    const bool new_walls = (flags & ~old_flags) != 0;
    const bool new_base = p.iz == 0 && !was_base;
    const bool new_lid = layer_near_lid[p.iz] && !was_lid;
    if (new_walls || new_base || new_lid) predict_boundaries(i, t, new_walls, new_base, new_lid);
  }
  schedule(i);
}

// Replays the crossings a grain made since its last collision up to time,
// reproducing the cells of the run that wrote a snapshot.
void Engine::Impl::replay_crossings(int i)
{
  Grain &p = grains[i];
  while (p.cross_time < time) {
    int *idx[3] = {&p.ix, &p.iy, &p.iz};
    *idx[p.cross_axis] += p.cross_dir;
    p.last_axis = p.cross_axis;
    p.last_dir = p.cross_dir;
    update_cell_index(p);
    predict_crossing(i, p.cross_time);
  }
}

bool Engine::Impl::run_until(double t_end, std::uint64_t max_events)
{
  std::uint64_t done = 0;
  for (;;) {
    const double t = heap.top_time();
    if (!(t < t_end)) {
      if (std::isnan(t)) calendar_failure();
      break;
    }
    if (done >= max_events) return false;
    const int i = heap.top();
    // The next event is most often one of the top's children's: start
    // fetching their grains while this event is processed (in large
    // systems these are cache misses).
    for (int c = 0; c < kPrefetchedChildren; ++c) {
      const int next = heap.child_of_top(c);
      if (next >= 0) {
        __builtin_prefetch(&grains[next]);
        __builtin_prefetch(&motion[next]);
      }
    }
    Grain &p = grains[i];
    time = t;
    if (p.coll_time <= p.cross_time) {
      if (p.kind == Kind::Pair && motion[p.partner].collisions != p.partner_collisions) {
        predict_collisions(i, t);    // stale: the partner has collided since
        schedule(i);
        continue;
      }
      if (p.kind == Kind::Pair)
        collide_pair(i, p.partner, t);
      else
        collide_boundary(i, t);
    } else {
      cross_cell(i, t);
    }
    ++tallies.events;
    ++done;
    if (++events_since_check >= stall_events) check_progress();
  }
  if (t_end > time) time = t_end;
  return true;
}

}    // namespace annulus::edmd
