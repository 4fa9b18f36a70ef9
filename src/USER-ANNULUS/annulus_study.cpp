#include "annulus_study.h"

#include "annulus_field_file.h"
#include "annulus_geometry.h"

namespace annulus {

void set_walls(FieldFileSettings &settings, const AnnulusGeometry &geometry,
               double inner_restitution, double outer_restitution)
{
  settings.inner_radius = geometry.inner_radius();
  settings.outer_radius = geometry.outer_radius();
  settings.inner_restitution = geometry.has_inner() ? inner_restitution : 0.0;
  settings.outer_restitution = geometry.has_inner() ? outer_restitution : 0.0;
}

}    // namespace annulus
