#include "annulus_rolls.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <stdexcept>

namespace annulus {

namespace {

  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  // The bootstrap of the walls' verdicts.
  constexpr int kBootstrapReplicates = 4000;
  constexpr std::uint64_t kBootstrapSeed = 20261216;

  void check_field(const CylindricalGrid &grid, const std::vector<double> &jz, const char *what)
  {
    if (jz.size() != static_cast<std::size_t>(grid.nbins()))
      throw std::invalid_argument(std::string(what) + ": j_z has " + std::to_string(jz.size()) +
                                  " values, the grid " + std::to_string(grid.nbins()) + " bins");
  }

  // psi (net flux removed) on the radial edges of every row, and the rows'
  // net fluxes, of one j_z field.
  void psi_of(const CylindricalGrid &grid, const std::vector<double> &jz, std::vector<double> &psi,
              std::vector<double> &net)
  {
    const int nr = grid.nr(), ne = nr + 1;
    psi.assign(static_cast<std::size_t>(ne) * grid.nz(), 0.0);
    net.assign(grid.nz(), 0.0);
    const double r0 = grid.r_edge(0), area = grid.r_edge(nr) * grid.r_edge(nr) - r0 * r0;
    for (int iz = 0; iz < grid.nz(); ++iz) {
      double *row = &psi[static_cast<std::size_t>(iz) * ne];
      for (int ir = 1; ir <= nr; ++ir) {
        const double r1 = grid.r_edge(ir - 1), r2 = grid.r_edge(ir);
        row[ir] = row[ir - 1] + jz[grid.bin(ir - 1, iz)] * 0.5 * (r2 - r1) * (r2 + r1);
      }
      net[iz] = row[nr];
      for (int ir = 1; ir <= nr; ++ir) {
        const double r = grid.r_edge(ir);
        row[ir] -= net[iz] * (r * r - r0 * r0) / area;
      }
      row[nr] = 0.0;
    }
  }

  double mean_of(const std::vector<double> &v)
  {
    double s = 0.0;
    for (double x : v) s += x;
    return v.empty() ? kNaN : s / static_cast<double>(v.size());
  }

  double standard_error(const std::vector<double> &v)
  {
    const std::size_t n = v.size();
    if (n < 2) return kNaN;
    const double m = mean_of(v);
    double s = 0.0;
    for (double x : v) s += (x - m) * (x - m);
    return std::sqrt(s / static_cast<double>(n - 1) / static_cast<double>(n));
  }

  double lag1_autocorrelation(const std::vector<double> &v)
  {
    const std::size_t n = v.size();
    if (n < 3) return kNaN;
    const double m = mean_of(v);
    double c0 = 0.0, c1 = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      c0 += (v[i] - m) * (v[i] - m);
      if (i + 1 < n) c1 += (v[i] - m) * (v[i + 1] - m);
    }
    return c0 > 0.0 ? c1 / c0 : kNaN;
  }

  double order_of(double inner_down, double outer_down)
  {
    const double total = inner_down + outer_down;
    return total > 0.0 ? inner_down / total : kNaN;
  }

  std::string number(double x)
  {
    char text[32];
    std::snprintf(text, sizeof text, "%g", x);
    return text;
  }

}    // namespace

StreamFunction stream_function(const CylindricalGrid &grid, const std::vector<double> &jz)
{
  check_field(grid, jz, "stream_function");
  StreamFunction sf;
  sf.nr_edges = grid.nr() + 1;
  sf.nz = grid.nz();
  psi_of(grid, jz, sf.psi, sf.net);
  sf.error.assign(sf.psi.size(), 0.0);
  sf.net_error.assign(sf.net.size(), 0.0);
  return sf;
}

