// The engine's private state (Engine::Impl) and the helpers its parts share,
// for the engine's translation units only:
// - edmd_engine.cpp              the public interface (Engine)
// - edmd_engine_state.cpp        configuration, derived constants, start-up
// - edmd_engine_cells.cpp        the cell grid and its blocks
// - edmd_engine_events.cpp       predictions and processing: the hot loop, in
//                                one translation unit so that it inlines whole
// - edmd_engine_boundaries.cpp   wall, lid and base impacts: times, reflections
// - edmd_engine_guards.cpp       the run's guards, energies, failure messages
// Small functions the parts share and the hot loop calls are defined here,
// in the class, so that they inline everywhere; those declared inline without
// a body here are defined in edmd_engine_events.cpp and called only there.
#ifndef ANNULUS_EDMD_ENGINE_IMPL_H
#define ANNULUS_EDMD_ENGINE_IMPL_H

#include "edmd_engine.h"

#include "edmd_event_heap.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace annulus::edmd {

// Not part of the interface: shared by the engine's translation units only.
namespace engine_internal {

  constexpr double kInf = std::numeric_limits<double>::infinity();
  constexpr double kTwoPi = 6.283185307179586476925286766559;
  // Cells are this much (relative) wider than sigma, and wall/base flags
  // reach this much further, so that round-off in a cell assignment can never
  // hide a contact.
  constexpr double kCellMargin = 1e-6;
  // Overlap (relative to sigma) accepted in the input, round-off of touching
  // grains in a snapshot.
  constexpr double kInputTolerance = 1e-10;
  // Largest depth (in sigma) by which the sine root search may miss a graze.
  constexpr double kGrazeTolerance = 1e-12;
  // The largest distance (in sigma) from the outer wall of a grain sliding
  // along it. Inelastic hard spheres collapse onto a concave wall: each
  // impact shortens the next chord by e, and in the limit the grain slides
  // along the wall in sustained contact, at constant angular velocity
  // (frictionless). Chords of a least angle to the wall replace that
  // limit: their rebound, set by the floor, is elastic (a chord ends at the
  // normal speed it started with), so the sliding costs no energy, and a
  // grain stays within this distance of the wall, against the ~1e5 chords
  // per second the TC model would leave it (one per t_c).
  constexpr double kSlidingSagitta = 1e-6;
  // Children of the calendar's top whose grains are prefetched at each event.
  constexpr int kPrefetchedChildren = 2;

  enum class Kind : std::uint8_t { None, Pair, Inner, Outer, Base, Lid };

  // The stored state of a grain at its local clock t and its collision count:
  // all that a prediction reads of a neighbour, in one cache line, in an
  // array of its own so that the neighbours' states stay in cache.
  struct alignas(64) Motion {
    double x, y, z, vx, vy, vz, t;
    std::uint64_t collisions;
  };

  // Angular velocity of a grain, kept only when some contact is rough: free
  // flight exerts no torque, so only collisions read and change it.
  struct Spin {
    double x, y, z;
  };

  // The bookkeeping of a grain: its calendar entry's contents and its cell.
  struct Grain {
    double t_last_collision;
    // Best collision candidate.
    double coll_time;
    double base_speed;    // base velocity at the predicted base impact
    std::uint64_t partner_collisions;
    int partner;
    Kind kind;
    std::int8_t cross_axis, cross_dir;    // next crossing
    std::int8_t last_axis, last_dir;      // crossing that brought it here (-1: none)
    double cross_time;
    // Cell: coordinates along the axes (unwrapped in the periodic box, for
    // the crossing times), wrapped coordinates and the flat index.
    int ix, iy, iz;
    int cx, cy, cz, cell;
    int slot;    // position in its cell's slots
  };

  // Nearest integer (ties to even) for |v| < 2^51, inline and branch-free:
  // adding and removing 1.5 * 2^52 rounds in the default rounding mode
  // (std::nearbyint is a library call here). round_nearest(-v) is exactly
  // -round_nearest(v).
  constexpr double kRoundingShift = 6755399441055744.0;
  inline double round_nearest(double v)
  {
    return (v + kRoundingShift) - kRoundingShift;
  }

