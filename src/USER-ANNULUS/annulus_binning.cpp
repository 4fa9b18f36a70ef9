#include "annulus_binning.h"

#include "annulus_quadrature.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

namespace annulus {

namespace {
  constexpr double kPi = 3.14159265358979323846264338327950288;

  // Overlap volumes use a 16-point rule (12 points reach only 7e-10).
  constexpr int kGaussPoints = 16;

  const GaussLegendre &gauss_rule()
  {
    static const GaussLegendre rule = gauss_legendre(kGaussPoints);
    return rule;
  }

  // Area of the circular segment of a circle of radius r cut off by a chord
  // of half length c at signed distance x from the centre (x^2 + c^2 = r^2):
  // r^2 (theta - sin(theta) cos(theta)) = r^2 theta - c x with the half-angle
  // theta = atan2(c, x). For a thin segment the two terms cancel to a
  // relative error ~1e-16 / theta^2 of the result, i.e. ~1e-16 r^2 absolute.
  double segment_area(double r, double x, double c)
  {
    return r * r * std::atan2(c, x) - c * x;
  }

  // Polar angle of the point at height s on a sphere of radius a, measured
  // from the upward pole: s = a cos(phi), slice radius rho = a sin(phi).
  double polar_angle(double s, double a)
  {
    return std::atan2(std::sqrt(std::max(0.0, (a - s) * (a + s))), s);
  }

  // Integral over the heights between the polar angles phi1 < phi2 of the area
  // of the slice disk (radius a sin(phi), centre at distance d from the axis)
  // inside the circle of radius re about the axis, where the slice circle
  // crosses the edge circle (the lens regime): ds = -a sin(phi) dphi. The polar
  // angle keeps the integrand analytic at the poles (where rho(s) has a square
  // root). At the tangency angles that end the lens regime the integrand goes
  // like the distance to the power 3/2, and a z edge may cut the interval just
  // beside one, so at both ends phi = phi1 + h t^2 (3 - 2 t), h = phi2 - phi1,
  // maps t in [0, 1] onto the interval with a Jacobian 6 h t (1 - t) that
  // makes the integrand smooth in t (a power 4 of the distance to the kink).
  double lens_integral(double phi1, double phi2, double a, double d, double re)
  {
    const GaussLegendre &g = gauss_rule();
    const double h = phi2 - phi1;
    double sum = 0.0;
    for (int i = 0; i < kGaussPoints; ++i) {
      const double t = g.node[i];
      const double rho = a * std::sin(phi1 + h * t * t * (3.0 - 2.0 * t));
      sum += g.weight[i] * 6.0 * t * (1.0 - t) * rho * disk_intersection_area(rho, d, re);
    }
    return sum * h;
  }

  // The slice area inside the edge circle of radius re integrated over the
  // heights s in [u, v] (0 <= u < v <= a above the centre): the slice disk
  // contains the edge disk for s < s_lo (rho > d + re), crosses it for
  // s_lo < s < s_hi, and misses it (d >= re) or lies inside it (d < re) for
  // s > s_hi (rho < |d - re|). phi_lo, phi_hi: the polar angles of s_lo, s_hi.
  struct EdgeCut {
    double d, re, s_lo, s_hi, phi_lo, phi_hi;
  };

