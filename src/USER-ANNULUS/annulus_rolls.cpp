#include "annulus_rolls.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace annulus {

namespace {

  void check_field(const CylindricalGrid &grid, const std::vector<double> &jz, const char *what)
  {
    if (jz.size() != static_cast<std::size_t>(grid.nbins()))
      throw std::invalid_argument(std::string(what) + ": j_z has " + std::to_string(jz.size()) +
                                  " values, the grid " + std::to_string(grid.nbins()) + " bins");
  }

  // psi on the radial edges of every row, accumulated into `out` (which has
  // (nr + 1) * nz entries): out += scale * psi(jz).
  void accumulate_psi(const CylindricalGrid &grid, const std::vector<double> &jz, double scale,
                      std::vector<double> &out)
  {
    const int nr = grid.nr(), ne = nr + 1;
    for (int iz = 0; iz < grid.nz(); ++iz) {
      double psi = 0.0;
      for (int ir = 0; ir <= nr; ++ir) {
        if (ir > 0) {
          const double r1 = grid.r_edge(ir - 1), r2 = grid.r_edge(ir);
          psi += jz[grid.bin(ir - 1, iz)] * 0.5 * (r2 - r1) * (r2 + r1);
        }
        out[iz * ne + ir] += scale * psi;
      }
    }
  }

  bool significant(double value, double error, double significance)
  {
    return std::isfinite(error) && error > 0.0 && value > significance * error;
  }

}    // namespace

StreamFunction stream_function(const CylindricalGrid &grid, const std::vector<double> &jz)
{
  check_field(grid, jz, "stream_function");
  StreamFunction sf;
  sf.nr_edges = grid.nr() + 1;
  sf.nz = grid.nz();
  sf.psi.assign(static_cast<std::size_t>(sf.nr_edges) * sf.nz, 0.0);
  sf.error.assign(sf.psi.size(), 0.0);
  accumulate_psi(grid, jz, 1.0, sf.psi);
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
  // Two passes (mean, then squared deviations) so that a large mean does not
  // cancel the variance.
  sf.psi.assign(n, 0.0);
  for (const auto &jz : block_jz) accumulate_psi(grid, jz, 1.0 / nb, sf.psi);
  if (block_jz.size() < 2) {
    sf.error.assign(n, std::numeric_limits<double>::quiet_NaN());
    return sf;
  }
  sf.error.assign(n, 0.0);
  std::vector<double> block(n);
  for (const auto &jz : block_jz) {
    block.assign(n, 0.0);
    accumulate_psi(grid, jz, 1.0, block);
    for (std::size_t i = 0; i < n; ++i) {
      const double d = block[i] - sf.psi[i];
      sf.error[i] += d * d;
    }
  }
  for (std::size_t i = 0; i < n; ++i) sf.error[i] = std::sqrt(sf.error[i] / (nb - 1.0) / nb);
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

RollClassification classify_rolls(const CylindricalGrid &grid, const StreamFunction &psi,
                                  const std::vector<double> &jz, double significance,
                                  const std::vector<bool> &usable)
{
  check_field(grid, jz, "classify_rolls");
  const int nr = grid.nr(), nz = grid.nz(), ne = nr + 1;
  const std::size_t n = static_cast<std::size_t>(ne) * nz;
  if (psi.nr_edges != ne || psi.nz != nz || psi.psi.size() != n || psi.error.size() != n)
    throw std::invalid_argument("classify_rolls: the stream function does not match the grid");
  if (!usable.empty() && usable.size() != static_cast<std::size_t>(grid.nbins()))
    throw std::invalid_argument("classify_rolls: usable has " + std::to_string(usable.size()) +
                                " flags, the grid " + std::to_string(grid.nbins()) + " bins");

  RollClassification out;
  out.significance = significance;

  // The extreme point of each sign; it counts when it is significant. (Taking
  // the most significant point instead would test every point and multiply
  // the false rolls of noise several times.)
  auto find_cell = [&](double sign, RollCell &cell) {
    int extreme = -1;
    for (int iz = 0; iz < nz; ++iz)
      for (int ir = 1; ir < nr; ++ir) {
        if (!usable.empty() && !(usable[grid.bin(ir - 1, iz)] && usable[grid.bin(ir, iz)]))
          continue;
        const int i = iz * ne + ir;
        if (extreme < 0 || sign * psi.psi[i] > sign * psi.psi[extreme]) extreme = i;
      }
    if (extreme < 0) return;
    cell.psi = psi.psi[extreme];
    cell.error = psi.error[extreme];
    cell.r = grid.r_edge(extreme % ne);
    cell.z = grid.z_centre(extreme / ne);
    cell.significant = significant(sign * cell.psi, cell.error, significance);
  };
  find_cell(1.0, out.positive);
  find_cell(-1.0, out.negative);

  const bool p = out.positive.significant, m = out.negative.significant;
  if (p && !m) {
    out.roll_class = RollClass::Clockwise;
    out.strength = out.positive.psi;
    out.strength_error = out.positive.error;
  } else if (m && !p) {
    out.roll_class = RollClass::Counterclockwise;
    out.strength = out.negative.psi;
    out.strength_error = out.negative.error;
  } else if (p && m && out.negative.r < out.positive.r) {
    out.roll_class = RollClass::Double;
    const RollCell &weaker = out.positive.psi < -out.negative.psi ? out.positive : out.negative;
    out.strength = std::fabs(weaker.psi);
    out.strength_error = weaker.error;
  }

  // Up-flow: the column with the largest vertical flux.
  int best = 0;
  double best_flux = -std::numeric_limits<double>::infinity();
  for (int ir = 0; ir < nr; ++ir) {
    double flux = 0.0;
    for (int iz = 0; iz < nz; ++iz) flux += jz[grid.bin(ir, iz)] * grid.dz();
    if (flux > best_flux) {
      best_flux = flux;
      best = ir;
    }
  }
  out.upflow_radius = grid.r_centre(best);
  return out;
}

}    // namespace annulus
