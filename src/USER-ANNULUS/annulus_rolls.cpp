#include "annulus_rolls.h"

#include <algorithm>
#include <array>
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

namespace {

  // The steps of analyse_rolls. psi fields are indexed [iz * ne + edge]
  // (ne = nr + 1 radial edges).

  bool known(double error)
  {
    return std::isfinite(error) && error > 0.0;
  }

  void check_roll_input(const CylindricalGrid &grid, const RollInput &in,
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
  }

  // psi of the window with the complete blocks' errors (NaN without blocks).
  StreamFunction window_stream_function(const CylindricalGrid &grid, const RollInput &in)
  {
    StreamFunction sf = stream_function(grid, in.jz);
    if (!in.block_jz.empty()) {
      const StreamFunction blocks = stream_function(grid, in.block_jz);
      sf.error = blocks.error;
      sf.net_error = blocks.net_error;
    } else {
      sf.error.assign(sf.psi.size(), kNaN);
      sf.net_error.assign(sf.net.size(), kNaN);
    }
    return sf;
  }

  // The roll rows (from the first whose centre is at z_min or above) and,
  // among them, the bulk rows: those below the height under which
  // bulk_fraction of the grains are.
  struct RollRows {
    int first = 0;
    std::vector<int> bulk;
    double z_top = 0.0;
  };

  RollRows roll_rows(const CylindricalGrid &grid, const RollInput &in,
                     const RollCriterion &criterion)
  {
    const int nr = grid.nr(), nz = grid.nz();
    RollRows rows;
    while (rows.first < nz && grid.z_centre(rows.first) < in.z_min) ++rows.first;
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
    for (int iz = rows.first; iz < nz && grid.z_centre(iz) <= z_top; ++iz) rows.bulk.push_back(iz);
    rows.z_top = z_top;
    return rows;
  }

  // One wall's side of the analysis: its band edge and sense, the bulk rows
  // it is judged on, and its mean down-fluxes.
  struct WallSide {
    WallSide(WallFlux *flux, int edge, double sign, int ir_from, int ir_to) :
        flux(flux), edge(edge), sign(sign), ir_from(ir_from), ir_to(ir_to)
    {}
    WallFlux *flux;
    int edge;
    double sign;
    int ir_from, ir_to;    // the bins that must be usable: the band and the one beyond
    std::vector<int> rows;
    // Per block: the mean down-flux and the mean of its positive part (for
    // the order parameter); the latter of the window.
    std::vector<double> block_mean, block_down;
    double window_down = kNaN;

    // The down-flux of row iz in the psi field `psi`.
    double down_flux(const std::vector<double> &psi, int ne, int iz) const
    {
      return sign * psi[static_cast<std::size_t>(iz) * ne + edge];
    }
  };

  // The wall's down-flux on the bulk rows whose bins are usable, window and
  // blocks.
  void measure_wall(WallSide &w, const CylindricalGrid &grid, const std::vector<bool> &usable,
                    const std::vector<int> &bulk, const StreamFunction &sf,
                    const std::vector<std::vector<double>> &block_psi)
  {
    const int nz = grid.nz(), ne = grid.nr() + 1;
    const int nblocks = static_cast<int>(block_psi.size());
    auto usable_bins = [&](int iz) {
      for (int ir = w.ir_from; ir <= w.ir_to; ++ir)
        if (!usable[grid.bin(ir, iz)]) return false;
      return true;
    };
    WallFlux &f = *w.flux;
    f.band_edge = w.edge;
    f.flux.assign(nz, kNaN);
    f.flux_error.assign(nz, kNaN);
    f.state.assign(nz, 0);
    for (int iz : bulk) {
      if (!usable_bins(iz)) continue;
      w.rows.push_back(iz);
      f.flux[iz] = w.down_flux(sf.psi, ne, iz);
      f.flux_error[iz] = sf.error[static_cast<std::size_t>(iz) * ne + f.band_edge];
    }
    f.rows = static_cast<int>(w.rows.size());

    w.block_mean.assign(nblocks, kNaN);
    w.block_down.assign(nblocks, kNaN);
    for (int b = 0; b < nblocks; ++b) {
      double sum = 0.0, down = 0.0;
      for (int iz : w.rows) {
        const double d = w.down_flux(block_psi[b], ne, iz);
        sum += d;
        down += std::max(d, 0.0);
      }
      if (!w.rows.empty()) {
        w.block_mean[b] = sum / static_cast<double>(w.rows.size());
        w.block_down[b] = down / static_cast<double>(w.rows.size());
      }
    }

    if (w.rows.empty()) {
      f.mean_flux = f.mean_flux_error = kNaN;
      return;
    }
    double sum = 0.0, down = 0.0;
    for (int iz : w.rows) {
      sum += f.flux[iz];
      down += std::max(f.flux[iz], 0.0);
    }
    f.mean_flux = sum / static_cast<double>(w.rows.size());
    w.window_down = down / static_cast<double>(w.rows.size());
    f.mean_flux_error = standard_error(w.block_mean);
  }