  // The larger of two numbers as one instruction where available: the
  // comparisons here are unpredictable and a branch costs more than the math.
  inline double max_of(double a, double b)
  {
#if defined(__SSE2__)
    return _mm_cvtsd_f64(_mm_max_sd(_mm_set_sd(a), _mm_set_sd(b)));
#else
    return a < b ? b : a;
#endif
  }

  // condition ? a : b by bit masks: compilers tend to branch on a ternary,
  // and these conditions are unpredictable.
  inline double select(bool condition, double a, double b)
  {
    std::uint64_t ua, ub;
    std::memcpy(&ua, &a, sizeof ua);
    std::memcpy(&ub, &b, sizeof ub);
    const std::uint64_t mask = -static_cast<std::uint64_t>(condition);
    const std::uint64_t bits = (ua & mask) | (ub & ~mask);
    double out;
    std::memcpy(&out, &bits, sizeof out);
    return out;
  }

  // Minimum image of a difference along a periodic axis of length L (inverse
  // 1 / L), branch-free and exactly antisymmetric.
  inline double minimum_image(double d, double length, double inverse)
  {
    return d - length * round_nearest(d * inverse);
  }

  inline std::string particle_message(std::size_t i, const std::string &what)
  {
    std::ostringstream out;
    out << "particle " << i << ": " << what;
    return out.str();
  }

  [[noreturn]] inline void fail(const std::string &what)
  {
    throw std::invalid_argument("edmd engine: " + what);
  }

  inline void require(bool ok, const std::string &what)
  {
    if (!ok) fail(what);
  }

  inline int wrap_index(int i, int n)
  {
    const int r = i % n;
    return r < 0 ? r + n : r;
  }

  inline double wrap_coordinate(double x, double length)
  {
    if (x >= length || x < 0.0) x -= length * std::floor(x / length);
    if (x >= length) x = 0.0;    // x just below 0 rounds to length
    return x;
  }

  // The cell grid of a configuration (Engine::Impl::build_grid), with the
  // counts as doubles so that a huge domain is measured before it overflows.
  struct GridShape {
    double n[3] = {1.0, 1.0, 1.0};
    double width[3] = {1.0, 1.0, 1.0};
    double origin[3] = {0.0, 0.0, 0.0};
    double layer0_top = 0.0;    // annulus: top of the open bottom layer
    double cells() const { return n[0] * n[1] * n[2]; }
  };

  // highest_z: the highest grain centre (annulus; -inf for none).
  GridShape grid_shape(const EngineConfig &cfg, std::size_t grains, double highest_z);

}    // namespace engine_internal

using namespace engine_internal;

struct Engine::Impl {
  EngineConfig cfg;
  double time = 0.0;
  Tallies tallies;
  double max_overlap = 0.0;

  // Derived constants.
  bool periodic = false;
  double sigma = 0.0, sigma2 = 0.0, half_sigma = 0.0, mass = 0.0, gravity = 0.0, tc = 0.0;
  bool has_inner = false, has_lid = false;
  double inner_contact = 0.0, outer_contact = 0.0, lid_contact = kInf;    // centre radii/height
  // The least sine of the angle between a grain's path leaving the outer
  // wall and the wall (see kSlidingSagitta).
  double outer_slide_sine = 0.0;
  double box[3] = {0.0, 0.0, 0.0}, inv_box[3] = {0.0, 0.0, 0.0};
  enum class BaseShape { Static, Pieces, Sine } base_shape = BaseShape::Static;
  double base_curvature_bound = 0.0;    // bound on |d2/dt2 (grain - base)|
  double min_separation_speed = 0.0;
  double base_acceleration_bound = 0.0;    // bound on |d2/dt2 (grain - base)|

