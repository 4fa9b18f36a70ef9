// The reference engine: the cell grid and its blocks (edmd_engine_impl.h).
#include "edmd_engine_impl.h"

namespace annulus::edmd {

namespace engine_internal {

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
    const double inner = cfg.geometry.inner_radius(), outer = cfg.geometry.outer_radius();
    const double span = 2.0 * outer;
    g.n[0] = g.n[1] = std::max(1.0, std::floor(span / min_width));
    g.width[0] = g.width[1] = span / g.n[0];
    g.origin[0] = g.origin[1] = -outer;
    g.width[2] = g.width[0];
    g.layer0_top = cfg.base_top() + half_sigma * (1.0 + 2.0 * kCellMargin);
    // Regular layers up to a height from the number of grains (a loose bed
    // of n sigma^3 = 0.4, twice over, plus 10 sigma) or above the highest
    // initial grain, whichever is higher; the top layer is open.
    const double area = 0.5 * kTwoPi * (outer * outer - inner * inner);
    double cover = 2.0 * grains * (sigma * sigma) * sigma / (0.4 * area) + 10.0 * sigma;
    cover = std::max(cover, highest_z - g.layer0_top + 5.0 * sigma);
    if (std::isfinite(cfg.lid_height)) cover = (cfg.lid_height - half_sigma) - g.layer0_top + sigma;
    cover = std::min(cover, 1e6 * sigma);
    g.n[2] = std::max(3.0, 2.0 + std::ceil(cover / g.width[2]));
    g.origin[2] = g.layer0_top - g.width[2];
    return g;
  }

}    // namespace engine_internal

void Engine::Impl::build_grid(const std::vector<ParticleState> &states)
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

void Engine::Impl::build_neighbour_tables()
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

// cell_total blocks of `size` ints in storage, from a cache line on.
void Engine::Impl::allocate_blocks(std::vector<int> &storage, std::size_t &offset, int size) const
{
  constexpr std::size_t kLine = 64, kPerLine = kLine / sizeof(int);
  storage.assign(cell_total * size + kPerLine, -1);
  const auto address = reinterpret_cast<std::uintptr_t>(storage.data());
  offset = (kLine - address % kLine) % kLine / sizeof(int);
}

void Engine::Impl::grow_cells()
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

}    // namespace annulus::edmd
