/* ----------------------------------------------------------------------
   USER-ANNULUS plugin: registers every style of the package with LAMMPS.
   Load with "plugin load annulusplugin.so" or through LAMMPS_PLUGIN_PATH.
------------------------------------------------------------------------- */

#include "lammpsplugin.h"

#include "version.h"

#include "compute_annulus_bin.h"
#include "fix_annulus_ave.h"
#include "fix_annulus_base.h"
#include "fix_annulus_wall.h"

using namespace LAMMPS_NS;

namespace {

template <typename Style> Fix *create_fix(LAMMPS *lmp, int argc, char **argv)
{
  return new Style(lmp, argc, argv);
}

template <typename Style> Compute *create_compute(LAMMPS *lmp, int argc, char **argv)
{
  return new Style(lmp, argc, argv);
}

void register_style(const char *style, const char *name, const char *info,
                    lammpsplugin_factory2 *creator, void *handle, void *lmp,
                    lammpsplugin_regfunc register_plugin)
{
  lammpsplugin_t plugin;
  plugin.version = LAMMPS_VERSION;
  plugin.style = style;
  plugin.name = name;
  plugin.info = info;
  plugin.author = "USER-ANNULUS developers";
  plugin.creator.v2 = creator;
  plugin.handle = handle;
  (*register_plugin)(&plugin, lmp);
}

}    // namespace

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  auto register_plugin = (lammpsplugin_regfunc) regfunc;
  register_style("fix", "annulus/base", "USER-ANNULUS vibrating base fix",
                 (lammpsplugin_factory2 *) &create_fix<FixAnnulusBase>, handle, lmp,
                 register_plugin);
  register_style("fix", "annulus/wall", "USER-ANNULUS coaxial cylinder walls fix",
                 (lammpsplugin_factory2 *) &create_fix<FixAnnulusWall>, handle, lmp,
                 register_plugin);
  register_style("compute", "annulus/bin", "USER-ANNULUS cylindrical (r, z) binning compute",
                 (lammpsplugin_factory2 *) &create_compute<ComputeAnnulusBin>, handle, lmp,
                 register_plugin);
  register_style("fix", "annulus/ave", "USER-ANNULUS time-averaged fields and convection rolls",
                 (lammpsplugin_factory2 *) &create_fix<FixAnnulusAve>, handle, lmp,
                 register_plugin);
}