  // Cell grid.
  int n[3] = {1, 1, 1};
  double width[3] = {1.0, 1.0, 1.0};
  double origin[3] = {0.0, 0.0, 0.0};
  double layer0_top = 0.0;    // annulus: top of the open bottom layer
  // Cell contents: cell c is the block of block_size ints at
  // blocks()[c * block_size]: its number of grains, then the grains. Count
  // and grains share one 32-byte block, and the blocks are aligned to cache
  // lines, so that a scan reads one line per pair of cells and chases no
  // pointers: in large systems the cells are the scan's main cache misses.
  // The block size doubles if a cell ever overflows (a regular cell holds at
  // most 8 grains, rarely more than 4; only the open layers can hold more).
  std::vector<int> cell_storage;    // the blocks from cell_offset on
  std::size_t cell_offset = 0;
  std::size_t cell_total = 0;
  int block_size = 8;
  std::vector<int> candidates;               // scratch of best_pair
  std::vector<std::uint8_t> column_flags;    // kNearInner | kNearOuter
  std::vector<std::uint8_t> layer_near_lid;
  static constexpr std::uint8_t kNearInner = 1, kNearOuter = 2;

  std::vector<Motion> motion;
  std::vector<Grain> grains;
  std::vector<Spin> spin;    // empty when every contact is smooth
  // I / (m (sigma/2)^2) and the tangential impulse factor q / (1 + q) of a
  // grain on a boundary (half of it between two grains).
  double inertia = 0.4, tangential_share = 0.0;
  EventHeap heap;

  // Neighbouring coordinates along an axis of a wrapped coordinate c: up to
  // three, periodic or clamped at the grid's ends.
  struct Neighbours {
    int count;
    int c[3];
  };
  std::vector<Neighbours> neighbours[3];

  // Guards (EngineConfig), kept after the members the events use: derived limits, the state at the
  // last stall check, the first failure found during an event, and the energy at the start.
  bool speed_scale_of_state = false;
  double speed_scale = 0.0, stall_time = 0.0, speed_limit = kInf, speed_limit2 = kInf;
  double overlap_limit = 0.0;
  std::uint64_t stall_events = 0, events_since_check = 0;
  double check_time = 0.0;
  Tallies check_tallies;
  std::vector<std::uint64_t> check_collisions;
  bool failed = false;
  std::string failure;
  std::vector<std::size_t> failure_particles;
  double start_energy = 0.0;
  Tallies start_tallies;

  // Best pair candidate of grain i among the grains of some cells.
  struct PairCandidate {
    double time;
    int partner;
  };
  struct Overlap {
    std::size_t i, j;
    double distance;
  };

  // ---------------------------------------------- shared, inline --

  double base_height(double t) const
  {
    return base_shape == BaseShape::Static ? cfg.drive.mean_height() : cfg.drive.position(t);
  }

  // Cell boundaries along an axis (unwrapped index in the periodic box). In
  // the annulus layer 0 is open below and the top layer open above.
  double lower(int axis, int i) const
  {
    if (axis == 2 && !periodic && i == 0) return -kInf;
    return origin[axis] + i * width[axis];
  }

  double upper(int axis, int i) const
  {
    if (axis == 2 && !periodic && i == n[2] - 1) return kInf;
    return origin[axis] + (i + 1) * width[axis];
  }

  int coordinate_index(int axis, double x) const
  {
    const double s = std::floor((x - origin[axis]) / width[axis]);
    if (periodic) return std::clamp(static_cast<int>(s), 0, n[axis] - 1);
    if (!(s > 0.0)) return 0;    // also NaN-safe
    if (s >= n[axis] - 1) return n[axis] - 1;
    return static_cast<int>(s);
  }

  int flat_cell(int cx, int cy, int cz) const { return (cz * n[1] + cy) * n[0] + cx; }

  // Wrapped coordinates and flat index from the (unwrapped) coordinates.
  void update_cell_index(Grain &p) const
  {
    p.cx = periodic ? wrap_index(p.ix, n[0]) : p.ix;
    p.cy = periodic ? wrap_index(p.iy, n[1]) : p.iy;
    p.cz = periodic ? wrap_index(p.iz, n[2]) : p.iz;
    p.cell = flat_cell(p.cx, p.cy, p.cz);
  }

