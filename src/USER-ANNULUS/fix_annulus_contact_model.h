/* -*- c++ -*- ----------------------------------------------------------
   USER-ANNULUS: the granular contact model of the boundary fixes, from the
   words "granular <normal> <stiffness> <restitution> [<third coeff>]
   [damping coeff_restitution] [tangential ...] [rolling ...] [twisting ...]
   [limit_damping]" of their definition. Not a style.

   The stiffness and restitution of each surface are handed to its LAMMPS
   GranularModel as numbers (its normal model's first two coefficients) and
   read back from it: the model holds them, nothing else does. The names of
   the sub-models are LAMMPS's own (the GranSubMod styles it registers).
------------------------------------------------------------------------- */

#ifndef LMP_FIX_ANNULUS_CONTACT_MODEL_H
#define LMP_FIX_ANNULUS_CONTACT_MODEL_H

#include "pointers.h"

#include "contact_maps.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

namespace Granular_NS {
  class GranularModel;
}

class AnnulusContactModel : protected Pointers {
 public:
  // Parses the model from arg[3] ("granular") on; errors name the style.
  AnnulusContactModel(LAMMPS *lmp, const std::string &style, int narg, char **arg);

  // Index of the first argument after the model (the fix's own keywords).
  int first_fix_keyword() const { return first_fix_keyword_; }
  double default_stiffness() const { return default_stiffness_; }
  double default_restitution() const { return default_restitution_; }
  annulus::NormalLaw normal_law() const { return normal_law_; }
  // A sub-model exerts a torque on the grains: a tangential one with
  // friction (mu_s > 0), or any rolling or twisting one.
  bool turns_grains() const { return turns_grains_; }
  // F_n ~ delta^p: the stored elastic energy is F_n delta / (p + 1).
  double force_exponent() const { return force_exponent_; }
  // The model's words as given (with the defaults the fix adds), for the
  // fingerprint of restart files.
  const std::string &description() const { return description_; }

  // A new wall model with this stiffness and restitution, initialised;
  // errors LAMMPS raises name the style and the surface.
  Granular_NS::GranularModel *build(const std::string &surface, double stiffness,
                                    double restitution) const;

  // The stiffness and restitution a model was built with.
  static double stiffness_of(const Granular_NS::GranularModel *model);
  static double restitution_of(const Granular_NS::GranularModel *model);

  // Every sub-model style LAMMPS registers (names may repeat across types).
  static std::vector<std::string> registered_names(LAMMPS *lmp);
  // What LAMMPS calls a sub-model type ("normal", "damping", ...).
  static const char *kind_name(int type);

 private:
  std::string style;
  std::string normal_name;
  std::vector<double> normal_extra;    // the normal model's coefficients after the first two
  std::vector<std::string> sub_model_words;    // sub-models and limit_damping, as LAMMPS reads them
  std::string description_;
  int first_fix_keyword_ = 0;
  double default_stiffness_ = 0.0, default_restitution_ = 1.0;
  annulus::NormalLaw normal_law_ = annulus::NormalLaw::Hooke;
  double force_exponent_ = 1.0;
  bool turns_grains_ = false;

  double number(int narg, char **arg, int iarg, const std::string &what) const;
};

}    // namespace LAMMPS_NS

#endif
