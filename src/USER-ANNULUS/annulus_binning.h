// The (r, z) grid of cylindrical bins about the annulus axis, integrated over
// the azimuth (optionally split into azimuthal sectors), with exact annular
// bin volumes and exact sphere-bin overlap volumes.
// LAMMPS-free: used by compute annulus/bin and by the reference engine.
#ifndef ANNULUS_BINNING_H
#define ANNULUS_BINNING_H

#include <functional>
#include <string>
#include <vector>

namespace annulus {

// The largest number of (r, z) bins of a grid, and so of bins along r or z
// (compute annulus/bin, the reference engine).
constexpr long kMaxBins = 10000000;

// The number of whole bins of about `width` that tile the range lo..hi:
// round((hi - lo) / width), at least 1 (the bins are then widened or
// narrowed to tile the range exactly). The one place where a width becomes a
// count, for every user of the grid. Throws std::invalid_argument with a
// message naming the width when the width is not a finite number > 0, the
// range is not finite or not > 0, or the count would exceed max_bins (which
// also keeps it an int): e.g. "width 1e-30 gives 5.5e+28 bins over 0.055,
// more than the 10000000 allowed".
int bin_count(double lo, double hi, double width, long max_bins = kMaxBins);

struct GridSpec {
  double r_lo = 0.0, r_hi = 1.0;    // radial range (r_lo >= 0)
  int nr = 1;
  double z_lo = 0.0, z_hi = 1.0;    // height range
  int nz = 1;
  int ntheta = 1;               // azimuthal sectors; 1 = integrate the azimuth
  double x0 = 0.0, y0 = 0.0;    // axis position
};

class CylindricalGrid {
 public:
  CylindricalGrid() = default;
  // Throws std::invalid_argument on an empty, inverted or non-finite range,
  // nr, nz, ntheta < 1, or more than kMaxBins (r, z) bins.
  explicit CylindricalGrid(const GridSpec &spec);

  const GridSpec &spec() const { return spec_; }
  int nr() const { return spec_.nr; }
  int nz() const { return spec_.nz; }
  int ntheta() const { return spec_.ntheta; }
  // Number of (r, z) bins; they are numbered r fastest: bin = iz * nr + ir.
  int nbins() const { return spec_.nr * spec_.nz; }
  int bin(int ir, int iz) const { return iz * spec_.nr + ir; }
  double dr() const { return (spec_.r_hi - spec_.r_lo) / spec_.nr; }
  double dz() const { return (spec_.z_hi - spec_.z_lo) / spec_.nz; }
  double r_edge(int ir) const { return spec_.r_lo + ir * dr(); }    // ir = 0..nr
  double z_edge(int iz) const { return spec_.z_lo + iz * dz(); }    // iz = 0..nz
  double r_centre(int ir) const { return r_edge(ir) + 0.5 * dr(); }
  double z_centre(int iz) const { return z_edge(iz) + 0.5 * dz(); }

  // (r, z) bin holding the point, or -1 outside the grid. Lower edges belong
  // to the bin, the upper edge of the last bin too.
  int locate(double x, double y, double z) const;
  // Azimuthal sector 0..ntheta-1 of the point (theta = atan2(y - y0, x - x0)
  // measured from +x, counterclockwise, sector 0 starting at theta = 0).
  int sector(double x, double y) const;
  // Exact volume pi (r2^2 - r1^2) dz of an (r, z) bin.
  double bin_volume(int bin) const;

  // The exact volume of a sphere of radius a centred at (x, y, z) inside each
  // (r, z) bin it overlaps (summed over the azimuth): visit(bin, volume) for
  // every bin with volume > 0. The volumes add up to the part of the sphere
  // inside the grid. Accurate to 1e-10 of the sphere volume.
  void sphere_overlaps(double x, double y, double z, double a,
                       const std::function<void(int bin, double volume)> &visit) const;

 private:
  GridSpec spec_;
};

// What differs between two grids, e.g. "nr 11, now 22; sectors 1, now 8"
// (nr, nz, the sectors, the ranges and the axis), or "" when they are the
// same.
std::string grid_difference(const GridSpec &then, const GridSpec &now);

// Area of the intersection of a disk of radius a whose centre is at distance
// d from the origin with the disk of radius R about the origin (exact).
double disk_intersection_area(double a, double d, double R);

}    // namespace annulus

#endif