  // Neighbour cells of (cx, cy, cz); along `plane_axis` (if >= 0) only the
  // wrapped coordinate `plane`. The usual shapes (3 x 3 x 3, or a plane of
  // 3 x 3) are unrolled: even fixed trip counts cost mispredictions when
  // nested.
  template <class Visit>
  void for_neighbour_cells(const Grain &p, int plane_axis, int plane, Visit visit) const
  {
    Neighbours single{1, {plane, 0, 0}};
    const Neighbours &nx = plane_axis == 0 ? single : neighbours[0][p.cx];
    const Neighbours &ny = plane_axis == 1 ? single : neighbours[1][p.cy];
    const Neighbours &nz = plane_axis == 2 ? single : neighbours[2][p.cz];
    const int sy = n[0], sz = n[0] * n[1];
    if (nx.count == 3 && ny.count == 3 && nz.count == 3) {
      auto row = [&](int a, int b) __attribute__((always_inline))
      {
        const int r = nz.c[a] * sz + ny.c[b] * sy;
        visit(r + nx.c[0]);
        visit(r + nx.c[1]);
        visit(r + nx.c[2]);
      };
      for (int a = 0; a < 3; ++a) {
        row(a, 0);
        row(a, 1);
        row(a, 2);
      }
      return;
    }
    const int counts = nx.count * 9 + ny.count * 3 + nz.count;
    if (counts == 1 * 9 + 3 * 3 + 3 || counts == 3 * 9 + 1 * 3 + 3 || counts == 3 * 9 + 3 * 3 + 1) {
      // A plane: the axis of count 1 is fixed; the other two span 3 x 3.
      const Neighbours *axes[3] = {&nx, &ny, &nz};
      const int strides[3] = {1, sy, sz};
      const int fixed = nx.count == 1 ? 0 : (ny.count == 1 ? 1 : 2);
      const int u = fixed == 0 ? 1 : 0, v = fixed == 2 ? 1 : 2;
      const int base = axes[fixed]->c[0] * strides[fixed];
      const int u0 = axes[u]->c[0] * strides[u], u1 = axes[u]->c[1] * strides[u],
                u2 = axes[u]->c[2] * strides[u];
      auto row = [&](int a) __attribute__((always_inline))
      {
        const int r = base + axes[v]->c[a] * strides[v];
        visit(r + u0);
        visit(r + u1);
        visit(r + u2);
      };
      row(0);
      row(1);
      row(2);
      return;
    }
    for (int a = 0; a < nz.count; ++a)
      for (int b = 0; b < ny.count; ++b) {
        const int row = nz.c[a] * sz + ny.c[b] * sy;
        for (int c = 0; c < nx.count; ++c) visit(row + nx.c[c]);
      }
  }

  const int *blocks() const { return cell_storage.data() + cell_offset; }

  int *cell_block(int cell)
  {
    return cell_storage.data() + cell_offset + std::size_t(cell) * block_size;
  }

  const int *cell_block(int cell) const
  {
    return blocks() + static_cast<std::size_t>(cell) * block_size;
  }

  int cell_size(int cell) const { return cell_block(cell)[0]; }

  const int *cell_begin(int cell) const { return cell_block(cell) + 1; }

  void link(int i)
  {
    Grain &p = grains[i];
    if (cell_size(p.cell) == block_size - 1) grow_cells();
    int *block = cell_block(p.cell);
    const int k = block[0]++;
    block[1 + k] = i;
    p.slot = k;
  }

  void unlink(int i)
  {
    const Grain &p = grains[i];
    int *block = cell_block(p.cell);
    const int last = --block[0];
    const int moved = block[1 + last];
    block[1 + p.slot] = moved;
    grains[moved].slot = p.slot;
  }

  void advance(Motion &p, double t) const
  {
    const double dt = t - p.t;
    p.x += p.vx * dt;
    p.y += p.vy * dt;
    p.z += (p.vz - 0.5 * gravity * dt) * dt;
    p.vz -= gravity * dt;
    p.t = t;
  }

  void schedule(int i)
  {
    const Grain &p = grains[i];
    heap.set(i, std::min(p.coll_time, p.cross_time));
  }

  bool tc_elastic(const Grain &p, double t) const
  {
    return tc > 0.0 && t - p.t_last_collision < tc;
  }

  // Overlap of grain a with grain b or (b < 0) with the boundary `with`.
  void note_overlap(double overlap, int a, int b, Kind with)
  {
    const double relative = overlap / sigma;
    if (relative > max_overlap) {
      max_overlap = relative;
      if (relative > overlap_limit) overlap_failure(relative, a, b, with);
    }
  }