StreamFunction stream_function(const CylindricalGrid &grid,
                               const std::vector<std::vector<double>> &block_jz)
{
  if (block_jz.empty()) throw std::invalid_argument("stream_function: no blocks");
  for (const auto &jz : block_jz) check_field(grid, jz, "stream_function");
  StreamFunction sf;
  sf.nr_edges = grid.nr() + 1;
  sf.nz = grid.nz();
  const std::size_t n = static_cast<std::size_t>(sf.nr_edges) * sf.nz;
  const double nb = static_cast<double>(block_jz.size());
  std::vector<std::vector<double>> psi(block_jz.size()), net(block_jz.size());
  for (std::size_t b = 0; b < block_jz.size(); ++b) psi_of(grid, block_jz[b], psi[b], net[b]);
  // Two passes (mean, then squared deviations) so that a large mean does not
  // cancel the variance.
  auto moments = [&](const std::vector<std::vector<double>> &values, std::size_t size,
                     std::vector<double> &mean, std::vector<double> &error) {
    mean.assign(size, 0.0);
    for (const auto &v : values)
      for (std::size_t i = 0; i < size; ++i) mean[i] += v[i] / nb;
    if (values.size() < 2) {
      error.assign(size, kNaN);
      return;
    }
    error.assign(size, 0.0);
    for (const auto &v : values)
      for (std::size_t i = 0; i < size; ++i) error[i] += (v[i] - mean[i]) * (v[i] - mean[i]);
    for (std::size_t i = 0; i < size; ++i) error[i] = std::sqrt(error[i] / (nb - 1.0) / nb);
  };
  moments(psi, n, sf.psi, sf.error);
  moments(net, static_cast<std::size_t>(sf.nz), sf.net, sf.net_error);
  return sf;
}

const char *roll_class_name(RollClass roll_class)
{
  switch (roll_class) {
  case RollClass::Clockwise:
    return "clockwise";
  case RollClass::Counterclockwise:
    return "counterclockwise";
  case RollClass::Double:
    return "double";
  case RollClass::Unclear:
    break;
  }
  return "unclear";
}

const char *cell_kind_name(CellKind kind)
{
  switch (kind) {
  case CellKind::Roll:
    return "roll";
  case CellKind::Eddy:
    return "eddy";
  case CellKind::Cell:
    break;
  }
  return "cell";
}

const char *wall_verdict_name(WallVerdict verdict)
{
  switch (verdict) {
  case WallVerdict::Carries:
    return "carries";
  case WallVerdict::Free:
    return "free";
  case WallVerdict::Undecided:
    break;
  }
  return "undecided";
}

const CriterionKey *criterion_key(const std::string &name)
{
  for (const CriterionKey &key : kCriterionKeys)
    if (name == key.name) return &key;
  return nullptr;
}

std::string criterion_error(const RollCriterion &c)
{
  auto bad = [](const char *key, const char *rule, double value) {
    return std::string(key) + " must be " + rule + ", got " + number(value);
  };
  if (!(c.wall_band > 0.0) || !std::isfinite(c.wall_band))
    return bad("wall_band", "> 0 (grain diameters)", c.wall_band);
  if (!(c.bulk_fraction > 0.0 && c.bulk_fraction <= 1.0))
    return bad("bulk_fraction", "in (0, 1]", c.bulk_fraction);
  if (!(c.height_fraction > 0.0 && c.height_fraction <= 1.0))
    return bad("height_fraction", "in (0, 1]", c.height_fraction);
  if (!(c.flux_fraction >= 0.0 && c.flux_fraction < 1.0))
    return bad("flux_fraction", "in [0, 1)", c.flux_fraction);
  if (!(c.significance > 0.0) || !std::isfinite(c.significance))
    return bad("significance", "> 0", c.significance);
  if (!(c.cell_significance > 0.0) || !std::isfinite(c.cell_significance))
    return bad("cell_significance", "> 0", c.cell_significance);
  return "";
}

int wall_band_bins(const CylindricalGrid &grid, const RollCriterion &criterion, double diameter)
{
  const int band =
      std::max(1, static_cast<int>(std::lround(criterion.wall_band * diameter / grid.dr())));
  return 2 * band > grid.nr() ? 0 : band;
}

std::string criterion_error(const RollCriterion &criterion, const CylindricalGrid &grid,
                            double diameter)
{
  const std::string invalid = criterion_error(criterion);
  if (!invalid.empty()) return invalid;
  if (wall_band_bins(grid, criterion, diameter) == 0)
    return "wall_band " + number(criterion.wall_band) + " (grain diameters; " +
           number(std::max(1.0, std::round(criterion.wall_band * diameter / grid.dr()))) +
           " bins of " + number(grid.dr() / diameter) +
           " diameters) is wider than half the grid's radial range (" + std::to_string(grid.nr()) +
           " bins)";
  return "";
}

