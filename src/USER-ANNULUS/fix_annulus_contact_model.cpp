/* ----------------------------------------------------------------------
   USER-ANNULUS: the granular contact model of the boundary fixes (see the
   header).
------------------------------------------------------------------------- */

#include "fix_annulus_contact_model.h"

#include "annulus_args.h"

#include "error.h"
#include "exceptions.h"
#include "gran_sub_mod.h"
#include "gran_sub_mod_normal.h"
#include "granular_model.h"
#include "utils.h"

#include <algorithm>
#include <cstring>

using namespace LAMMPS_NS;
using namespace Granular_NS;

namespace {

// LAMMPS keeps the list of its sub-model styles to the GranularModel; a
// model made only to read it.
class SubModelStyles : public GranularModel {
 public:
  explicit SubModelStyles(LAMMPS *lmp) : GranularModel(lmp) {}
  // Names of the styles of a type; "none" (an absent sub-model) left out.
  std::vector<std::string> names(int type) const
  {
    std::vector<std::string> out;
    for (int k = 0; k < nclass; k++)
      if (gran_sub_mod_types[k] == type && strcmp(gran_sub_mod_names[k], "none") != 0)
        out.emplace_back(gran_sub_mod_names[k]);
    return out;
  }
  std::vector<std::string> all_names() const
  {
    return std::vector<std::string>(gran_sub_mod_names, gran_sub_mod_names + nclass);
  }
};

// The sub-model keywords the fixes take, as in pair_style granular. The
// damping is coeff_restitution's alone: the restitution is its coefficient.
struct SubModelKeyword {
  const char *keyword;
  SubModelType type;
};
constexpr SubModelKeyword kSubModelKeywords[] = {
    {"damping", DAMPING}, {"tangential", TANGENTIAL}, {"rolling", ROLLING}, {"twisting", TWISTING}};
const char *const kDamping = "coeff_restitution";

const SubModelKeyword *sub_model_keyword(const std::string &word)
{
  for (const auto &k : kSubModelKeywords)
    if (word == k.keyword) return &k;
  return nullptr;
}

std::string join(const std::vector<std::string> &words)
{
  std::string out;
  for (const auto &w : words) out += (out.empty() ? "" : ", ") + w;
  return out;
}

}    // namespace

/* ---------------------------------------------------------------------- */

AnnulusContactModel::AnnulusContactModel(LAMMPS *lmp, const std::string &style, int narg,
                                         char **arg) :
    Pointers(lmp),
    style(style)
{
  if (narg < 4) utils::missing_cmd_args(FLERR, "fix " + style, error);
  if (strcmp(arg[3], "granular") != 0)
    error->all(FLERR, 3, "Fix {}: expected 'granular' followed by a contact model, got '{}'", style,
               arg[3]);
  if (narg < 5) error->all(FLERR, "Fix {}: missing normal contact model after 'granular'", style);

  // The normal laws whose stored energy the fixes know.
  normal_name = arg[4];
  int ncoeffs = 0;
  if (normal_name == "hooke") {
    normal_law_ = annulus::NormalLaw::Hooke;
    force_exponent_ = 1.0;
    ncoeffs = 2;
  } else if (normal_name == "hertz" || normal_name == "hertz/material") {
    normal_law_ = annulus::NormalLaw::Hertz;
    force_exponent_ = 1.5;
    ncoeffs = (normal_name == "hertz") ? 2 : 3;
  } else {
    error->all(FLERR, 4,
               "Fix {}: unsupported normal contact model '{}' (use hooke, hertz or "
               "hertz/material)",
               style, arg[4]);
  }
  if (5 + ncoeffs > narg)
    error->all(FLERR, "Fix {}: normal model {} needs {} coefficients", style, normal_name, ncoeffs);
  const std::string command = "Fix " + style;
  default_stiffness_ =
      AnnulusArgs::positive_number(lmp, command, narg, arg, 5, normal_name + " stiffness");
  default_restitution_ = AnnulusArgs::positive_number(lmp, command, narg, arg, 6, "restitution");
  if (ncoeffs == 3) {
    const double poisson = number(narg, arg, 7, normal_name + " Poisson ratio");
    if (poisson <= -1.0 || poisson > 0.5)
      error->all(FLERR, 7, "Fix {}: Poisson ratio must lie in (-1, 0.5], got '{}'", style, arg[7]);
    normal_extra.push_back(poisson);
  }

  std::vector<std::string> words(arg + 4, arg + 5 + ncoeffs);
  int iarg = 5 + ncoeffs;
  bool have_damping = false, have_tangential = false;
  // A throw-away model lists LAMMPS's sub-models and their coefficients.
  SubModelStyles probe(lmp);
  while (iarg < narg) {
    const std::string word = arg[iarg];
    if (word == "limit_damping") {
      sub_model_words.push_back(word);
      ++iarg;
      continue;
    }
    if (word == "heat") error->all(FLERR, iarg, "Fix {}: heat models are not supported", style);
    const SubModelKeyword *keyword = sub_model_keyword(word);
    if (!keyword) break;    // the fix's own keywords begin
    if (iarg + 1 >= narg)
      error->all(FLERR, iarg, "Fix {}: missing model name after '{}'", style, word);
    const std::string name = arg[iarg + 1];
    const std::vector<std::string> names = (keyword->type == DAMPING)
                                               ? std::vector<std::string>{kDamping}
                                               : probe.names(keyword->type);
    if (std::find(names.begin(), names.end(), name) == names.end())
      error->all(FLERR, iarg + 1, "Fix {}: unsupported {} model '{}' (use {})", style, word, name,
                 join(names));
    probe.construct_sub_model(name, keyword->type);
    const int n = probe.sub_models[keyword->type]->num_coeffs;
    if (iarg + 2 + n > narg)
      error->all(FLERR, iarg, "Fix {}: {} model {} needs {} coefficients", style, word, name, n);
    for (int k = 0; k < n; ++k) {
      if (strcmp(arg[iarg + 2 + k], "NULL") == 0) continue;
      // Stiffnesses, damping ratios and friction coefficients are all >= 0.
      if (number(narg, arg, iarg + 2 + k, word + " " + name + " coefficient") < 0.0)
        error->all(FLERR, iarg + 2 + k, "Fix {}: {} {} coefficient must be >= 0, got '{}'", style,
                   word, name, arg[iarg + 2 + k]);
    }
    sub_model_words.insert(sub_model_words.end(), arg + iarg, arg + iarg + 2 + n);
    if (keyword->type == DAMPING) have_damping = true;
    if (keyword->type == TANGENTIAL) have_tangential = true;
    // The tangential models' last coefficient is mu_s (NULL is a stiffness).
    const bool friction = n > 0 && strcmp(arg[iarg + 1 + n], "NULL") != 0 &&
                          utils::numeric(FLERR, arg[iarg + 1 + n], false, lmp) > 0.0;
    if ((keyword->type == TANGENTIAL && friction) || keyword->type == ROLLING ||
        keyword->type == TWISTING)
      turns_grains_ = true;
    iarg += 2 + n;
  }
  // The restitution is the coefficient of coeff_restitution damping; smooth
  // (frictionless) grains are the default.
  if (!have_damping) sub_model_words.insert(sub_model_words.end(), {"damping", kDamping});
  if (!have_tangential)
    sub_model_words.insert(sub_model_words.end(), {"tangential", "linear_nohistory", "0.0", "0.0"});
  words.insert(words.end(), sub_model_words.begin(), sub_model_words.end());
  description_ = join(words);
  first_fix_keyword_ = iarg;
}

