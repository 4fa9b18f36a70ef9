// Geometry of the annulus between two coaxial vertical cylinders (axis along
// z through (x0, y0)) and of a sphere touching one of its walls.
// LAMMPS-free and header-only: the wall fix calls it for every grain each
// step, so it must inline; the reference engine uses the same code.
#ifndef ANNULUS_GEOMETRY_H
#define ANNULUS_GEOMETRY_H

#include <cmath>
#include <limits>

namespace annulus {

enum class Wall { Inner, Outer };

// Sign of the wall's curvature as seen from the grain: the inner cylinder is
// convex (+1), the outer one concave (-1).
constexpr int curvature_sign(Wall wall)
{
  return wall == Wall::Inner ? +1 : -1;
}

struct WallContact {
  double overlap = 0.0;             // > 0 when the sphere penetrates the wall
  double normal[2] = {0.0, 0.0};    // horizontal unit vector from the wall into the annulus
  double radial_distance = 0.0;     // distance of the centre from the axis
};

class AnnulusGeometry {
 public:
  AnnulusGeometry() = default;
  // inner_radius 0 means there is no inner wall.
  AnnulusGeometry(double inner_radius, double outer_radius, double x0 = 0.0, double y0 = 0.0) :
      inner_radius_(inner_radius), outer_radius_(outer_radius), x0_(x0), y0_(y0)
  {}

  bool has_inner() const { return inner_radius_ > 0.0; }
  double inner_radius() const { return inner_radius_; }
  double outer_radius() const { return outer_radius_; }
  double x0() const { return x0_; }
  double y0() const { return y0_; }

  double radial_distance_squared(double x, double y) const
  {
    const double dx = x - x0_, dy = y - y0_;
    return dx * dx + dy * dy;
  }

  // Gap between the sphere surface and the wall surface (negative on overlap).
  double gap(Wall wall, double x, double y, double radius) const
  {
    return -contact(wall, x, y, radius).overlap;
  }

  // Cheap test without a square root, for the per-step loop.
  bool touches(Wall wall, double rsq, double radius) const
  {
    if (wall == Wall::Inner) {
      const double reach = inner_radius_ + radius;
      return has_inner() && rsq < reach * reach;
    }
    const double reach = outer_radius_ - radius;
    return reach <= 0.0 || rsq > reach * reach;
  }

  // Overlap and inward normal of a sphere with one wall. On the axis itself
  // (r = 0) the normal is undefined and taken along +x.
  WallContact contact(Wall wall, double x, double y, double radius) const
  {
    WallContact c;
    if (wall == Wall::Inner && !has_inner()) {
      c.overlap = -std::numeric_limits<double>::infinity();    // no wall, never touched
      c.radial_distance = std::sqrt(radial_distance_squared(x, y));
      return c;
    }
    const double dx = x - x0_, dy = y - y0_;
    const double r = std::sqrt(dx * dx + dy * dy);
    c.radial_distance = r;
    const double ux = r > 0.0 ? dx / r : 1.0;
    const double uy = r > 0.0 ? dy / r : 0.0;
    if (wall == Wall::Inner) {
      c.overlap = inner_radius_ + radius - r;
      c.normal[0] = ux;
      c.normal[1] = uy;
    } else {
      c.overlap = r + radius - outer_radius_;
      c.normal[0] = -ux;
      c.normal[1] = -uy;
    }
    return c;
  }

  // The radii between which the centre of a sphere of `radius` keeps at
  // least `clearance` from the walls: from 0 without an inner wall. Where
  // grains are placed.
  double lowest_centre_radius(double radius, double clearance = 0.0) const
  {
    return has_inner() ? inner_radius_ + radius + clearance : 0.0;
  }
  double highest_centre_radius(double radius, double clearance = 0.0) const
  {
    return outer_radius_ - radius - clearance;
  }

  // True when the centre lies in the annulus, walls included.
  bool contains_centre(double x, double y) const
  {
    const double rsq = radial_distance_squared(x, y);
    return rsq >= inner_radius_ * inner_radius_ && rsq <= outer_radius_ * outer_radius_;
  }

 private:
  double inner_radius_ = 0.0;
  double outer_radius_ = 1.0;
  double x0_ = 0.0;
  double y0_ = 0.0;
};

// The outer-wall restitution at which both walls dissipate equally (the
// study's Eq. 5): e_ow = 1 - (R_i / R_o) (1 - e_iw).
inline double equal_dissipation_outer_restitution(double inner_radius, double outer_radius,
                                                  double inner_restitution)
{
  return 1.0 - (inner_radius / outer_radius) * (1.0 - inner_restitution);
}

}    // namespace annulus

#endif