  // The flux threshold, each row's side of it, and the verdict on each wall:
  // whether at least height_fraction of its rows are above the threshold,
  // judged by resampling the blocks (bootstrap), so that rows too noisy to
  // decide one by one still count together, with their correlations.
  void judge_walls(WallSide (&walls)[2], const std::vector<std::vector<double>> &block_psi, int ne,
                   const RollCriterion &criterion, RollAnalysis &out)
  {
    const int nblocks = static_cast<int>(block_psi.size());
    double largest = 0.0;
    for (const WallSide &s : walls)
      if (std::isfinite(s.flux->mean_flux)) largest = std::max(largest, s.flux->mean_flux);
    out.flux_threshold = criterion.flux_fraction * largest;
    const double u = out.flux_threshold;
    int needed[2] = {0, 0};
    for (int w = 0; w < 2; ++w) {
      WallFlux &f = *walls[w].flux;
      for (int iz : walls[w].rows) {
        f.state[iz] = f.flux[iz] > u ? 1 : -1;
        ++(f.flux[iz] > u ? f.down : f.up);
      }
      needed[w] = static_cast<int>(std::ceil(criterion.height_fraction * f.rows - 1e-9));
    }
    if (nblocks < kVerdictBlocks) return;
    // The same resamples for both walls, so that mirrored fields give
    // mirrored verdicts. A fixed seed and a portable generator: the same
    // data give the same verdicts everywhere.
    std::mt19937_64 rng(kBootstrapSeed);
    // Each wall row's block values, contiguous: D of row i in block b at
    // [i * nblocks + b].
    std::vector<double> values[2];
    for (int w = 0; w < 2; ++w)
      for (int iz : walls[w].rows)
        for (int b = 0; b < nblocks; ++b)
          values[w].push_back(walls[w].down_flux(block_psi[b], ne, iz));
    std::vector<double> multiplicity(nblocks);
    int reached[2] = {0, 0};
    for (int replicate = 0; replicate < kBootstrapReplicates; ++replicate) {
      std::fill(multiplicity.begin(), multiplicity.end(), 0.0);
      for (int b = 0; b < nblocks; ++b)
        multiplicity[rng() % static_cast<std::uint64_t>(nblocks)] += 1.0 / nblocks;
      for (int w = 0; w < 2; ++w) {
        const int rows = static_cast<int>(walls[w].rows.size());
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
    const double alpha = 0.5 * std::erfc(criterion.significance / std::sqrt(2.0));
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

  // The cells and the edge each belongs to (-1: none).
  struct CellMap {
    std::vector<int> label;
    std::vector<RollCell> cells;
  };

  // The cells: 4-connected regions of the roll rows' edges with one sign
  // beyond `significance` errors, on edges whose two bins are reliable.
  CellMap find_cells(const CylindricalGrid &grid, const RollInput &in, const StreamFunction &sf,
                     int band, const RollRows &rows, double significance)
  {
    const int nr = grid.nr(), nz = grid.nz(), ne = nr + 1;
    const int first_row = rows.first;
    const std::vector<int> &bulk = rows.bulk;
    const double k = significance;
    auto psi_at = [&](int edge, int iz) {
      return sf.psi[static_cast<std::size_t>(iz) * ne + edge];
    };
    auto err_at = [&](int edge, int iz) {
      return sf.error[static_cast<std::size_t>(iz) * ne + edge];
    };
    CellMap map;
    std::vector<int> &label = map.label;
    std::vector<RollCell> &cells = map.cells;
    label.assign(static_cast<std::size_t>(ne) * nz, -1);
    auto member = [&](int edge, int iz) {
      if (edge < 1 || edge > nr - 1 || iz < first_row || iz >= nz) return 0;
      if (!in.reliable[grid.bin(edge - 1, iz)] || !in.reliable[grid.bin(edge, iz)]) return 0;
      const double p = psi_at(edge, iz), e = err_at(edge, iz);
      if (!known(e) || std::fabs(p) <= k * e) return 0;
      return p > 0.0 ? 1 : -1;
    };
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
    return map;
  }

  // The roll cells: for a wall that carries, the cell of the wall's sense
  // (counterclockwise at the inner wall, clockwise at the outer) holding most
  // of the band edges of its down rows; -1 for none.
  std::array<int, 2> roll_cells(const WallSide (&walls)[2], const CellMap &map, int ne)
  {
    const std::vector<RollCell> &cells = map.cells;
    std::array<int, 2> roll_cell = {-1, -1};
    for (int w = 0; w < 2; ++w) {
      const WallFlux &f = *walls[w].flux;
      if (f.verdict != WallVerdict::Carries) continue;
      const int sign = w == 0 ? -1 : 1;
      std::vector<int> votes(cells.size(), 0);
      for (int iz : walls[w].rows) {
        if (f.state[iz] != 1) continue;
        const int id = map.label[static_cast<std::size_t>(iz) * ne + f.band_edge];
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
    return roll_cell;
  }

  // Each cell's kind: a roll cell, an eddy (a low cell in a corner of the
  // base and a wall), or another cell.
  void name_cells(std::vector<RollCell> &cells, const std::array<int, 2> &roll_cell,
                  const RollCriterion &criterion)
  {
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
  }

  // The extremes of psi over the cell edges (significant or not), as
  // out.positive and out.negative; their edges (-1: none).
  std::array<int, 2> psi_extremes(const CylindricalGrid &grid, const RollInput &in,
                                  const StreamFunction &sf, int first_row, RollAnalysis &out)
  {
    const int nr = grid.nr(), nz = grid.nz(), ne = nr + 1;
    std::array<int, 2> extreme = {-1, -1};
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
    return extreme;
  }

  // The class, from the walls. A roll's strength is its cell's extreme, or,
  // when its rows are too weak to make a cell one by one, the window's
  // extreme of its sense.
  void classify(const std::vector<RollCell> &cells, const std::array<int, 2> &roll_cell,
                RollAnalysis &out)
  {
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
  }

  // Listed cells, most significant first.
  void list_cells(const std::vector<RollCell> &cells, const RollCriterion &criterion,
                  RollAnalysis &out)
  {
    for (const RollCell &c : cells)
      if (c.kind == CellKind::Roll ||
          (known(c.error) && std::fabs(c.psi) > criterion.cell_significance * c.error))
        out.cells.push_back(c);
    std::stable_sort(out.cells.begin(), out.cells.end(), [](const RollCell &a, const RollCell &b) {
      return std::fabs(a.psi) / a.error > std::fabs(b.psi) / b.error;
    });
  }

  // The jackknife error of the order parameter (NaN without two blocks or a
  // wall's rows, or with a leave-one-out value undefined).
  double order_error(const WallSide (&walls)[2], const std::vector<std::vector<double>> &block_psi,
                     int ne, int nz)
  {
    const int nblocks = static_cast<int>(block_psi.size());
    if (nblocks < 2 || walls[0].rows.empty() || walls[1].rows.empty()) return kNaN;
    std::vector<double> leave_one_out(nblocks);
    std::vector<double> row_sum[2];
    for (int w = 0; w < 2; ++w) {
      row_sum[w].assign(nz, 0.0);
      for (int b = 0; b < nblocks; ++b)
        for (int iz : walls[w].rows) row_sum[w][iz] += walls[w].down_flux(block_psi[b], ne, iz);
    }
    for (int j = 0; j < nblocks; ++j) {
      double down[2];
      for (int w = 0; w < 2; ++w) {
        double d = 0.0;
        for (int iz : walls[w].rows) {
          const double value =
              (row_sum[w][iz] - walls[w].down_flux(block_psi[j], ne, iz)) / (nblocks - 1);
          d += std::max(value, 0.0);
        }
        down[w] = d / static_cast<double>(walls[w].rows.size());
      }
      leave_one_out[j] = order_of(down[0], down[1]);
      if (!std::isfinite(leave_one_out[j])) return kNaN;
    }
    const double m = mean_of(leave_one_out);
    double s = 0.0;
    for (double x : leave_one_out) s += (x - m) * (x - m);
    return std::sqrt(s * (nblocks - 1) / nblocks);
  }

  // The block series and their lag-1 autocorrelations.
  void block_series(const WallSide (&walls)[2], const std::vector<std::vector<double>> &block_psi,
                    const std::array<int, 2> &extreme, RollAnalysis &out)
  {
    const int nblocks = static_cast<int>(block_psi.size());
    out.blocks.resize(nblocks);
    std::vector<double> series[3];
    for (int b = 0; b < nblocks; ++b) {
      BlockRolls &r = out.blocks[b];
      r.psi_positive = extreme[0] >= 0 ? block_psi[b][extreme[0]] : kNaN;
      r.psi_negative = extreme[1] >= 0 ? block_psi[b][extreme[1]] : kNaN;
      r.inner_flux = walls[0].block_mean[b];
      r.outer_flux = walls[1].block_mean[b];
      r.order = order_of(walls[0].block_down[b], walls[1].block_down[b]);
      series[0].push_back(r.psi_positive);
      series[1].push_back(r.psi_negative);
      if (std::isfinite(r.order)) series[2].push_back(r.order);
    }
    for (int s = 0; s < 3; ++s) out.autocorrelation[s] = lag1_autocorrelation(series[s]);
  }

  // Up-flow: the column with the largest vertical flux over the roll rows.
  double upflow_radius(const CylindricalGrid &grid, const RollInput &in, int first_row)
  {
    int best = 0;
    double best_flux = -HUGE_VAL;
    for (int ir = 0; ir < grid.nr(); ++ir) {
      double flux = 0.0;
      for (int iz = first_row; iz < grid.nz(); ++iz) flux += in.jz[grid.bin(ir, iz)] * grid.dz();
      if (flux > best_flux) {
        best_flux = flux;
        best = ir;
      }
    }
    return grid.r_centre(best);
  }

}    // namespace

RollAnalysis analyse_rolls(const CylindricalGrid &grid, const RollInput &in,
                           const RollCriterion &criterion)
{
  check_roll_input(grid, in, criterion);
  const int nr = grid.nr(), nz = grid.nz(), ne = nr + 1;
  const int band = wall_band_bins(grid, criterion, in.diameter);
  StreamFunction sf = window_stream_function(grid, in);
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
  const std::size_t nbins = static_cast<std::size_t>(grid.nbins());
  std::vector<bool> usable(nbins);
  for (std::size_t b = 0; b < nbins; ++b) usable[b] = in.reliable[b] || in.count[b] == 0.0;

  RollAnalysis out;
  out.criterion = criterion;
  const int nblocks = static_cast<int>(in.block_jz.size());
  std::vector<std::vector<double>> block_psi(nblocks), block_net(nblocks);
  for (int b = 0; b < nblocks; ++b) psi_of(grid, in.block_jz[b], block_psi[b], block_net[b]);

  const RollRows rows = roll_rows(grid, in, criterion);
  out.bulk_rows = static_cast<int>(rows.bulk.size());
  out.bulk_z_lo = rows.first < nz ? grid.z_centre(rows.first) : grid.z_edge(nz);
  out.bulk_z_top = rows.z_top;

  WallSide walls[2] = {WallSide(&out.inner, band, -1.0, 0, band),
                       WallSide(&out.outer, nr - band, 1.0, nr - band - 1, nr - 1)};
  for (WallSide &w : walls) measure_wall(w, grid, usable, rows.bulk, sf, block_psi);
  judge_walls(walls, block_psi, ne, criterion, out);

  CellMap map = find_cells(grid, in, sf, band, rows, criterion.significance);
  const std::array<int, 2> roll_cell = roll_cells(walls, map, ne);
  name_cells(map.cells, roll_cell, criterion);
  const std::array<int, 2> extreme = psi_extremes(grid, in, sf, rows.first, out);
  classify(map.cells, roll_cell, out);
  list_cells(map.cells, criterion, out);

  out.order = order_of(walls[0].window_down, walls[1].window_down);
  out.order_error = order_error(walls, block_psi, ne, nz);
  block_series(walls, block_psi, extreme, out);
  out.upflow_radius = upflow_radius(grid, in, rows.first);
  out.psi = std::move(sf);
  return out;
}

}    // namespace annulus