RollAnalysis analyse_rolls(const CylindricalGrid &grid, const RollInput &in,
                           const RollCriterion &criterion)
{
  if (!(in.diameter > 0.0)) throw std::invalid_argument("analyse_rolls: diameter must be > 0");
  const std::string invalid = criterion_error(criterion);
  if (!invalid.empty()) throw std::invalid_argument("roll criterion: " + invalid);
  check_field(grid, in.jz, "analyse_rolls");
  for (const auto &jz : in.block_jz) check_field(grid, jz, "analyse_rolls (block)");
  const std::size_t nbins = static_cast<std::size_t>(grid.nbins());
  if (in.reliable.size() != nbins || in.count.size() != nbins)
    throw std::invalid_argument("analyse_rolls: the reliability or count of " +
                                std::to_string(in.reliable.size()) + " / " +
                                std::to_string(in.count.size()) + " bins does not match the " +
                                std::to_string(nbins) + " bins of the grid");
  const int nr = grid.nr(), nz = grid.nz(), ne = nr + 1;
  const int band = wall_band_bins(grid, criterion, in.diameter);

  // psi of the window with the complete blocks' errors.
  StreamFunction sf = stream_function(grid, in.jz);
  const int nblocks = static_cast<int>(in.block_jz.size());
  if (nblocks >= 1) {
    const StreamFunction blocks = stream_function(grid, in.block_jz);
    sf.error = blocks.error;
    sf.net_error = blocks.net_error;
  } else {
    sf.error.assign(sf.psi.size(), kNaN);
    sf.net_error.assign(sf.net.size(), kNaN);
  }
  if (band == 0) {
    RollAnalysis none;
    none.criterion = criterion;
    none.skipped = criterion_error(criterion, grid, in.diameter);
    none.psi = std::move(sf);
    return none;
  }

  // Bins that can make a wall's row: reliable ones, and empty ones (no grain
  // in the window, such as the strip next to a wall that centre counting
  // leaves empty), whose flux is exactly 0 in every block. Cells take only
  // edges between two reliable bins: next to an empty bin psi holds nothing
  // but a share of the row's net flux.
  std::vector<bool> usable(nbins);
  for (std::size_t b = 0; b < nbins; ++b) usable[b] = in.reliable[b] || in.count[b] == 0.0;

  RollAnalysis out;
  out.criterion = criterion;
  const double k = criterion.significance;

  std::vector<std::vector<double>> block_psi(nblocks), block_net(nblocks);
  for (int b = 0; b < nblocks; ++b) psi_of(grid, in.block_jz[b], block_psi[b], block_net[b]);
  auto psi_at = [&](int edge, int iz) { return sf.psi[static_cast<std::size_t>(iz) * ne + edge]; };
  auto err_at = [&](int edge, int iz) {
    return sf.error[static_cast<std::size_t>(iz) * ne + edge];
  };
  auto known = [](double error) { return std::isfinite(error) && error > 0.0; };

  // The roll rows and, among them, the bulk rows.
  int first_row = 0;
  while (first_row < nz && grid.z_centre(first_row) < in.z_min) ++first_row;
  double total = 0.0;
  std::vector<double> row_count(nz, 0.0);
  for (int iz = 0; iz < nz; ++iz) {
    for (int ir = 0; ir < nr; ++ir) row_count[iz] += in.count[grid.bin(ir, iz)];
    total += row_count[iz];
  }
  double z_top = grid.z_edge(0);
  if (total > 0.0) {
    double below = 0.0;
    const double wanted = criterion.bulk_fraction * total;
    for (int iz = 0; iz < nz; ++iz) {
      if (below + row_count[iz] >= wanted) {
        z_top = grid.z_edge(iz) + grid.dz() * (wanted - below) / row_count[iz];
        break;
      }
      below += row_count[iz];
      z_top = grid.z_edge(iz + 1);
    }
  }
  std::vector<int> bulk;
  for (int iz = first_row; iz < nz && grid.z_centre(iz) <= z_top; ++iz) bulk.push_back(iz);
  out.bulk_rows = static_cast<int>(bulk.size());
  out.bulk_z_lo = first_row < nz ? grid.z_centre(first_row) : grid.z_edge(nz);
  out.bulk_z_top = z_top;

  // The walls' down-flux on the bulk rows, window and blocks.
  auto usable_bins = [&](int ir_from, int ir_to, int iz) {
    for (int ir = ir_from; ir <= ir_to; ++ir)
      if (!usable[grid.bin(ir, iz)]) return false;
    return true;
  };
  struct WallSetup {
    WallFlux *flux;
    int edge;
    double sign;
    int ir_from, ir_to;    // the bins that must be usable: the band and the one beyond
  };
  WallSetup walls[2] = {{&out.inner, band, -1.0, 0, band},
                        {&out.outer, nr - band, 1.0, nr - band - 1, nr - 1}};
  std::vector<int> wall_rows[2];
  for (int w = 0; w < 2; ++w) {
    WallFlux &f = *walls[w].flux;
    f.band_edge = walls[w].edge;
    f.flux.assign(nz, kNaN);
    f.flux_error.assign(nz, kNaN);
    f.state.assign(nz, 0);
    for (int iz : bulk) {
      if (!usable_bins(walls[w].ir_from, walls[w].ir_to, iz)) continue;
      wall_rows[w].push_back(iz);
      f.flux[iz] = walls[w].sign * psi_at(f.band_edge, iz);
      f.flux_error[iz] = err_at(f.band_edge, iz);
    }
    f.rows = static_cast<int>(wall_rows[w].size());
  }
  // Per block: the mean down-flux of each wall and the means of its
  // positive part (for the order parameter).
  std::vector<double> block_mean[2], block_down[2];
  for (int w = 0; w < 2; ++w) {
    block_mean[w].assign(nblocks, kNaN);
    block_down[w].assign(nblocks, kNaN);
    const WallSetup &s = walls[w];
    for (int b = 0; b < nblocks; ++b) {
      double sum = 0.0, down = 0.0;
      for (int iz : wall_rows[w]) {
        const double d = s.sign * block_psi[b][static_cast<std::size_t>(iz) * ne + s.edge];
        sum += d;
        down += std::max(d, 0.0);
      }
      if (!wall_rows[w].empty()) {
        block_mean[w][b] = sum / static_cast<double>(wall_rows[w].size());
        block_down[w][b] = down / static_cast<double>(wall_rows[w].size());
      }
    }
  }
  double window_down[2] = {kNaN, kNaN};
  for (int w = 0; w < 2; ++w) {
    WallFlux &f = *walls[w].flux;
    if (wall_rows[w].empty()) {
      f.mean_flux = f.mean_flux_error = kNaN;
      continue;
    }
    double sum = 0.0, down = 0.0;
    for (int iz : wall_rows[w]) {
      sum += f.flux[iz];
      down += std::max(f.flux[iz], 0.0);
    }
    f.mean_flux = sum / static_cast<double>(wall_rows[w].size());
    window_down[w] = down / static_cast<double>(wall_rows[w].size());
    f.mean_flux_error = standard_error(block_mean[w]);
  }

  // The flux threshold, each row's side of it, and the verdict on each wall:
  // whether at least height_fraction of its rows are above the threshold,
  // judged by resampling the blocks (bootstrap), so that rows too noisy to
  // decide one by one still count together, with their correlations.
  double largest = 0.0;
  for (const WallSetup &s : walls)
    if (std::isfinite(s.flux->mean_flux)) largest = std::max(largest, s.flux->mean_flux);
  out.flux_threshold = criterion.flux_fraction * largest;
  const double u = out.flux_threshold;
  int needed[2] = {0, 0};
  for (int w = 0; w < 2; ++w) {
    WallFlux &f = *walls[w].flux;
    for (int iz : wall_rows[w]) {
      f.state[iz] = f.flux[iz] > u ? 1 : -1;
      ++(f.flux[iz] > u ? f.down : f.up);
    }
    needed[w] = static_cast<int>(std::ceil(criterion.height_fraction * f.rows - 1e-9));
  }
  if (nblocks >= kVerdictBlocks) {
    // The same resamples for both walls, so that mirrored fields give
    // mirrored verdicts. A fixed seed and a portable generator: the same
    // data give the same verdicts everywhere.
    std::mt19937_64 rng(kBootstrapSeed);
    // Each wall row's block values, contiguous: D of row i in block b at
    // [i * nblocks + b].
    std::vector<double> values[2];
    for (int w = 0; w < 2; ++w)
      for (int iz : wall_rows[w])
        for (int b = 0; b < nblocks; ++b)
          values[w].push_back(walls[w].sign *
                              block_psi[b][static_cast<std::size_t>(iz) * ne + walls[w].edge]);
    std::vector<double> multiplicity(nblocks);
    int reached[2] = {0, 0};
    for (int replicate = 0; replicate < kBootstrapReplicates; ++replicate) {
      std::fill(multiplicity.begin(), multiplicity.end(), 0.0);
      for (int b = 0; b < nblocks; ++b)
        multiplicity[rng() % static_cast<std::uint64_t>(nblocks)] += 1.0 / nblocks;
      for (int w = 0; w < 2; ++w) {
        const int rows = static_cast<int>(wall_rows[w].size());
        int above = 0;
        for (int i = 0; i < rows; ++i) {
          const double *v = &values[w][static_cast<std::size_t>(i) * nblocks];
          double d = 0.0;
          for (int b = 0; b < nblocks; ++b) d += multiplicity[b] * v[b];
          if (d > u) ++above;
        }
        if (rows > 0 && above >= needed[w]) ++reached[w];
      }
    }
    // A verdict holds when all but a one-sided normal tail at
    // `significance` of the resamples agree with it.
    const double alpha = 0.5 * std::erfc(k / std::sqrt(2.0));
    for (int w = 0; w < 2; ++w) {
      WallFlux &f = *walls[w].flux;
      if (f.rows == 0) continue;
      f.confidence = static_cast<double>(reached[w]) / kBootstrapReplicates;
      if (f.confidence >= 1.0 - alpha)
        f.verdict = WallVerdict::Carries;
      else if (f.confidence <= alpha)
        f.verdict = WallVerdict::Free;
    }
  }

  // The cells: 4-connected regions of the roll rows' edges with one sign
  // beyond `significance` errors, on edges whose two bins are reliable.
  std::vector<int> label(static_cast<std::size_t>(ne) * nz, -1);
  auto member = [&](int edge, int iz) {
    if (edge < 1 || edge > nr - 1 || iz < first_row || iz >= nz) return 0;
    if (!in.reliable[grid.bin(edge - 1, iz)] || !in.reliable[grid.bin(edge, iz)]) return 0;
    const double p = psi_at(edge, iz), e = err_at(edge, iz);
    if (!known(e) || std::fabs(p) <= k * e) return 0;
    return p > 0.0 ? 1 : -1;
  };
  std::vector<RollCell> cells;
  std::vector<int> stack;
  for (int iz = first_row; iz < nz; ++iz)
    for (int edge = 1; edge < nr; ++edge) {
      const int sign = member(edge, iz);
      const std::size_t at = static_cast<std::size_t>(iz) * ne + edge;
      if (sign == 0 || label[at] >= 0) continue;
      const int id = static_cast<int>(cells.size());
      RollCell cell;
      cell.sign = sign;
      std::vector<bool> rows_reached(nz, false);
      double weight = 0.0, best = -1.0;
      cell.r_min = cell.z_min = HUGE_VAL;
      cell.r_max = cell.z_max = -HUGE_VAL;
      label[at] = id;
      stack.assign(1, static_cast<int>(at));
      while (!stack.empty()) {
        const int i = stack.back();
        stack.pop_back();
        ++cell.edges;
        const int e = i % ne, z = i / ne;
        const double p = psi_at(e, z), r = grid.r_edge(e), h = grid.z_centre(z);
        if (std::fabs(p) > best) {
          best = std::fabs(p);
          cell.psi = p;
          cell.error = err_at(e, z);
          cell.r = r;
          cell.z = h;
        }
        weight += std::fabs(p);
        cell.r_centre += std::fabs(p) * r;
        cell.z_centre += std::fabs(p) * h;
        cell.r_min = std::min(cell.r_min, r);
        cell.r_max = std::max(cell.r_max, r);
        cell.z_min = std::min(cell.z_min, h);
        cell.z_max = std::max(cell.z_max, h);
        rows_reached[z] = true;
        if (e <= band) cell.touches_inner = true;
        if (e >= nr - band) cell.touches_outer = true;
        // The lowest roll rows, within a grain diameter of the first.
        if (h <= grid.z_centre(first_row) + in.diameter + 1e-9 * grid.dz())
          cell.touches_base = true;
        const int next[4][2] = {{e - 1, z}, {e + 1, z}, {e, z - 1}, {e, z + 1}};
        for (const auto &n : next) {
          if (member(n[0], n[1]) != sign) continue;
          const std::size_t j = static_cast<std::size_t>(n[1]) * ne + n[0];
          if (label[j] >= 0) continue;
          label[j] = id;
          stack.push_back(static_cast<int>(j));
        }
      }
      cell.r_centre /= weight;
      cell.z_centre /= weight;
      int reached = 0;
      for (int row : bulk) reached += rows_reached[row] ? 1 : 0;
      cell.height_share = bulk.empty() ? 0.0 : static_cast<double>(reached) / bulk.size();
      cells.push_back(cell);
    }

  // The roll cells: for a wall that carries, the cell of the wall's sense
  // (counterclockwise at the inner wall, clockwise at the outer) holding most
  // of the band edges of its down rows.
  int roll_cell[2] = {-1, -1};
  for (int w = 0; w < 2; ++w) {
    const WallFlux &f = *walls[w].flux;
    if (f.verdict != WallVerdict::Carries) continue;
    const int sign = w == 0 ? -1 : 1;
    std::vector<int> votes(cells.size(), 0);
    for (int iz : wall_rows[w]) {
      if (f.state[iz] != 1) continue;
      const int id = label[static_cast<std::size_t>(iz) * ne + f.band_edge];
      if (id >= 0 && cells[id].sign == sign) ++votes[id];
    }
    int best = -1;
    for (std::size_t id = 0; id < cells.size(); ++id)
      if (votes[id] > 0 &&
          (best < 0 || votes[id] > votes[best] ||
           (votes[id] == votes[best] && std::fabs(cells[id].psi) > std::fabs(cells[best].psi))))
        best = static_cast<int>(id);
    roll_cell[w] = best;
  }
  for (std::size_t id = 0; id < cells.size(); ++id) {
    RollCell &c = cells[id];
    if (static_cast<int>(id) == roll_cell[0] || static_cast<int>(id) == roll_cell[1])
      c.kind = CellKind::Roll;
    else if (c.touches_base && (c.touches_inner || c.touches_outer) &&
             c.height_share < criterion.height_fraction)
      c.kind = CellKind::Eddy;
    else
      c.kind = CellKind::Cell;
  }

  // The extremes of psi over the cell edges (significant or not).
  int extreme[2] = {-1, -1};
  for (int iz = first_row; iz < nz; ++iz)
    for (int edge = 1; edge < nr; ++edge) {
      if (!in.reliable[grid.bin(edge - 1, iz)] || !in.reliable[grid.bin(edge, iz)]) continue;
      const int i = iz * ne + edge;
      if (extreme[0] < 0 || sf.psi[i] > sf.psi[extreme[0]]) extreme[0] = i;
      if (extreme[1] < 0 || sf.psi[i] < sf.psi[extreme[1]]) extreme[1] = i;
    }
  for (int s = 0; s < 2; ++s) {
    RollCell &c = s == 0 ? out.positive : out.negative;
    c.sign = s == 0 ? 1 : -1;
    if (extreme[s] < 0) continue;
    c.psi = sf.psi[extreme[s]];
    c.error = sf.error[extreme[s]];
    c.r = c.r_min = c.r_max = c.r_centre = grid.r_edge(extreme[s] % ne);
    c.z = c.z_min = c.z_max = c.z_centre = grid.z_centre(extreme[s] / ne);
    c.edges = 1;
  }

  // The class, from the walls. A roll's strength is its cell's extreme, or,
  // when its rows are too weak to make a cell one by one, the window's
  // extreme of its sense.
  const WallVerdict vi = out.inner.verdict, vo = out.outer.verdict;
  auto roll_of = [&](int w) {
    if (roll_cell[w] >= 0) return cells[roll_cell[w]];
    return w == 0 ? out.negative : out.positive;
  };
  if (vi == WallVerdict::Carries && vo == WallVerdict::Carries) {
    out.roll_class = RollClass::Double;
    const RollCell a = roll_of(0), b = roll_of(1);
    const RollCell &weaker = std::fabs(a.psi) < std::fabs(b.psi) ? a : b;
    out.strength = std::fabs(weaker.psi);
    out.strength_error = weaker.error;
  } else if (vo == WallVerdict::Carries && vi == WallVerdict::Free) {
    out.roll_class = RollClass::Clockwise;
    out.strength = roll_of(1).psi;
    out.strength_error = roll_of(1).error;
  } else if (vi == WallVerdict::Carries && vo == WallVerdict::Free) {
    out.roll_class = RollClass::Counterclockwise;
    out.strength = roll_of(0).psi;
    out.strength_error = roll_of(0).error;
  }

  // Listed cells, most significant first.
  for (const RollCell &c : cells)
    if (c.kind == CellKind::Roll ||
        (known(c.error) && std::fabs(c.psi) > criterion.cell_significance * c.error))
      out.cells.push_back(c);
  std::stable_sort(out.cells.begin(), out.cells.end(), [](const RollCell &a, const RollCell &b) {
    return std::fabs(a.psi) / a.error > std::fabs(b.psi) / b.error;
  });

  // The order parameter and its jackknife error.
  out.order = order_of(window_down[0], window_down[1]);
  if (nblocks >= 2 && !wall_rows[0].empty() && !wall_rows[1].empty()) {
    std::vector<double> leave_one_out(nblocks);
    std::vector<double> row_sum[2];
    for (int w = 0; w < 2; ++w) {
      row_sum[w].assign(nz, 0.0);
      for (int b = 0; b < nblocks; ++b)
        for (int iz : wall_rows[w])
          row_sum[w][iz] +=
              walls[w].sign * block_psi[b][static_cast<std::size_t>(iz) * ne + walls[w].edge];
    }
    bool finite = true;
    for (int j = 0; j < nblocks; ++j) {
      double down[2];
      for (int w = 0; w < 2; ++w) {
        double d = 0.0;
        for (int iz : wall_rows[w]) {
          const double value =
              (row_sum[w][iz] -
               walls[w].sign * block_psi[j][static_cast<std::size_t>(iz) * ne + walls[w].edge]) /
              (nblocks - 1);
          d += std::max(value, 0.0);
        }
        down[w] = d / static_cast<double>(wall_rows[w].size());
      }
      leave_one_out[j] = order_of(down[0], down[1]);
      finite = finite && std::isfinite(leave_one_out[j]);
    }
    if (finite) {
      const double m = mean_of(leave_one_out);
      double s = 0.0;
      for (double x : leave_one_out) s += (x - m) * (x - m);
      out.order_error = std::sqrt(s * (nblocks - 1) / nblocks);
    }
  }

  // The block series.
  out.blocks.resize(nblocks);
  std::vector<double> series[3];
  for (int b = 0; b < nblocks; ++b) {
    BlockRolls &r = out.blocks[b];
    r.psi_positive = extreme[0] >= 0 ? block_psi[b][extreme[0]] : kNaN;
    r.psi_negative = extreme[1] >= 0 ? block_psi[b][extreme[1]] : kNaN;
    r.inner_flux = block_mean[0][b];
    r.outer_flux = block_mean[1][b];
    r.order = order_of(block_down[0][b], block_down[1][b]);
    series[0].push_back(r.psi_positive);
    series[1].push_back(r.psi_negative);
    if (std::isfinite(r.order)) series[2].push_back(r.order);
  }
  for (int s = 0; s < 3; ++s) out.autocorrelation[s] = lag1_autocorrelation(series[s]);

  // Up-flow: the column with the largest vertical flux over the roll rows.
  int best = 0;
  double best_flux = -HUGE_VAL;
  for (int ir = 0; ir < nr; ++ir) {
    double flux = 0.0;
    for (int iz = first_row; iz < nz; ++iz) flux += in.jz[grid.bin(ir, iz)] * grid.dz();
    if (flux > best_flux) {
      best_flux = flux;
      best = ir;
    }
  }
  out.upflow_radius = grid.r_centre(best);
  out.psi = std::move(sf);
  return out;
}

}    // namespace annulus