  // --- configuration and start-up (edmd_engine_state.cpp) --

  void validate_config();
  void derive_constants();
  // The speed scale and the guards' limits; in a periodic box (or a static
  // annulus without gravity) the scale is the rms speed of the initial state.
  void derive_guards();
  ParticleState state_at(int i, double t) const;
  void load(const std::vector<ParticleState> &states, bool keep_clocks);
  // Throws naming grain i, its position and the problem.
  [[noreturn]] static void reject(std::size_t i, double x, double y, double z, const char *problem);
  void check_domain(const std::vector<ParticleState> &now) const;
  void check_overlaps(const std::vector<ParticleState> &now) const;
  // --- the cell grid (edmd_engine_cells.cpp) --

  void build_grid(const std::vector<ParticleState> &states);
  void build_neighbour_tables();
  // cell_total blocks of `size` ints in storage, from a cache line on.
  void allocate_blocks(std::vector<int> &storage, std::size_t &offset, int size) const;
  void grow_cells();
  // --- predictions and processing (edmd_engine_events.cpp) --

  // Cell of a grain from its stored position, then its next crossing.
  void assign_cell_from_state(int i);
  // Next cell crossing of a grain in its current cell, not before now.
  inline void predict_crossing(int i, double now);
  // A boundary candidate replaces the current one only if strictly earlier.
  inline void consider_boundary(Grain &p, double t, Kind kind);
  // Candidates of grain i against the grains in the cells visited by
  // for_cells (a for_neighbour_cells call), gathered into one list first.
  // With the usual blocks of 8 (or 16) the grain slots of a cell are copied
  // whole, a fixed-size branch-free copy (the counts are unpredictable).
  template <class ForCells> PairCandidate best_pair(int i, double now, ForCells for_cells);
  // Minimum with ties to the lower index. Most candidates never meet
  // (infinity), so the branch is rarely taken.
  static inline void keep_best(double t, int j, double &best_time, int &best_partner);
#if defined(__SSE2__)
  // pair_time for two partners at once, lane by lane the same operations
  // (and so the same bits) as the scalar version.
  template <bool Periodic>
  __m128d pair_times(const Motion &a, const Motion &b0, const Motion &b1, double now) const;
#endif

  // The candidates two at a time where SSE2 is available; an odd count is
  // padded with grain i itself, which never meets itself (bb = 0).
  template <bool Periodic> PairCandidate best_of(int i, int *buffer, int count, double now) const;
  // Earliest contact of two grains from their stored states. Exactly
  // symmetric in (a, b): swapping them negates every difference exactly, which
  // leaves the products and so the result unchanged bit for bit. Periodic:
  // the periodic box (no gravity; with gravity 0 the general expressions
  // give the same bits).
  template <bool Periodic>
  inline double pair_time(const Motion &a, const Motion &b, double now) const;

  // Replaces the collision candidate of grain p by a better pair candidate.
  inline void take_pair(Grain &p, const PairCandidate &best);
  inline void predict_boundaries(int i, double now, bool walls, bool base, bool lid);
  // Best collision candidate from scratch (the crossing is kept).
  void predict_collisions(int i, double now);
  // After its velocity changed in a collision with grain `partner` or (< 0)
  // the boundary `with`: guards, wrap, new cell, new crossing.
  void after_collision(int i, double t, Kind with, int partner);
  inline void collide_pair(int ia, int ib, double t);
  inline void cross_cell(int i, double t);
  // Replays the crossings a grain made since its last collision up to time,
  // reproducing the cells of the run that wrote a snapshot.
  void replay_crossings(int i);
  bool run_until(double t_end, std::uint64_t max_events);
  // --- boundary impacts (edmd_engine_boundaries.cpp) --

