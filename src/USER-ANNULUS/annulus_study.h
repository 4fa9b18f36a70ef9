// The study's reference values (docs/physics.rst section 2) and the defaults of its
// analysis, each written once: fix annulus/ave, annulus-edmd and the tests
// take them from here.
// LAMMPS-free.
#ifndef ANNULUS_STUDY_H
#define ANNULUS_STUDY_H

namespace annulus {

class AnnulusGeometry;
struct FieldFileSettings;

// The reference bed: 5 mm glass beads in the reference annulus, SI units.
namespace reference {
  constexpr double kDiameter = 0.005;               // sigma, m
  constexpr double kMass = 1.874e-4;                // kg
  constexpr double kInnerRadiusDiameters = 3.5;     // R_i / sigma
  constexpr double kOuterRadiusDiameters = 14.5;    // R_o / sigma
  constexpr double kInnerRadius = 0.0175;           // m, 3.5 sigma
  constexpr double kOuterRadius = 0.0725;           // m, 14.5 sigma
  constexpr double kGravity = 9.81;                 // m/s^2
  constexpr double kGravityCgs = 981.0;             // cm/s^2
  constexpr double kFrequency = 50.0;               // Hz, of the sawtooth drive
  constexpr double kGrainRestitution = 0.91;        // grain-grain and grain-base
}    // namespace reference

// The temperature band of the radial profiles: 2.5 to 5 grain diameters above
// the bottom z_lo of the grid.
struct HeightBand {
  double lo, hi;
};
inline HeightBand default_temperature_band(double z_lo, double diameter)
{
  return {z_lo + 2.5 * diameter, z_lo + 5.0 * diameter};
}

// The roll classifier leaves out the rows the base sweeps: those below one
// grain diameter above the top of the base's stroke.
inline double roll_rows_bottom(double base_top, double diameter)
{
  return base_top + diameter;
}

// The walls in the field files' settings. The equal-dissipation restitution
// (Eq. 5, equal_dissipation_outer_restitution) is reported only with an inner
// wall: without one it says nothing.
void set_walls(FieldFileSettings &settings, const AnnulusGeometry &geometry,
               double inner_restitution, double outer_restitution);

// Whole bins (bin widths rounded so that the bins tile their ranges) have
// their one owner in annulus_binning.h: bin_count.

}    // namespace annulus

#endif