/* ---------------------------------------------------------------------- */

double AnnulusContactModel::number(int narg, char **arg, int iarg, const std::string &what) const
{
  return AnnulusArgs::number(lmp, "Fix " + style, narg, arg, iarg, what);
}

/* ---------------------------------------------------------------------- */

GranularModel *AnnulusContactModel::build(const std::string &surface, double stiffness,
                                          double restitution) const
{
  std::vector<std::string> words = sub_model_words;
  std::vector<char *> argv;
  for (auto &w : words) argv.push_back(&w[0]);
  const int nwords = static_cast<int>(argv.size());

  auto *model = new GranularModel(lmp);
  model->contact_type = WALL;
  // The words were checked when parsed; what LAMMPS still rejects
  // (combinations of sub-models) is reported with the style's name.
  try {
    model->construct_sub_model(normal_name, NORMAL);
    GranSubMod *normal = model->sub_models[NORMAL];
    normal->coeffs[0] = stiffness;
    normal->coeffs[1] = restitution;
    for (size_t k = 0; k < normal_extra.size(); k++) normal->coeffs[2 + k] = normal_extra[k];
    normal->coeffs_to_local();
    int iarg = 0;
    while (iarg < nwords) {
      const std::string word = argv[iarg];
      if (word == "limit_damping") {
        model->limit_damping = 1;
        ++iarg;
        continue;
      }
      iarg = model->add_sub_model(argv.data(), iarg + 1, nwords, sub_model_keyword(word)->type);
    }
    model->init();
  } catch (LAMMPSException &e) {
    delete model;
    std::string reason = e.what();
    if (utils::strmatch(reason, "^ERROR: ")) reason = reason.substr(7);
    const std::size_t detail = reason.find(" (");
    if (detail != std::string::npos) reason.erase(detail);
    error->all(FLERR, "Fix {}: invalid contact model for the {}: {}", style, surface, reason);
  }
  return model;
}

/* ---------------------------------------------------------------------- */

double AnnulusContactModel::stiffness_of(const GranularModel *model)
{
  return model->normal_model->coeffs[0];
}

double AnnulusContactModel::restitution_of(const GranularModel *model)
{
  return model->normal_model->coeffs[1];
}

std::vector<std::string> AnnulusContactModel::registered_names(LAMMPS *lmp)
{
  return SubModelStyles(lmp).all_names();
}

const char *AnnulusContactModel::kind_name(int type)
{
  switch (type) {
  case NORMAL:
    return "normal";
  case DAMPING:
    return "damping";
  case TANGENTIAL:
    return "tangential";
  case ROLLING:
    return "rolling";
  case TWISTING:
    return "twisting";
  default:
    return "heat";
  }
}
