// Event-driven hard-sphere engine (see edmd_engine.h).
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

namespace {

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

  std::string particle_message(std::size_t i, const std::string &what)
  {
    std::ostringstream out;
    out << "particle " << i << ": " << what;
    return out.str();
  }

  [[noreturn]] void fail(const std::string &what)
  {
    throw std::invalid_argument("edmd engine: " + what);
  }

  void require(bool ok, const std::string &what)
  {
    if (!ok) fail(what);
  }

  int wrap_index(int i, int n)
  {
    const int r = i % n;
    return r < 0 ? r + n : r;
  }

  double wrap_coordinate(double x, double length)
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
  GridShape grid_shape(const EngineConfig &cfg, std::size_t grains, double highest_z)
  {
    GridShape g;
    const double sigma = cfg.diameter, half_sigma = 0.5 * sigma;
    const double min_width = sigma * (1.0 + kCellMargin);
    if (cfg.domain == Domain::PeriodicBox) {
      for (int k = 0; k < 3; ++k) {
        g.n[k] = std::max(3.0, std::floor(cfg.box[k] / min_width));
        g.width[k] = cfg.box[k] / g.n[k];
        g.origin[k] = 0.0;
      }
      return g;
    }
    const double span = 2.0 * cfg.outer_radius;
    g.n[0] = g.n[1] = std::max(1.0, std::floor(span / min_width));
    g.width[0] = g.width[1] = span / g.n[0];
    g.origin[0] = g.origin[1] = -cfg.outer_radius;
    g.width[2] = g.width[0];
    const double base_top =
        cfg.drive.mean_height() + (cfg.flat_base ? 0.0 : std::fabs(cfg.drive.amplitude()));
    g.layer0_top = base_top + half_sigma * (1.0 + 2.0 * kCellMargin);
    // Regular layers up to a height from the number of grains (a loose bed
    // of n sigma^3 = 0.4, twice over, plus 10 sigma) or above the highest
    // initial grain, whichever is higher; the top layer is open.
    const double area =
        0.5 * kTwoPi * (cfg.outer_radius * cfg.outer_radius - cfg.inner_radius * cfg.inner_radius);
    double cover = 2.0 * grains * (sigma * sigma) * sigma / (0.4 * area) + 10.0 * sigma;
    cover = std::max(cover, highest_z - g.layer0_top + 5.0 * sigma);
    if (std::isfinite(cfg.lid_height)) cover = (cfg.lid_height - half_sigma) - g.layer0_top + sigma;
    cover = std::min(cover, 1e6 * sigma);
    g.n[2] = std::max(3.0, 2.0 + std::ceil(cover / g.width[2]));
    g.origin[2] = g.layer0_top - g.width[2];
    return g;
  }

}    // namespace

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
  double box[3] = {0.0, 0.0, 0.0}, inv_box[3] = {0.0, 0.0, 0.0};
  enum class BaseShape { Static, Pieces, Sine } base_shape = BaseShape::Static;
  double piece_cycles = 0.5, piece_offset = 0.25;    // linear pieces, in drive cycles
  double base_curvature_bound = 0.0;                 // bound on |d2/dt2 (grain - base)|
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
  EventHeap heap;

  // ---------------------------------------------------------------- setup --

  void validate_config()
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
      require(std::isfinite(c.inner_radius) && c.inner_radius >= 0.0, "inner_radius must be >= 0");
      std::ostringstream what;
      what << "outer_radius = " << c.outer_radius
           << " must exceed inner_radius + diameter = " << c.inner_radius + c.diameter;
      require(std::isfinite(c.outer_radius) && c.outer_radius > c.inner_radius + c.diameter,
              what.str());
      const BaseDrive &d = c.drive;
      require(std::isfinite(d.amplitude()) && std::isfinite(d.mean_height()) &&
                  std::isfinite(d.phase()),
              "drive amplitude, phase and mean height must be finite");
      require(d.amplitude() == 0.0 || (std::isfinite(d.frequency()) && d.frequency() > 0.0),
              "drive frequency must be positive");
      require(!(c.lid_height <= d.mean_height() + std::fabs(d.amplitude()) + c.diameter),
              "lid_height must be more than one diameter above the highest base position");
      require(!std::isnan(c.lid_height), "lid_height is NaN");
    }
  }

  void derive_constants()
  {
    periodic = cfg.domain == Domain::PeriodicBox;
    sigma = cfg.diameter;
    sigma2 = sigma * sigma;
    half_sigma = 0.5 * sigma;
    mass = cfg.mass;
    gravity = periodic ? 0.0 : cfg.gravity;
    tc = cfg.tc < 0.0 ? Engine::default_tc(cfg) : cfg.tc;
    if (periodic) {
      for (int k = 0; k < 3; ++k) {
        box[k] = cfg.box[k];
        inv_box[k] = 1.0 / box[k];
      }
      return;
    }
    has_inner = cfg.inner_radius > 0.0;
    inner_contact = cfg.inner_radius + half_sigma;
    outer_contact = cfg.outer_radius - half_sigma;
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
      base_shape = BaseShape::Pieces;
      // Sawtooth: half-period pieces starting at the turning points (cycle
      // fraction 1/4, 3/4); ramp: whole-period pieces starting at the jump (1/2).
      piece_cycles = d.shape() == DriveShape::Sawtooth ? 0.5 : 1.0;
      piece_offset = d.shape() == DriveShape::Sawtooth ? 0.25 : 0.5;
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
  void derive_guards()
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

  double base_height(double t) const
  {
    return base_shape == BaseShape::Static ? cfg.drive.mean_height() : cfg.drive.position(t);
  }

  double base_top() const
  {
    return cfg.drive.mean_height() + (cfg.flat_base ? 0.0 : std::fabs(cfg.drive.amplitude()));
  }

  void build_grid(const std::vector<ParticleState> &states)
  {
    double highest = -kInf;
    for (const ParticleState &p : states) highest = std::max(highest, p.z);
    const GridShape shape = grid_shape(cfg, states.size(), highest);
    // The cells are numbered by int: a domain too large for that (or for the
    // memory, which callers check with Engine::memory_needed) is refused
    // before anything is allocated.
    std::ostringstream what;
    what << "the domain needs a cell grid of " << shape.n[0] << " x " << shape.n[1] << " x "
         << shape.n[2] << " cells of " << shape.width[0] << ", more than 2^31";
    require(shape.cells() < 2147483648.0, what.str());
    for (int k = 0; k < 3; ++k) {
      n[k] = static_cast<int>(shape.n[k]);
      width[k] = shape.width[k];
      origin[k] = shape.origin[k];
    }
    if (!periodic) layer0_top = shape.layer0_top;
    const std::size_t cells = static_cast<std::size_t>(n[0]) * n[1] * n[2];
    cell_total = cells;
    allocate_blocks(cell_storage, cell_offset, block_size);
    for (std::size_t c = 0; c < cells; ++c) cell_block(static_cast<int>(c))[0] = 0;
    column_flags.assign(static_cast<std::size_t>(n[0]) * n[1], 0);
    layer_near_lid.assign(n[2], 0);
    if (periodic) return;
    const double reach = kCellMargin * sigma;
    for (int iy = 0; iy < n[1]; ++iy) {
      for (int ix = 0; ix < n[0]; ++ix) {
        const double x0 = origin[0] + ix * width[0], x1 = x0 + width[0];
        const double y0 = origin[1] + iy * width[1], y1 = y0 + width[1];
        const double nearest_x = std::clamp(0.0, x0, x1), nearest_y = std::clamp(0.0, y0, y1);
        const double far_x = std::max(std::fabs(x0), std::fabs(x1));
        const double far_y = std::max(std::fabs(y0), std::fabs(y1));
        const double r_min = std::hypot(nearest_x, nearest_y), r_max = std::hypot(far_x, far_y);
        std::uint8_t flags = 0;
        if (has_inner && r_min <= inner_contact + reach) flags |= kNearInner;
        if (r_max >= outer_contact - reach) flags |= kNearOuter;
        column_flags[iy * n[0] + ix] = flags;
      }
    }
    for (int iz = 0; iz < n[2]; ++iz)
      layer_near_lid[iz] = has_lid && upper(2, iz) >= lid_contact - reach;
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

  // Neighbouring coordinates along an axis of a wrapped coordinate c: up to
  // three, periodic or clamped at the grid's ends.
  struct Neighbours {
    int count;
    int c[3];
  };
  std::vector<Neighbours> neighbours[3];

  void build_neighbour_tables()
  {
    for (int k = 0; k < 3; ++k) {
      neighbours[k].assign(n[k], Neighbours{0, {0, 0, 0}});
      for (int c = 0; c < n[k]; ++c) {
        Neighbours &nb = neighbours[k][c];
        for (int d = -1; d <= 1; ++d) {
          int q = c + d;
          if (periodic)
            q = wrap_index(q, n[k]);
          else if (q < 0 || q >= n[k])
            continue;
          bool seen = false;    // a periodic axis of fewer than 3 cells
          for (int m = 0; m < nb.count; ++m) seen = seen || nb.c[m] == q;
          if (!seen) nb.c[nb.count++] = q;
        }
      }
    }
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

  // cell_total blocks of `size` ints in storage, from a cache line on.
  void allocate_blocks(std::vector<int> &storage, std::size_t &offset, int size) const
  {
    constexpr std::size_t kLine = 64, kPerLine = kLine / sizeof(int);
    storage.assign(cell_total * size + kPerLine, -1);
    const auto address = reinterpret_cast<std::uintptr_t>(storage.data());
    offset = (kLine - address % kLine) % kLine / sizeof(int);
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

  void grow_cells()
  {
    require(block_size < 32768, "too many grains in one cell");
    const int size = 2 * block_size;
    std::vector<int> storage;
    std::size_t offset = 0;
    allocate_blocks(storage, offset, size);
    for (std::size_t c = 0; c < cell_total; ++c) {
      const int *old = cell_block(static_cast<int>(c));
      std::copy_n(old, 1 + old[0], &storage[offset + c * size]);
    }
    cell_storage.swap(storage);
    cell_offset = offset;
    block_size = size;
  }

  // Cell of a grain from its stored position, then its next crossing.
  void assign_cell_from_state(int i)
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

  // ------------------------------------------------------------ kinematics --

  void advance(Motion &p, double t) const
  {
    const double dt = t - p.t;
    p.x += p.vx * dt;
    p.y += p.vy * dt;
    p.z += (p.vz - 0.5 * gravity * dt) * dt;
    p.vz -= gravity * dt;
    p.t = t;
  }

  ParticleState state_at(int i, double t) const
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
    return s;
  }

  // ---------------------------------------------------------- predictions --

  // Earliest contact of two grains from their stored states. Exactly
  // symmetric in (a, b): swapping them negates every difference exactly, which
  // leaves the products and so the result unchanged bit for bit. Periodic:
  // the periodic box (no gravity; with gravity 0 the general expressions
  // give the same bits).
  template <bool Periodic>
  inline double pair_time(const Motion &a, const Motion &b, double now) const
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

  double inner_time(const Motion &p, double now) const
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

  double outer_time(const Motion &p, double now) const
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

  double lid_time(const Motion &p, double now) const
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
  double piece_contact(double c0, double c1, double t0, double lo, double hi) const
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

  double base_time(const Motion &p, double now, double &speed) const
  {
    const BaseDrive &d = cfg.drive;
    const double t_start = std::max(p.t, now);
    if (base_shape == BaseShape::Static) {
      const double t = piece_contact(p.z - half_sigma - d.mean_height(), p.vz, p.t, t_start, kInf);
      speed = cfg.flat_base && t < kInf ? d.velocity(t) : 0.0;
      return t;
    }
    if (base_shape == BaseShape::Sine) return sine_base_time(p, t_start, speed);
    // The drive's clock counts from its time origin (annulus_drive.h).
    const double f = d.frequency(), phase_cycles = d.phase() / kTwoPi, t0 = d.time_origin();
    auto piece_start = [&](double k) {
      return t0 + (piece_offset + k * piece_cycles - phase_cycles) / f;
    };
    double k = std::floor((f * (t_start - t0) + phase_cycles - piece_offset) / piece_cycles);
    while (piece_start(k) > t_start) k -= 1.0;
    while (piece_start(k + 1.0) <= t_start) k += 1.0;
    // A grain in layer 0 lands within its flight; the bound only guards
    // against a grain that never comes down (no gravity, moving away).
    for (int searched = 0; searched < 1000000; ++searched, k += 1.0) {
      const double ta = piece_start(k), tb = piece_start(k + 1.0);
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
  double sine_base_time(const Motion &p, double t_start, double &speed) const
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

  // Next cell crossing of a grain in its current cell, not before now.
  void predict_crossing(int i, double now)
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
  void consider_boundary(Grain &p, double t, Kind kind)
  {
    if (t < p.coll_time) {
      p.coll_time = t;
      p.kind = kind;
      p.partner = -1;
    }
  }

  // Best pair candidate of grain i among the grains of some cells.
  struct PairCandidate {
    double time;
    int partner;
  };

  // Candidates of grain i against the grains in the cells visited by
  // for_cells (a for_neighbour_cells call), gathered into one list first.
  // With the usual blocks of 8 (or 16) the grain slots of a cell are copied
  // whole, a fixed-size branch-free copy (the counts are unpredictable).
  template <class ForCells> PairCandidate best_pair(int i, double now, ForCells for_cells)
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
  static void keep_best(double t, int j, double &best_time, int &best_partner)
  {
    if (t <= best_time && (t < best_time || j < best_partner)) {
      best_time = t;
      best_partner = j;
    }
  }

#if defined(__SSE2__)
  // pair_time for two partners at once, lane by lane the same operations
  // (and so the same bits) as the scalar version.
  template <bool Periodic>
  __m128d pair_times(const Motion &a, const Motion &b0, const Motion &b1, double now) const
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
      const __m128d zb = _mm_add_pd(_mm_set_pd(b1.z, b0.z),
                                    _mm_mul_pd(_mm_sub_pd(bvz, _mm_mul_pd(half_g, db)), db));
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
  template <bool Periodic> PairCandidate best_of(int i, int *buffer, int count, double now) const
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
      keep_best(pair_time<Periodic>(mi, motion[buffer[k]], now), buffer[k], best_time,
                best_partner);
#endif
    return {best_time, best_partner};
  }

  // Replaces the collision candidate of grain p by a better pair candidate.
  void take_pair(Grain &p, const PairCandidate &best)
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

  void predict_boundaries(int i, double now, bool walls, bool base, bool lid)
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
  void predict_collisions(int i, double now)
  {
    Grain &p = grains[i];
    p.coll_time = kInf;
    p.kind = Kind::None;
    p.partner = -1;
    take_pair(p, best_pair(i, now, [&](auto visit) { for_neighbour_cells(p, -1, 0, visit); }));
    predict_boundaries(i, now, true, true, true);
  }

  void schedule(int i)
  {
    const Grain &p = grains[i];
    heap.set(i, std::min(p.coll_time, p.cross_time));
  }

  // ----------------------------------------------------------- processing --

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

  // After its velocity changed in a collision with grain `partner` or (< 0)
  // the boundary `with`: guards, wrap, new cell, new crossing.
  void after_collision(int i, double t, Kind with, int partner)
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

  void collide_pair(int ia, int ib, double t)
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
    double e = cfg.e_grain;
    if (tc_elastic(grains[ia], t) || tc_elastic(grains[ib], t)) {
      if (e != 1.0) ++tallies.tc_elastic;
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
      tallies.dissipated_grain += 0.25 * mass * (1.0 - e * e) * approach * approach;
      tallies.grain_virial += mass * j * r;
    }
    ++tallies.grain_collisions;
    after_collision(ia, t, Kind::Pair, ib);
    after_collision(ib, t, Kind::Pair, ia);
    predict_collisions(ia, t);
    predict_collisions(ib, t);
    schedule(ia);
    schedule(ib);
  }

  // Reflects the velocity component along the unit normal (nx, ny, nz)
  // pointing from the boundary into the domain, in the frame of a boundary
  // moving at boundary_speed along that normal, leaving the grain separating
  // at least at floor_speed. Returns the dissipated energy.
  double reflect(Motion &p, double nx, double ny, double nz, double boundary_speed, double e,
                 double floor_speed)
  {
    const double u = p.vx * nx + p.vy * ny + p.vz * nz - boundary_speed;    // < 0: approaching
    double u_after = -e * u;
    if (u_after < floor_speed) u_after = floor_speed;
    const double dv = u_after - u;
    p.vx += dv * nx;
    p.vy += dv * ny;
    p.vz += dv * nz;
    return 0.5 * mass * (u * u - u_after * u_after);
  }

  void collide_boundary(int i, double t)
  {
    const Grain &g = grains[i];
    Motion &p = motion[i];
    advance(p, t);
    const bool elastic = tc_elastic(g, t);
    auto restitution = [&](double e) {
      if (elastic && e != 1.0) ++tallies.tc_elastic;
      return elastic ? 1.0 : e;
    };
    switch (g.kind) {
    case Kind::Inner:
    case Kind::Outer: {
      const double r = std::hypot(p.x, p.y);
      const double sign = g.kind == Kind::Inner ? 1.0 : -1.0;    // normal into the annulus
      const double nx = r > 0.0 ? sign * p.x / r : 1.0, ny = r > 0.0 ? sign * p.y / r : 0.0;
      // A grain left on the wall by round-off (up to ~1e-16 R outside) must
      // come back in along its chord: a floor on the normal speed of 1e-7 of
      // the tangential one (1e-14 of the energy) guarantees that, even for
      // e = 0.
      const double normal = p.vx * nx + p.vy * ny;
      const double tangential =
          std::sqrt(std::max(p.vx * p.vx + p.vy * p.vy - normal * normal, 0.0));
      const double floor_speed = std::max(min_separation_speed, 1e-7 * tangential);
      if (g.kind == Kind::Inner) {
        note_overlap(inner_contact - r, i, -1, Kind::Inner);
        tallies.dissipated_inner +=
            reflect(p, nx, ny, 0.0, 0.0, restitution(cfg.e_inner), floor_speed);
        ++tallies.inner_collisions;
      } else {
        note_overlap(r - outer_contact, i, -1, Kind::Outer);
        tallies.dissipated_outer +=
            reflect(p, nx, ny, 0.0, 0.0, restitution(cfg.e_outer), floor_speed);
        ++tallies.outer_collisions;
      }
      break;
    }
    case Kind::Lid:
      note_overlap(p.z - lid_contact, i, -1, Kind::Lid);
      tallies.dissipated_lid +=
          reflect(p, 0.0, 0.0, -1.0, 0.0, restitution(cfg.e_lid), min_separation_speed);
      ++tallies.lid_collisions;
      break;
    case Kind::Base: {
      const double depth = base_height(t) + half_sigma - p.z;
      note_overlap(depth, i, -1, Kind::Base);
      // A grain left inside the base by round-off must get out before the
      // base (or gravity) catches it again: twice the escape speed from that
      // depth against the largest relative acceleration.
      const double escape = 2.0 * std::sqrt(2.0 * base_acceleration_bound * std::max(depth, 0.0));
      const double ke_before = 0.5 * mass * p.vz * p.vz;
      const double lost = reflect(p, 0.0, 0.0, 1.0, g.base_speed, restitution(cfg.e_base),
                                  std::max(min_separation_speed, escape));
      tallies.dissipated_base += lost;
      tallies.work_base += 0.5 * mass * p.vz * p.vz - ke_before + lost;
      ++tallies.base_collisions;
      break;
    }
    default:
      break;
    }
    after_collision(i, t, g.kind, -1);
    predict_collisions(i, t);
    schedule(i);
  }

  void cross_cell(int i, double t)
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
      take_pair(p,
                best_pair(i, t, [&](auto visit) { for_neighbour_cells(p, axis, plane, visit); }));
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
  void replay_crossings(int i)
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

  // ------------------------------------------------------------ start-up --

  void load(const std::vector<ParticleState> &states, bool keep_clocks)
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
    for (std::size_t i = 0; i < states.size(); ++i) {
      const ParticleState &s = states[i];
      Grain &p = grains[i];
      Motion &m = motion[i];
      const double values[] = {s.x, s.y, s.z, s.vx, s.vy, s.vz};
      for (double v : values)
        if (!std::isfinite(v)) fail(particle_message(i, "non-finite position or velocity"));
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
  [[noreturn]] static void reject(std::size_t i, double x, double y, double z, const char *problem)
  {
    std::ostringstream what;
    what << "at (" << x << ", " << y << ", " << z << ") " << problem;
    fail(particle_message(i, what.str()));
  }

  // What is wrong with grain s at time() (a static string), or null: a
  // position beyond a boundary by more than `tolerance` (absolute), or (at
  // run time) a value that is not finite.
  const char *domain_problem(const ParticleState &s, const Motion &m, double tolerance) const
  {
    if (!std::isfinite(s.x + s.y + s.z + s.vx + s.vy + s.vz))
      return "has a position or velocity that is not finite";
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

  void check_domain(const std::vector<ParticleState> &now) const
  {
    for (std::size_t i = 0; i < now.size(); ++i) {
      const ParticleState &s = now[i];
      if (const char *problem = domain_problem(s, motion[i], kInputTolerance * sigma))
        reject(i, s.x, s.y, s.z, problem);
    }
  }

  struct Overlap {
    std::size_t i, j;
    double distance;
  };

  // The first pair of grains closer than sigma (1 - relative), from their
  // cells.
  bool find_overlap(const std::vector<ParticleState> &now, double relative, Overlap &found) const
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

  void check_overlaps(const std::vector<ParticleState> &now) const
  {
    Overlap o{};
    if (find_overlap(now, kInputTolerance, o)) {
      std::ostringstream what;
      what << "overlaps particle " << o.j << " (distance " << o.distance << ", diameter " << sigma
           << ")";
      fail(particle_message(o.i, what.str()));
    }
  }

  // ------------------------------------------------------------- guards --

  std::vector<ParticleState> states_now() const
  {
    std::vector<ParticleState> now(grains.size());
    for (std::size_t i = 0; i < now.size(); ++i) now[i] = state_at(static_cast<int>(i), time);
    return now;
  }

  double kinetic() const
  {
    double sum = 0.0;
    for (const Motion &p : motion) {
      const double vz = p.vz - gravity * (time - p.t);
      sum += p.vx * p.vx + p.vy * p.vy + vz * vz;
    }
    return 0.5 * mass * sum;
  }

  double potential() const
  {
    if (gravity == 0.0) return 0.0;
    double sum = 0.0;
    for (const Motion &p : motion) {
      const double dt = time - p.t;
      sum += p.z + (p.vz - 0.5 * gravity * dt) * dt;
    }
    return mass * gravity * sum;
  }

  double energy_residual() const
  {
    const double energy = kinetic() + potential();
    const Tallies &a = start_tallies, &b = tallies;
    const double work = b.work_base - a.work_base;
    const double lost[] = {
        b.dissipated_grain - a.dissipated_grain, b.dissipated_base - a.dissipated_base,
        b.dissipated_inner - a.dissipated_inner, b.dissipated_outer - a.dissipated_outer,
        b.dissipated_lid - a.dissipated_lid};
    double dissipated = 0.0, scale = std::fabs(start_energy) + std::fabs(energy) + std::fabs(work);
    for (double d : lost) {
      dissipated += d;
      scale += std::fabs(d);
    }
    const double residual = energy - start_energy - (work - dissipated);
    return scale > 0.0 ? residual / scale : residual;
  }

  std::string time_text() const
  {
    std::ostringstream out;
    out << "t = " << time << " s";
    return out.str();
  }

  static const char *boundary_name(Kind kind)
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

  std::string partner_name(Kind kind, int partner) const
  {
    if (kind == Kind::Pair && partner >= 0) return "particle " + std::to_string(partner);
    return boundary_name(kind);
  }

  // The boundaries whose restitution exceeds 1, e.g. "outer 1.5, base 1.2".
  std::string heating_boundaries() const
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
  void flag(const std::string &what, std::vector<std::size_t> particles)
  {
    if (failed) return;
    failed = true;
    failure = "edmd engine: " + what;
    failure_particles = std::move(particles);
    events_since_check = stall_events - 1;    // run_until checks at the end of the event
  }

  [[noreturn]] __attribute__((cold, noinline)) void throw_failure() const
  {
    throw RunFailure(failure, time, failure_particles);
  }

  __attribute__((cold, noinline)) void overlap_failure(double relative, int a, int b, Kind with)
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

  __attribute__((cold, noinline)) void motion_failure(int i, double t, Kind with, int partner,
                                                      double speed)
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
             << (speed_scale_of_state
                     ? ", the initial rms speed)"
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
  [[noreturn]] __attribute__((cold, noinline)) void calendar_failure()
  {
    prediction_failure(heap.top());
    throw_failure();
  }

  __attribute__((cold, noinline)) void prediction_failure(int i)
  {
    std::ostringstream what;
    what << "particle " << i << " at " << time_text()
         << ": its next event time is not a number (position and velocity (" << motion[i].x << ", "
         << motion[i].y << ", " << motion[i].z << "), (" << motion[i].vx << ", " << motion[i].vy
         << ", " << motion[i].vz << "))";
    flag(what.str(), {std::size_t(i)});
  }

  void take_checkpoint()
  {
    check_time = time;
    check_tallies = tallies;
    events_since_check = 0;
    check_collisions.resize(motion.size());
    for (std::size_t i = 0; i < motion.size(); ++i) check_collisions[i] = motion[i].collisions;
  }

  // Every stall_events events: the clock must have moved on by stall_time,
  // and the state must pass check().
  __attribute__((noinline)) void check_progress()
  {
    if (failed) throw_failure();
    const double advanced = time - check_time;
    if (stall_time > 0.0 && !(advanced >= stall_time)) stall_failure(advanced);
    check_state();
    take_checkpoint();
  }

  [[noreturn]] __attribute__((cold, noinline)) void stall_failure(double advanced) const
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
    const Tallies &a = check_tallies, &b = tallies;
    std::ostringstream what;
    what << "the clock has stalled at " << time_text() << ": the last " << events_since_check
         << " events advanced it by " << advanced << " s, less than stall_time = " << stall_time
         << " s; collisions since t = " << check_time
         << " s: " << b.grain_collisions - a.grain_collisions << " grain-grain, "
         << b.base_collisions - a.base_collisions << " base, "
         << b.inner_collisions - a.inner_collisions << " inner wall, "
         << b.outer_collisions - a.outer_collisions << " outer wall, "
         << b.lid_collisions - a.lid_collisions << " lid; the grains colliding most:";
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

  void check_state() const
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
      what << "particles " << o.i << " and " << o.j << " overlap at " << time_text()
           << " (distance " << o.distance << ", diameter " << sigma
           << ", more than overlap_limit = " << overlap_limit << " sigma)";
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

  bool run_until(double t_end, std::uint64_t max_events)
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
};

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
  }
  return s;
}

double Engine::kinetic_energy() const
{
  return impl_->kinetic();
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

// Luding & McNamara (1998) read t_c as the duration of a real contact: a
// collision is elastic when a partner collided less than t_c ago, which stops
// inelastic collapse, and the results do not depend on t_c once t_c is small
// against the time between collisions. We take t_c = 1e-5 s for the reference
// 5 mm glass beads (of the order of their contact duration, tens of
// microseconds), scaled as sqrt(sigma/g) so that it is the same in any units:
// t_c = 4.43e-4 sqrt(sigma/g). A periodic box has no gravity and hence no
// intrinsic time scale: the default there is 0 (off); set tc explicitly.
double Engine::default_tc(const EngineConfig &config)
{
  if (config.domain == Domain::PeriodicBox || !(config.gravity > 0.0) || !(config.diameter > 0.0))
    return 0.0;
  return 4.43e-4 * std::sqrt(config.diameter / config.gravity);
}

}    // namespace annulus::edmd