  double edge_integral(double u, double v, double a, const EdgeCut &c)
  {
    double sum = 0.0;
    if (u < c.s_lo) sum += kPi * c.re * c.re * (std::min(v, c.s_lo) - u);
    const double lu = std::max(u, c.s_lo), lv = std::min(v, c.s_hi);
    if (lv > lu) {
      const double phi_u = lu == c.s_lo ? c.phi_lo : polar_angle(lu, a);
      const double phi_v = lv == c.s_hi ? c.phi_hi : polar_angle(lv, a);
      sum += lens_integral(phi_v, phi_u, a, c.d, c.re);
    }
    if (v > c.s_hi && c.d < c.re) {
      const double cu = std::max(u, c.s_hi);
      sum += kPi * (a * a * (v - cu) - (v * v * v - cu * cu * cu) / 3.0);
    }
    return sum;
  }
}    // namespace

namespace {
  std::string format(const char *fmt, double a, double b = 0.0, double c = 0.0)
  {
    char text[256];
    std::snprintf(text, sizeof(text), fmt, a, b, c);
    return text;
  }
}    // namespace

int bin_count(double lo, double hi, double width, long max_bins)
{
  if (!std::isfinite(width) || !(width > 0.0))
    throw std::invalid_argument(format("width %.10g must be a finite number > 0", width));
  const double range = hi - lo;
  if (!std::isfinite(lo) || !std::isfinite(hi) || !std::isfinite(range) || !(range > 0.0))
    throw std::invalid_argument(format("the range %.10g to %.10g is empty or not finite", lo, hi));
  // Compared as doubles: a count beyond long (or int) must not be converted
  // first.
  const long most = std::min<long>(max_bins, std::numeric_limits<int>::max());
  const double count = std::round(range / width);    // as std::lround
  if (!(count <= static_cast<double>(most)))
    throw std::invalid_argument(
        format("width %.10g gives %.3g bins over %.10g", width, count, range) + ", more than the " +
        std::to_string(most) + " allowed");
  return std::max(1, static_cast<int>(count));
}

std::string grid_difference(const GridSpec &then, const GridSpec &now)
{
  std::string text;
  auto differs = [&](const char *name, double a, double b) {
    if (a == b) return;
    char part[160];
    std::snprintf(part, sizeof(part), "%s%s %.10g, now %.10g", text.empty() ? "" : "; ", name, a,
                  b);
    text += part;
  };
  differs("nr", then.nr, now.nr);
  differs("nz", then.nz, now.nz);
  differs("sectors", then.ntheta, now.ntheta);
  differs("r_lo", then.r_lo, now.r_lo);
  differs("r_hi", then.r_hi, now.r_hi);
  differs("z_lo", then.z_lo, now.z_lo);
  differs("z_hi", then.z_hi, now.z_hi);
  differs("axis x0", then.x0, now.x0);
  differs("axis y0", then.y0, now.y0);
  return text;
}

CylindricalGrid::CylindricalGrid(const GridSpec &spec) : spec_(spec)
{
  if (spec.nr < 1 || spec.nz < 1 || spec.ntheta < 1)
    throw std::invalid_argument("grid needs at least one bin in r, z and theta");
  if (!(spec.r_lo >= 0.0) || !(spec.r_hi > spec.r_lo) || !std::isfinite(spec.r_hi))
    throw std::invalid_argument("grid needs 0 <= r_lo < r_hi, finite");
  if (!(spec.z_hi > spec.z_lo) || !std::isfinite(spec.z_lo) || !std::isfinite(spec.z_hi))
    throw std::invalid_argument("grid needs z_lo < z_hi, finite");
  const long long bins = static_cast<long long>(spec.nr) * spec.nz;
  if (bins > kMaxBins)
    throw std::invalid_argument(std::to_string(spec.nr) + " x " + std::to_string(spec.nz) + " = " +
                                std::to_string(bins) + " bins, more than the " +
                                std::to_string(kMaxBins) + " allowed");
}

int CylindricalGrid::locate(double x, double y, double z) const
{
  const double dx = x - spec_.x0, dy = y - spec_.y0;
  const double r = std::sqrt(dx * dx + dy * dy);
  if (r < spec_.r_lo || r > spec_.r_hi || z < spec_.z_lo || z > spec_.z_hi) return -1;
  int ir = static_cast<int>((r - spec_.r_lo) / dr());
  int iz = static_cast<int>((z - spec_.z_lo) / dz());
  if (ir >= spec_.nr) ir = spec_.nr - 1;
  if (iz >= spec_.nz) iz = spec_.nz - 1;
  return bin(ir, iz);
}

int CylindricalGrid::sector(double x, double y) const
{
  double theta = std::atan2(y - spec_.y0, x - spec_.x0);
  if (theta < 0.0) theta += 2.0 * kPi;
  int k = static_cast<int>(theta / (2.0 * kPi) * spec_.ntheta);
  return k >= spec_.ntheta ? spec_.ntheta - 1 : k;
}

double CylindricalGrid::bin_volume(int b) const
{
  const int ir = b % spec_.nr;
  const double r1 = r_edge(ir), r2 = r_edge(ir + 1);
  return kPi * (r2 * r2 - r1 * r1) * dz();
}

double disk_intersection_area(double a, double d, double R)
{
  d = std::fabs(d);
  if (!(a > 0.0) || !(R > 0.0)) return 0.0;
  if (d >= a + R) return 0.0;    // disjoint or externally tangent
  const double small = std::min(a, R);
  if (d <= std::fabs(R - a)) return kPi * small * small;    // one inside the other
  // Lens: the two circular segments cut off by the common chord, of half
  // length c, at signed distances xa, xR from the centres. The factored
  // product and the angles from atan2 (not acos, whose argument is near 1
  // there) keep the area accurate near tangencies.
  const double k = (a + R - d) * (d + a - R) * (d - a + R) * (d + a + R);
  const double c = 0.5 * std::sqrt(std::max(0.0, k)) / d;
  const double xa = 0.5 * (d * d + (a - R) * (a + R)) / d;
  const double xR = 0.5 * (d * d + (R - a) * (R + a)) / d;
  const double area = segment_area(a, xa, c) + segment_area(R, xR, c);
  return std::clamp(area, 0.0, kPi * small * small);
}

// Volume of the sphere in each (r, z) bin. With rho(s) = sqrt(a^2 - s^2) the
// radius of the horizontal slice at height z + s, the slice's area inside
// the radial edge r_e is D(s) = disk_intersection_area(rho(s), d, r_e), and
// the volume between two heights inside r_e is the integral of D, an even
// function of s. So for every radial edge the cumulative integral
// G(t) = int_0^t D ds is evaluated at the |heights| of the z edges (and at a),
// splitting at the tangency heights s_lo (rho = d + r_e) and
// s_hi (rho = |d - r_e|), where D changes form; only the lens part needs
// quadrature. A bin's volume is then a double difference over its two z and
// two r edges.
void CylindricalGrid::sphere_overlaps(
    double x, double y, double z, double a,
    const std::function<void(int bin, double volume)> &visit) const
{
  if (!(a > 0.0)) return;
  const double px = x - spec_.x0, py = y - spec_.y0;
  const double d = std::sqrt(px * px + py * py);
  const double zmin = std::max(z - a, spec_.z_lo), zmax = std::min(z + a, spec_.z_hi);
  const double rmin = std::max(d - a, spec_.r_lo), rmax = std::min(d + a, spec_.r_hi);
  if (!(zmax > zmin) || !(rmax > rmin)) return;

  const double hz = dz(), hr = dr();
  const int iz0 =
      std::clamp(static_cast<int>(std::floor((zmin - spec_.z_lo) / hz)), 0, spec_.nz - 1);
  const int iz1 =
      std::clamp(static_cast<int>(std::ceil((zmax - spec_.z_lo) / hz)) - 1, iz0, spec_.nz - 1);
  const int ir0 =
      std::clamp(static_cast<int>(std::floor((rmin - spec_.r_lo) / hr)), 0, spec_.nr - 1);
  const int ir1 =
      std::clamp(static_cast<int>(std::ceil((rmax - spec_.r_lo) / hr)) - 1, ir0, spec_.nr - 1);
  const int nzb = iz1 - iz0 + 1, nrb = ir1 - ir0 + 1;

  // Heights of the z edges relative to the centre, clipped to [-a, a]; the
  // outer ones are the clipped grid range.
  std::vector<double> s(nzb + 1);
  for (int j = 0; j <= nzb; ++j) s[j] = std::clamp(z_edge(iz0 + j) - z, -a, a);
  s[0] = zmin - z;
  s[nzb] = zmax - z;
  // Their distinct absolute values, sorted.
  std::vector<double> t(nzb + 1);
  for (int j = 0; j <= nzb; ++j) t[j] = std::fabs(s[j]);
  std::sort(t.begin(), t.end());
  t.erase(std::unique(t.begin(), t.end()), t.end());
  const int nt = static_cast<int>(t.size());

  // cum[e * (nzb + 1) + j]: integral of D over [s[0], s[j]] for edge ir0 + e.
  std::vector<double> cum((nrb + 1) * (nzb + 1), 0.0);
  std::vector<double> g(nt);
  for (int e = 0; e <= nrb; ++e) {
    const double re = r_edge(ir0 + e);
    if (!(re > 0.0) || re <= d - a) continue;    // the edge disk misses the sphere: D = 0
    const double dm = d - re, dp = d + re;
    EdgeCut cut;
    cut.d = d;
    cut.re = re;
    cut.s_lo = std::sqrt(std::max(0.0, (a - dp) * (a + dp)));
    cut.s_hi = std::sqrt(std::max(0.0, (a - dm) * (a + dm)));
    cut.phi_lo = std::atan2(dp, cut.s_lo);
    cut.phi_hi = std::atan2(std::fabs(dm), cut.s_hi);
    double prev = 0.0, acc = 0.0;
    for (int k = 0; k < nt; ++k) {
      if (t[k] > prev) acc += edge_integral(prev, t[k], a, cut);
      g[k] = acc;
      prev = t[k];
    }
    double *c = &cum[e * (nzb + 1)];
    auto signed_g = [&](double sj) {
      const int k =
          static_cast<int>(std::lower_bound(t.begin(), t.end(), std::fabs(sj)) - t.begin());
      return sj < 0.0 ? -g[k] : g[k];
    };
    const double g0 = signed_g(s[0]);
    for (int j = 0; j <= nzb; ++j) c[j] = signed_g(s[j]) - g0;
  }

  for (int jz = 0; jz < nzb; ++jz) {
    for (int e = 0; e < nrb; ++e) {
      const double *lo = &cum[e * (nzb + 1)], *hi = &cum[(e + 1) * (nzb + 1)];
      const double v = (hi[jz + 1] - hi[jz]) - (lo[jz + 1] - lo[jz]);
      if (v > 0.0) visit(bin(ir0 + e, iz0 + jz), v);
    }
  }
}

}    // namespace annulus