  double inner_time(const Motion &p, double now) const;
  double outer_time(const Motion &p, double now) const;
  double lid_time(const Motion &p, double now) const;
  // First time in [lo, hi] at which f(tau) = c0 + c1 tau - g tau^2 / 2
  // (tau = t - t0, the gap to a linear base piece) is <= 0 and decreasing;
  // infinite if none.
  double piece_contact(double c0, double c1, double t0, double lo, double hi) const;
  double base_time(const Motion &p, double now, double &speed) const;
  // Sine base: gap g(t) = grain bottom - base, with |g''| <= K. From a point
  // with g >= 0 the lower bound g + g' s - K s^2 / 2 stays positive for
  // s < (g' + sqrt(g'^2 + 2 K g)) / K, so a step of that size never skips a
  // root (near a simple root it is a Newton step from the safe side). Steps
  // are at least ds_min = sqrt(8 tol / K): a dip below zero between two
  // points with g >= 0 that far apart is at most K ds_min^2 / 8 = tol deep,
  // so at worst a graze of depth tol = kGrazeTolerance sigma is missed. The
  // first sign change is then bisected to adjacent doubles.
  double sine_base_time(const Motion &p, double t_start, double &speed) const;
  // Reflects the velocity component along the unit normal (nx, ny, nz)
  // pointing from the boundary into the domain, in the frame of a boundary
  // moving at boundary_speed along that normal, with restitution e (1 when
  // elastic), leaving the grain separating at least at floor_speed, and
  // applies a rough contact's tangential impulse; records the collision in
  // `tally`. Returns the energy the normal impulse dissipated.
  double reflect(int i, double nx, double ny, double nz, double boundary_speed, double e,
                 bool elastic, double floor_speed, const Roughness &roughness, ContactTally &tally);
  // The tangential impulse of a rough contact (Walton's rule, docs/physics.rst
  // section 8) on grain i against a boundary (j < 0, moving along the unit
  // normal n, from the boundary into the domain, at boundary_speed) or
  // between grains i and j (n from i to j); normal_impulse is the normal
  // velocity change of grain i (of each grain, for a pair), >= 0. Returns
  // the energy it took.
  double rough_impulse(int i, int j, const double n[3], double normal_impulse,
                       const Roughness &roughness, ContactTally &tally);
  // Adds one impact (normal speeds before and after, > 0) to the statistics.
  static void record_impact(ContactTally &tally, double effective_mass, double speed_before,
                            double speed_after, double configured);
  void collide_boundary(int i, double t);
  // --- guards (edmd_engine_guards.cpp) --

  // What is wrong with grain s at time() (a static string), or null: a
  // position beyond a boundary by more than `tolerance` (absolute), or (at
  // run time) a value that is not finite.
  const char *domain_problem(const ParticleState &s, const Motion &m, double tolerance) const;
  // The first pair of grains closer than sigma (1 - relative), from their
  // cells.
  bool find_overlap(const std::vector<ParticleState> &now, double relative, Overlap &found) const;
  std::vector<ParticleState> states_now() const;
  double kinetic() const;    // rotation included
  double rotational() const;
  double potential() const;
  double energy_residual() const;
  std::string time_text() const;
  static const char *boundary_name(Kind kind);
  std::string partner_name(Kind kind, int partner) const;
  // The boundaries whose restitution exceeds 1, e.g. "outer 1.5, base 1.2".
  std::string heating_boundaries() const;
  // Records the first failure of an event; run_until throws it once the
  // event is complete.
  void flag(const std::string &what, std::vector<std::size_t> particles);
  [[noreturn]] __attribute__((cold, noinline)) void throw_failure() const;
  __attribute__((cold, noinline)) void overlap_failure(double relative, int a, int b, Kind with);
  __attribute__((cold, noinline)) void motion_failure(int i, double t, Kind with, int partner,
                                                      double speed);
  // The calendar's next time is not a number (possible only without a speed
  // limit): reported instead of ending the run.
  [[noreturn]] __attribute__((cold, noinline)) void calendar_failure();
  __attribute__((cold, noinline)) void prediction_failure(int i);
  void take_checkpoint();
  // Every stall_events events: the clock must have moved on by stall_time,
  // and the state must pass check().
  __attribute__((noinline)) void check_progress();
  [[noreturn]] __attribute__((cold, noinline)) void stall_failure(double advanced) const;
  void check_state() const;
};

}    // namespace annulus::edmd

#endif
