/* ----------------------------------------------------------------------
   USER-ANNULUS: common machinery of the boundary fixes (see the header).
------------------------------------------------------------------------- */

#include "fix_annulus_boundary.h"

#include "annulus_args.h"
#include "annulus_stability.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "exceptions.h"
#include "gran_sub_mod.h"
#include "gran_sub_mod_damping.h"
#include "gran_sub_mod_normal.h"
#include "granular_model.h"
#include "group.h"
#include "math_extra.h"
#include "memory.h"
#include "modify.h"
#include "neighbor.h"
#include "respa.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

using namespace LAMMPS_NS;
using namespace Granular_NS;
using namespace FixConst;

namespace {

// Estimated worst restitution error of a boundary contact above which the
// fixes warn at the start of a run (the estimate is from the measured
// stability limits, annulus_stability.h).
constexpr double kRestitutionErrorWarning = 0.005;

struct SubModelChoice {
  const char *keyword;
  SubModelType type;
  std::vector<std::string> names;
};

const std::vector<SubModelChoice> &sub_model_choices()
{
  static const std::vector<SubModelChoice> choices = {
      {"damping", DAMPING, {"coeff_restitution"}},
      {"tangential",
       TANGENTIAL,
       {"linear_nohistory", "linear_history", "linear_history_classic", "mindlin_classic",
        "mindlin", "mindlin/force", "mindlin_rescale", "mindlin_rescale/force"}},
      {"rolling", ROLLING, {"sds"}},
      {"twisting", TWISTING, {"marshall", "sds"}},
  };
  return choices;
}

std::string join(const std::vector<std::string> &words)
{
  std::string out;
  for (const auto &w : words) out += (out.empty() ? "" : ", ") + w;
  return out;
}

// Per-atom state the fix keeps to replay the last step's force at a run's
// setup: x (3), v (3), omega (3), time, valid flag.
constexpr int kStateSize = 11;
constexpr int kStateTime = 9;
constexpr int kStateValid = 10;

// Force (3) and torque (3) of the last step in each surface's block, after
// the model's history and the damping prefactor.
constexpr int kForceValues = 6;

// Restart files: the global record starts with -kRestartFormat (files of
// the first format start with the number of surfaces, >= 1).
constexpr double kRestartFormat = 2.0;

// Names of the granular sub-models, coded in restart files by their index
// in this list (append only).
const std::vector<std::string> &model_name_codes()
{
  static const std::vector<std::string> names = {"none",
                                                 "hooke",
                                                 "hertz",
                                                 "hertz/material",
                                                 "coeff_restitution",
                                                 "linear_nohistory",
                                                 "linear_history",
                                                 "linear_history_classic",
                                                 "mindlin_classic",
                                                 "mindlin",
                                                 "mindlin/force",
                                                 "mindlin_rescale",
                                                 "mindlin_rescale/force",
                                                 "sds",
                                                 "marshall"};
  return names;
}

double model_name_code(const std::string &name)
{
  const auto &names = model_name_codes();
  const auto at = std::find(names.begin(), names.end(), name);
  return at == names.end() ? -1.0 : static_cast<double>(at - names.begin());
}

std::string model_name_of_code(double code)
{
  const auto &names = model_name_codes();
  const int k = static_cast<int>(code);
  return (k >= 0 && k < static_cast<int>(names.size())) ? names[k] : std::string("unknown");
}

const char *sub_model_kind(int type)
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

// FNV-1a, kept to the 53 bits a double holds exactly.
double fingerprint_of(const std::string &text)
{
  std::uint64_t hash = 1469598103934665603ULL;
  for (unsigned char c : text) {
    hash ^= c;
    hash *= 1099511628211ULL;
  }
  return static_cast<double>(hash & ((std::uint64_t(1) << 53) - 1));
}

}    // namespace

/* ---------------------------------------------------------------------- */

FixAnnulusBoundary::FixAnnulusBoundary(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), first_fix_keyword(0), default_stiffness(0.0), default_restitution(1.0),
    impact_speed(0.0), dt(0.0), nlevels_respa(0), normal_law(annulus::NormalLaw::Hooke),
    force_exponent(1.0), size_history(1 + kForceValues), memory_slot(0), force_slot(1),
    torque_slot(4), last_state(nullptr), totals_step(-1), totals_valid(false),
    history_callbacks(false), order_warned(false)
{
  // The annulus, its grains and the drive are 3-d: in 2-d LAMMPS's grains
  // are discs in a periodic z, which the walls would treat as spheres.
  if (domain->dimension != 3)
    error->all(FLERR,
               "Fix {}: needs a 3-d simulation (spheres between cylinders on a horizontal "
               "base), got dimension {}",
               style, domain->dimension);
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR,
               "Fix {} requires atom attributes radius, rmass, omega and torque "
               "(atom_style sphere)",
               style);

  // Not time_depend: the fixes follow the simulation time, which
  // reset_timestep may change (the base then moves to the new time's
  // position), not the step count.
  restart_global = 1;
  // The scalar is the elastic energy stored in the surfaces' contacts:
  // fix_modify energy yes adds it to the potential energy.
  scalar_flag = 1;
  extscalar = 1;
  energy_global_flag = 1;
  vector_flag = 1;
  global_freq = 1;
  extvector = -1;    // the derived fix sets extlist
  dynamic_group_allow = 1;

  parse_granular_model(narg, arg);
}

/* ---------------------------------------------------------------------- */

FixAnnulusBoundary::~FixAnnulusBoundary()
{
  if (copymode) return;
  delete[] extlist;
  if (history_callbacks) {
    atom->delete_callback(id, Atom::GROW);
    atom->delete_callback(id, Atom::RESTART);
  }
  for (auto &s : surfaces) {
    delete s.model;
    memory->destroy(s.history);
  }
  memory->destroy(last_state);
}

/* ----------------------------------------------------------------------
   granular <normal> <stiffness> <restitution> [<third coeff>]
            [damping coeff_restitution] [tangential ...] [rolling ...]
            [twisting ...] [limit_damping]
------------------------------------------------------------------------- */

void FixAnnulusBoundary::parse_granular_model(int narg, char **arg)
{
  if (narg < 4) utils::missing_cmd_args(FLERR, std::string("fix ") + style, error);
  if (strcmp(arg[3], "granular") != 0)
    error->all(FLERR, 3, "Fix {}: expected 'granular' followed by a contact model, got '{}'", style,
               arg[3]);
  if (narg < 5) error->all(FLERR, "Fix {}: missing normal contact model after 'granular'", style);

  const std::string normal = arg[4];
  int ncoeffs = 0;
  if (normal == "hooke") {
    normal_law = annulus::NormalLaw::Hooke;
    force_exponent = 1.0;
    ncoeffs = 2;
  } else if (normal == "hertz" || normal == "hertz/material") {
    normal_law = annulus::NormalLaw::Hertz;
    force_exponent = 1.5;
    ncoeffs = (normal == "hertz") ? 2 : 3;
  } else {
    error->all(FLERR, 4,
               "Fix {}: unsupported normal contact model '{}' (use hooke, hertz or "
               "hertz/material)",
               style, arg[4]);
  }
  if (5 + ncoeffs > narg)
    error->all(FLERR, "Fix {}: normal model {} needs {} coefficients", style, normal, ncoeffs);
  default_stiffness = positive_arg(narg, arg, 5, normal + " stiffness");
  default_restitution = positive_arg(narg, arg, 6, "restitution");
  if (ncoeffs == 3) {
    const double poisson = numeric_arg(narg, arg, 7, normal + " Poisson ratio");
    if (poisson <= -1.0 || poisson > 0.5)
      error->all(FLERR, 7, "Fix {}: Poisson ratio must lie in (-1, 0.5], got '{}'", style, arg[7]);
  }

  model_words.assign(arg + 4, arg + 5 + ncoeffs);
  int iarg = 5 + ncoeffs;
  bool have_damping = false, have_tangential = false;

  // A throw-away model tells how many coefficients each sub-model takes.
  GranularModel probe(lmp);
  while (iarg < narg) {
    const std::string word = arg[iarg];
    if (word == "limit_damping") {
      model_words.push_back(word);
      ++iarg;
      continue;
    }
    if (word == "heat") error->all(FLERR, iarg, "Fix {}: heat models are not supported", style);
    auto choice = std::find_if(sub_model_choices().begin(), sub_model_choices().end(),
                               [&](const SubModelChoice &c) { return word == c.keyword; });
    if (choice == sub_model_choices().end()) break;    // the fix's own keywords begin
    if (iarg + 1 >= narg)
      error->all(FLERR, iarg, "Fix {}: missing model name after '{}'", style, word);
    const std::string name = arg[iarg + 1];
    if (std::find(choice->names.begin(), choice->names.end(), name) == choice->names.end())
      error->all(FLERR, iarg + 1, "Fix {}: unsupported {} model '{}' (use {})", style, word, name,
                 join(choice->names));
    probe.construct_sub_model(name, choice->type);
    const int n = probe.sub_models[choice->type]->num_coeffs;
    if (iarg + 2 + n > narg)
      error->all(FLERR, iarg, "Fix {}: {} model {} needs {} coefficients", style, word, name, n);
    for (int k = 0; k < n; ++k) {
      if (strcmp(arg[iarg + 2 + k], "NULL") == 0) continue;
      // Stiffnesses, damping ratios and friction coefficients are all >= 0.
      if (numeric_arg(narg, arg, iarg + 2 + k, word + " " + name + " coefficient") < 0.0)
        error->all(FLERR, iarg + 2 + k, "Fix {}: {} {} coefficient must be >= 0, got '{}'", style,
                   word, name, arg[iarg + 2 + k]);
    }
    model_words.insert(model_words.end(), arg + iarg, arg + iarg + 2 + n);
    if (choice->type == DAMPING) have_damping = true;
    if (choice->type == TANGENTIAL) have_tangential = true;
    iarg += 2 + n;
  }
  // The restitution is the coefficient of coeff_restitution damping; smooth
  // (frictionless) grains are the default.
  if (!have_damping) model_words.insert(model_words.end(), {"damping", "coeff_restitution"});
  if (!have_tangential)
    model_words.insert(model_words.end(), {"tangential", "linear_nohistory", "0.0", "0.0"});
  first_fix_keyword = iarg;
}

/* ---------------------------------------------------------------------- */

FixAnnulusBoundary::Surface &FixAnnulusBoundary::add_surface(const std::string &name,
                                                             double stiffness, double restitution,
                                                             double curvature_radius)
{
  std::vector<std::string> words = model_words;
  words[1] = fmt::format("{:.17g}", stiffness);
  words[2] = fmt::format("{:.17g}", restitution);
  std::vector<char *> argv;
  for (auto &w : words) argv.push_back(&w[0]);
  const int nwords = static_cast<int>(argv.size());

  auto *model = new GranularModel(lmp);
  model->contact_type = WALL;
  // The words were checked in parse_granular_model(); what LAMMPS still
  // rejects (combinations of sub-models) is reported with the style's name.
  try {
    int iarg = model->add_sub_model(argv.data(), 0, nwords, NORMAL);
    while (iarg < nwords) {
      const std::string word = argv[iarg];
      if (word == "limit_damping") {
        model->limit_damping = 1;
        ++iarg;
        continue;
      }
      for (const auto &c : sub_model_choices())
        if (word == c.keyword) iarg = model->add_sub_model(argv.data(), iarg + 1, nwords, c.type);
    }
    model->init();
  } catch (LAMMPSException &e) {
    delete model;
    std::string reason = e.what();
    if (utils::strmatch(reason, "^ERROR: ")) reason = reason.substr(7);
    reason = reason.substr(0, reason.find(" ("));
    error->all(FLERR, "Fix {}: invalid contact model for the {}: {}", style, name, reason);
  }

  // History slots of the sub-models, laid out one after another.
  int next_index = 0;
  for (int m = 0; m < NSUBMODELS; m++) {
    model->sub_models[m]->history_index = next_index;
    next_index += model->sub_models[m]->size_history;
  }
  memory_slot = model->size_history;
  force_slot = memory_slot + 1;
  torque_slot = force_slot + 3;
  size_history = model->size_history + 1 + kForceValues;

  Surface s;
  s.name = name;
  s.restitution = restitution;
  s.stiffness = stiffness;
  s.curvature_radius = curvature_radius;
  s.model = model;
  restart_peratom = 1;
  if (!history_callbacks) {
    atom->add_callback(Atom::GROW);
    atom->add_callback(Atom::RESTART);
    history_callbacks = true;
    memory->create(last_state, std::max(atom->nmax, 1), kStateSize, "annulus:last_state");
    for (int i = 0; i < atom->nmax; i++) std::fill(last_state[i], last_state[i] + kStateSize, 0.0);
  }
  memory->create(s.history, std::max(atom->nmax, 1), size_history, "annulus:history");
  for (int i = 0; i < atom->nmax; i++) std::fill(s.history[i], s.history[i] + size_history, 0.0);
  surfaces.push_back(s);
  cached_totals.resize(surfaces.size());
  return surfaces.back();
}

/* ---------------------------------------------------------------------- */

int FixAnnulusBoundary::setmask()
{
  int mask = 0;
  mask |= POST_FORCE;
  mask |= POST_FORCE_RESPA;
  mask |= END_OF_STEP;    // records the state the step left, see run boundaries
  return mask;
}

/* ---------------------------------------------------------------------- */

double FixAnnulusBoundary::contact_time(const Surface &surface, double min_mass,
                                        double max_radius) const
{
  // Measure the law's stiffness from the model itself, so that every normal
  // model (and hertz/material's mixing) is covered.
  GranularModel *m = surface.model;
  const double probe_overlap = 1.0e-3 * max_radius;
  double zero[3] = {0.0, 0.0, 0.0};
  std::vector<double> scratch(std::max(size_history, 1), 0.0);
  m->dx[0] = m->dx[1] = 0.0;
  m->dx[2] = max_radius - probe_overlap;
  m->radi = max_radius;
  m->radj = surface.curvature_radius;
  m->meff = min_mass;
  m->vi = m->vj = m->omegai = m->omegaj = zero;
  m->history = scratch.data();
  m->history_update = 0;
  if (!m->check_contact()) return 0.0;
  m->calculate_forces();
  const double force = m->Fnormal;
  if (normal_law == annulus::NormalLaw::Hooke) {
    const double k = force / probe_overlap;
    return annulus::hooke_contact_time(k, min_mass,
                                       annulus::hooke_gamma_n(surface.restitution, k, min_mass));
  }
  if (impact_speed <= 0.0) return 0.0;
  const double k_hertz = force / std::pow(probe_overlap, 1.5);
  return annulus::hertz_contact_time(k_hertz, min_mass, impact_speed, surface.restitution);
}

/* ---------------------------------------------------------------------- */

void FixAnnulusBoundary::init()
{
  dt = update->dt;
  for (auto &s : surfaces) s.model->dt = dt;
  if (utils::strmatch(update->integrate_style, "^respa"))
    nlevels_respa = (dynamic_cast<Respa *>(update->integrate))->nlevels;
  warn_of_later_force_fixes();

  // Stability: how many steps resolve the shortest contact of each surface.
  double local[2] = {1.0e300, 0.0};    // smallest mass, largest radius
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->mask[i] & groupbit) {
      local[0] = std::min(local[0], atom->rmass[i]);
      local[1] = std::max(local[1], atom->radius[i]);
    }
  double min_mass, max_radius;
  MPI_Allreduce(&local[0], &min_mass, 1, MPI_DOUBLE, MPI_MIN, world);
  MPI_Allreduce(&local[1], &max_radius, 1, MPI_DOUBLE, MPI_MAX, world);
  if (max_radius <= 0.0 || min_mass <= 0.0 || comm->me != 0) return;
  if (normal_law == annulus::NormalLaw::Hertz && impact_speed <= 0.0) {
    error->warning(FLERR,
                   "Fix {}: cannot estimate the Hertz contact time without an impact speed; "
                   "set the impact_speed keyword",
                   style);
    return;
  }
  for (const auto &s : surfaces) {
    const double t_c = contact_time(s, min_mass, max_radius);
    if (std::isinf(t_c)) {
      error->warning(FLERR,
                     "Fix {}: a contact with the {} (restitution {:.3g}, {} law) is so strongly "
                     "damped that it does not end within 1e9 of its elastic time scales: grains "
                     "stick to it, and no timestep resolves its restitution",
                     style, s.name, s.restitution,
                     normal_law == annulus::NormalLaw::Hooke ? "hooke" : "hertz");
      continue;
    }
    if (!(t_c > 0.0)) continue;
    const double steps = t_c / dt;
    const double error_estimate =
        annulus::restitution_error_estimate(normal_law, s.restitution, steps);
    // Beyond 10% the estimate extrapolates far past the measurements.
    const std::string how_much = error_estimate > 0.1
                                     ? std::string("more than 10%")
                                     : fmt::format("about {:.2g}%", 100.0 * error_estimate);
    if (error_estimate > kRestitutionErrorWarning)
      error->warning(FLERR,
                     "Fix {}: the timestep resolves a contact with the {} in only {:.1f} steps "
                     "(t_c = {:.4g}, dt = {:.4g}): its restitution {:.3g} may be off by {} "
                     "({} law, measured); {:.0f} steps keep it below {:.2g}%",
                     style, s.name, steps, t_c, dt, s.restitution, how_much,
                     normal_law == annulus::NormalLaw::Hooke ? "hooke" : "hertz",
                     std::ceil(annulus::steps_for_restitution_error(normal_law, s.restitution,
                                                                    kRestitutionErrorWarning)),
                     100.0 * kRestitutionErrorWarning);
  }
}

/* ----------------------------------------------------------------------
   The end-of-step damping solves for the velocity at the end of the step
   from the forces already on the grain: those of fixes defined later are
   added after it and missed (a grain resting on the base under gravity
   defined later settles too deep, and its contact restitution drifts).
------------------------------------------------------------------------- */

void FixAnnulusBoundary::warn_of_later_force_fixes()
{
  if (order_warned || comm->me != 0) return;
  const auto &fixes = modify->get_fix_list();
  bool after = false;
  for (int k = 0; k < static_cast<int>(fixes.size()); k++) {
    Fix *fix = fixes[k];
    if (fix == this) {
      after = true;
      continue;
    }
    if (!after || !(modify->fmask[k] & POST_FORCE)) continue;
    // The other boundary fixes of the package push along other normals (or
    // cannot touch the same grain at once), and are told of in their turn.
    if (utils::strmatch(fix->style, "^annulus/")) continue;
    order_warned = true;
    error->warning(FLERR,
                   "Fix {}: fix {} (style {}) is defined after this fix, so its forces are added "
                   "after it and the end-of-step damping of the contacts does not see them{}; "
                   "define fix {} before fix {} (fixes add their forces in the order they are "
                   "defined)",
                   style, fix->id, fix->style,
                   utils::strmatch(fix->style, "^gravity")
                       ? " (a grain resting on a surface settles too deep)"
                       : "",
                   fix->id, id);
    return;
  }
}

/* ---------------------------------------------------------------------- */

double FixAnnulusBoundary::simulation_time() const
{
  return update->atime + static_cast<double>(update->ntimestep - update->atimestep) * update->dt;
}

/* ---------------------------------------------------------------------- */

void FixAnnulusBoundary::setup(int vflag)
{
  for (auto &s : surfaces) {
    s.overlap_warned = false;
    s.run_max_overlap = 0.0;
  }
  if (utils::strmatch(update->integrate_style, "^verlet")) {
    post_force(vflag);
  } else {
    auto *respa = dynamic_cast<Respa *>(update->integrate);
    respa->copy_flevel_f(nlevels_respa - 1);
    post_force_respa(vflag, nlevels_respa - 1, 0);
    respa->copy_f_flevel(nlevels_respa - 1);
  }
}

/* ---------------------------------------------------------------------- */

void FixAnnulusBoundary::post_force_respa(int vflag, int ilevel, int /*iloop*/)
{
  if (ilevel == nlevels_respa - 1) post_force(vflag);
}

/* ---------------------------------------------------------------------- */

void FixAnnulusBoundary::reset_dt()
{
  dt = update->dt;
  for (auto &s : surfaces) s.model->dt = dt;
}

/* ----------------------------------------------------------------------
   Run boundaries. LAMMPS's setup of a run recomputes every force from the
   current state, and the velocity it holds then is the end-of-step one, not
   the half-step one the contact model and the end-of-step damping take,
   while the timing of a contact's first and last step (apply_contact(),
   end_contact()) is a property of the step, not of the state. A setup that
   re-evaluated the contacts would apply another force than the last step
   did, and a script of many short runs would get other physics than one
   run (issue 15, item 8). So each step records what it applied and the
   state it left (end_of_step()); at setup an atom whose position, velocity,
   angular velocity and time are those bit for bit gets the same force and
   torque again, as with "run N pre no", which keeps the forces. Any other
   atom (the first run, an atom moved, given a velocity or inserted between
   runs, a changed time) is evaluated afresh, with its velocity taken as the
   end-of-step velocity it is. A setup changes no contact's history, but
   forgets the contact of an atom moved out of it between runs.
------------------------------------------------------------------------- */

const std::vector<int> &FixAnnulusBoundary::begin_contacts()
{
  totals_valid = false;
  const int update_history = update->setupflag ? 0 : 1;
  for (auto &s : surfaces) {
    s.stored = 0.0;
    s.max_overlap = 0.0;
    s.contacts = 0.0;
    s.model->history_update = update_history;
  }
  const std::vector<int> &list = contact_candidates();
  if (!update->setupflag) {
    // This step's forces replace the last step's.
    for (int i : list)
      for (auto &s : surfaces)
        std::fill(s.history[i] + force_slot, s.history[i] + size_history, 0.0);
    return list;
  }

  replayed.assign(atom->nlocal, 0);
  const double now = simulation_time();
  double **x = atom->x, **v = atom->v, **omega = atom->omega;
  for (int i : list) {
    const double *state = last_state[i];
    if (state[kStateValid] == 0.0) continue;
    bool same = std::fabs(state[kStateTime] - now) <= 1.0e-9 * update->dt;
    for (int k = 0; k < 3 && same; k++)
      same = state[k] == x[i][k] && state[3 + k] == v[i][k] && state[6 + k] == omega[i][k];
    if (!same) continue;
    replayed[i] = 1;
    for (auto &s : surfaces)
      for (int k = 0; k < 3; k++) {
        atom->f[i][k] += s.history[i][force_slot + k];
        atom->torque[i][k] += s.history[i][torque_slot + k];
      }
  }
  return list;
}

/* ---------------------------------------------------------------------- */

void FixAnnulusBoundary::end_of_step()
{
  // The state this step left, for the next run's setup (see above); only
  // candidates can hold a force of this step.
  double **x = atom->x, **v = atom->v, **omega = atom->omega;
  const double now = simulation_time();
  for (int i : candidates) {
    double *state = last_state[i];
    for (int k = 0; k < 3; k++) {
      state[k] = x[i][k];
      state[3 + k] = v[i][k];
      state[6 + k] = omega[i][k];
    }
    state[kStateTime] = now;
    state[kStateValid] = 1.0;
  }
}

/* ---------------------------------------------------------------------- */

void FixAnnulusBoundary::apply_force(Surface &surface, int i, const double force[3],
                                     const double torque[3])
{
  if (replaying(i)) return;    // the setup gave it the last step's force already
  MathExtra::add3(atom->f[i], force, atom->f[i]);
  MathExtra::add3(atom->torque[i], torque, atom->torque[i]);
  if (update->setupflag) return;
  double *memory = surface.history[i];
  for (int k = 0; k < 3; k++) {
    memory[force_slot + k] += force[k];
    memory[torque_slot + k] += torque[k];
  }
}

/* ---------------------------------------------------------------------- */

const std::vector<int> &FixAnnulusBoundary::contact_candidates()
{
  // The bound on displacements holds only when LAMMPS checks them every
  // step and rebuilds when needed (not with neigh_modify once yes), and the
  // list only while group membership cannot change.
  const bool bounded = neighbor->dist_check && neighbor->every == 1 && neighbor->delay == 0 &&
                       !neighbor->build_once && !group->dynamic[igroup];
  const bool stale = !bounded || update->setupflag || neighbor->ago == 0 || candidates_step < 0 ||
                     candidates_nlocal != atom->nlocal;
  if (!stale) return candidates;

  const double margin = bounded ? neighbor->skin : 0.0;
  const int *mask = atom->mask;
  double **x = atom->x, **v = atom->v;
  const double *radius = atom->radius, *rmass = atom->rmass;
  candidates.clear();
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    // A NaN position defeats every geometric test (and LAMMPS's neighbor
    // check, so that it stays put): stop here rather than let it spread.
    if (!(std::isfinite(x[i][0]) && std::isfinite(x[i][1]) && std::isfinite(x[i][2]) &&
          std::isfinite(v[i][0]) && std::isfinite(v[i][1]) && std::isfinite(v[i][2])))
      error->one(FLERR,
                 "Fix {}: atom {} has a non-finite position ({}, {}, {}) or velocity "
                 "({}, {}, {}) on step {}",
                 style, atom->tag[i], x[i][0], x[i][1], x[i][2], v[i][0], v[i][1], v[i][2],
                 update->ntimestep);
    // A point particle never touches a surface (it would pass through it
    // and be reported as crossing it), and a massless one has no dynamics.
    if (!(radius[i] > 0.0 && std::isfinite(radius[i]) && rmass[i] > 0.0 && std::isfinite(rmass[i])))
      error->one(FLERR,
                 "Fix {}: atom {} has radius {} and mass {}: the boundary fixes need grains "
                 "of finite radius > 0 and mass > 0 (set their diameter and mass or density)",
                 style, atom->tag[i], radius[i], rmass[i]);
    // Atoms that touched a surface on the last step stay: their contact's
    // end is settled this step.
    bool touched = false;
    for (const auto &s : surfaces) touched = touched || touched_last_step(s, i);
    if (touched || may_touch(i, margin)) {
      candidates.push_back(i);
    } else {
      for (auto &s : surfaces) forget_contact(s, i);
      last_state[i][kStateValid] = 0.0;
    }
  }
  candidates_step = update->ntimestep;
  candidates_nlocal = atom->nlocal;
  return candidates;
}

/* ---------------------------------------------------------------------- */

void FixAnnulusBoundary::forget_contact(Surface &surface, int i)
{
  std::fill(surface.history[i], surface.history[i] + size_history, 0.0);
}

/* ---------------------------------------------------------------------- */

void FixAnnulusBoundary::end_contact(Surface &surface, int i, const double wall_to_centre[3],
                                     const double wall_velocity[3])
{
  const double damping = surface.history[i][memory_slot];
  forget_contact(surface, i);
  // At a setup this is an atom moved out of a contact between runs (one
  // left as the last step left it is still in contact): nothing to credit.
  if (damping == 0.0 || update->setupflag) return;

  // The contact ended between the last step and this one. x moved by v dt
  // (v the half-step velocity LAMMPS holds now), so it ended gap / v_n ago:
  // dt/2 - gap / v_n of this step's interval [t - dt/2, t + dt/2] was still
  // in contact, and when that is negative the last step's interval was not
  // all in contact either, and its damping impulse is taken back in part.
  const double distance = MathExtra::len3(wall_to_centre);
  double normal[3];
  MathExtra::scale3(1.0 / distance, wall_to_centre, normal);
  const double gap = distance - atom->radius[i];
  double relative[3];
  MathExtra::sub3(atom->v[i], wall_velocity, relative);
  const double separating = MathExtra::dot3(relative, normal);
  if (separating <= 0.0) return;
  const double weight = std::max(-0.5, 0.5 - gap / (separating * dt));
  const double c = damping * weight;
  const double half_kick = 0.5 * dt / atom->rmass[i];
  const double end_speed =
      (separating + half_kick * MathExtra::dot3(atom->f[i], normal)) / (1.0 + half_kick * c);
  const double force = -c * end_speed;
  double applied[3];
  const double no_torque[3] = {0.0, 0.0, 0.0};
  MathExtra::scale3(force, normal, applied);
  apply_force(surface, i, applied, no_torque);
  surface.work += dt * force * MathExtra::dot3(normal, wall_velocity);
  surface.dissipated -= dt * force * end_speed;
}

/* ---------------------------------------------------------------------- */

void FixAnnulusBoundary::apply_contact(Surface &surface, int i, const double wall_to_centre[3],
                                       const double wall_velocity[3])
{
  GranularModel *m = surface.model;
  double vwall[3] = {wall_velocity[0], wall_velocity[1], wall_velocity[2]};
  double zero[3] = {0.0, 0.0, 0.0};
  const double radius = atom->radius[i];
  const bool setup = update->setupflag != 0;

  m->dx[0] = wall_to_centre[0];
  m->dx[1] = wall_to_centre[1];
  m->dx[2] = wall_to_centre[2];
  m->radi = radius;
  m->radj = surface.curvature_radius;
  if (!m->check_contact()) {
    end_contact(surface, i, wall_to_centre, wall_velocity);
    return;
  }
  m->meff = atom->rmass[i];
  m->vi = atom->v[i];
  m->vj = vwall;
  m->omegai = atom->omega[i];
  m->omegaj = zero;
  double *memory = surface.history[i];
  // The model's slots come first. A setup works on a copy: some sub-models
  // (twisting, the Coulomb limit of the tangential ones) rewrite the history
  // even when told not to update it.
  std::vector<double> scratch;
  if (setup) {
    scratch.assign(memory, memory + size_history);
    m->history = scratch.data();
  } else {
    m->history = memory;
  }
  m->calculate_forces();

  // Two first-order errors of the damping as LAMMPS applies it, fixed here:
  // - it uses the half-step velocity; velocity Verlet proper needs the one
  //   at the end of the step, v_n(t+dt) = v_n(t+dt/2) + dt/(2m) [F_el +
  //   F_other - c v_n(t+dt)], linear in v_n(t+dt) and solved exactly;
  // - a step's damping impulse is c v dt, as if the contact covered the
  //   step's whole interval [t - dt/2, t + dt/2]. On the first step of a
  //   contact it began delta/|v_n| ago (x moved by v dt), which is credited
  //   instead of dt/2 for the first half; the contact's end is credited by
  //   end_contact() on the step after the last one.
  // Together they take the worst restitution error at e = 0.2, dt = t_c/100
  // from 2.4% to 0.1% (Hooke) and from 1.6% to 0.4% (Hertz); see
  // bench/restitution. At a setup evaluated afresh the velocity is already
  // the end-of-step one: no solve.
  double force[3] = {m->forces[0], m->forces[1], m->forces[2]};
  const double damping = m->damping_model->get_damp_prefactor();    // F_damp = -c v_n
  double normal_speed = m->vnnr;
  double normal_force = m->Fntot;
  if (damping != 0.0) {
    double before = 0.5;
    if (memory[memory_slot] == 0.0 && m->vnnr < 0.0)
      before = std::min(1.0, m->delta / (-m->vnnr * dt));
    const double c = damping * (before + 0.5);
    const double half_kick = 0.5 * dt / m->meff;
    const double other_force = MathExtra::dot3(atom->f[i], m->nx);
    if (!setup)
      normal_speed = (m->vnnr + half_kick * (m->Fnormal + other_force)) / (1.0 + half_kick * c);
    normal_force = m->Fnormal - c * normal_speed;
    if (m->limit_damping && normal_force < 0.0) normal_force = 0.0;
    const double change = normal_force - m->Fntot;
    for (int k = 0; k < 3; k++) force[k] += change * m->nx[k];
  }
  apply_force(surface, i, force, m->torquesi);
  // Remember the contact for the next step (a setup keeps the last step's).
  if (!setup) memory[memory_slot] = (damping != 0.0) ? damping : 1.0e-300;

  surface.contacts += 1.0;
  const double overlap = m->delta / (2.0 * radius);
  surface.max_overlap = std::max(surface.max_overlap, overlap);
  surface.run_max_overlap = std::max(surface.run_max_overlap, overlap);
  if (overlap > kOverlapWarning && !surface.overlap_warned) {
    surface.overlap_warned = true;
    error->warning(FLERR,
                   "Fix {}: atom {} overlaps the {} by {:.3g} of its diameter on step {} "
                   "(warned above {:.3g}, once per run): the contact is too soft, the grain "
                   "started inside the surface, or the timestep is too large",
                   style, atom->tag[i], surface.name, overlap, update->ntimestep, kOverlapWarning);
  }
  surface.stored += m->Fnormal * m->delta / (force_exponent + 1.0);
  if (!setup) {
    surface.work += dt * MathExtra::dot3(force, vwall);
    // Dissipation is the power of everything but the elastic normal force:
    // normal damping, and the tangential force and the torques (friction,
    // rolling, twisting) against the grain's motion relative to the surface.
    double tangential[3], relative[3];
    for (int k = 0; k < 3; k++) {
      tangential[k] = force[k] - normal_force * m->nx[k];
      relative[k] = atom->v[i][k] - vwall[k];
    }
    surface.dissipated -=
        dt * ((normal_force - m->Fnormal) * normal_speed + MathExtra::dot3(tangential, relative) +
              MathExtra::dot3(m->torquesi, atom->omega[i]));
  }
}

/* ---------------------------------------------------------------------- */

const FixAnnulusBoundary::Totals &FixAnnulusBoundary::totals(int surface_index)
{
  if (!totals_valid || totals_step != update->ntimestep) {
    const int n = static_cast<int>(surfaces.size());
    std::vector<double> sums(4 * n), sums_all(4 * n), maxima(2 * n), maxima_all(2 * n);
    for (int k = 0; k < n; k++) {
      sums[4 * k + 0] = surfaces[k].work;
      sums[4 * k + 1] = surfaces[k].dissipated;
      sums[4 * k + 2] = surfaces[k].stored;
      sums[4 * k + 3] = surfaces[k].contacts;
      maxima[2 * k] = surfaces[k].max_overlap;
      maxima[2 * k + 1] = surfaces[k].run_max_overlap;
    }
    MPI_Allreduce(sums.data(), sums_all.data(), 4 * n, MPI_DOUBLE, MPI_SUM, world);
    MPI_Allreduce(maxima.data(), maxima_all.data(), 2 * n, MPI_DOUBLE, MPI_MAX, world);
    for (int k = 0; k < n; k++)
      cached_totals[k] = {sums_all[4 * k + 0], sums_all[4 * k + 1], sums_all[4 * k + 2],
                          maxima_all[2 * k],   sums_all[4 * k + 3], maxima_all[2 * k + 1]};
    totals_step = update->ntimestep;
    totals_valid = true;
  }
  return cached_totals[surface_index];
}

/* ---------------------------------------------------------------------- */

double FixAnnulusBoundary::compute_scalar()
{
  double stored = 0.0;
  for (int k = 0; k < static_cast<int>(surfaces.size()); k++) stored += totals(k).stored;
  return stored;
}

double FixAnnulusBoundary::total_work()
{
  double work = 0.0;
  for (int k = 0; k < static_cast<int>(surfaces.size()); k++) work += totals(k).work;
  return work;
}

double FixAnnulusBoundary::total_dissipated()
{
  double dissipated = 0.0;
  for (int k = 0; k < static_cast<int>(surfaces.size()); k++) dissipated += totals(k).dissipated;
  return dissipated;
}

/* ---------------------------------------------------------------------- */

double FixAnnulusBoundary::numeric_arg(int narg, char **arg, int iarg, const std::string &what)
{
  return AnnulusArgs::number(lmp, std::string("Fix ") + style, narg, arg, iarg, what);
}

double FixAnnulusBoundary::positive_arg(int narg, char **arg, int iarg, const std::string &what)
{
  const double value = numeric_arg(narg, arg, iarg, what);
  if (value <= 0.0)
    error->all(FLERR, iarg, "Fix {}: {} must be > 0, got '{}'", style, what, arg[iarg]);
  return value;
}

/* ----------------------------------------------------------------------
   per-atom data: one block of size_history per surface (the model's
   history, the damping prefactor of the last step's contact, the force and
   torque of the last step), then the state the last step left
------------------------------------------------------------------------- */

double FixAnnulusBoundary::memory_usage()
{
  return (double) atom->nmax * (size_history * surfaces.size() + kStateSize) * sizeof(double);
}

void FixAnnulusBoundary::grow_arrays(int nmax)
{
  for (auto &s : surfaces) memory->grow(s.history, nmax, size_history, "annulus:history");
  memory->grow(last_state, nmax, kStateSize, "annulus:last_state");
}

void FixAnnulusBoundary::copy_arrays(int i, int j, int /*delflag*/)
{
  for (auto &s : surfaces)
    for (int m = 0; m < size_history; m++) s.history[j][m] = s.history[i][m];
  for (int m = 0; m < kStateSize; m++) last_state[j][m] = last_state[i][m];
}

void FixAnnulusBoundary::set_arrays(int i)
{
  for (auto &s : surfaces) forget_contact(s, i);
  std::fill(last_state[i], last_state[i] + kStateSize, 0.0);
}

int FixAnnulusBoundary::pack_exchange(int i, double *buf)
{
  int n = 0;
  for (auto &s : surfaces)
    for (int m = 0; m < size_history; m++) buf[n++] = s.history[i][m];
  for (int m = 0; m < kStateSize; m++) buf[n++] = last_state[i][m];
  return n;
}

int FixAnnulusBoundary::unpack_exchange(int nlocal, double *buf)
{
  int n = 0;
  for (auto &s : surfaces)
    for (int m = 0; m < size_history; m++) s.history[nlocal][m] = buf[n++];
  for (int m = 0; m < kStateSize; m++) last_state[nlocal][m] = buf[n++];
  return n;
}

int FixAnnulusBoundary::pack_restart(int i, double *buf)
{
  int n = 1;
  for (auto &s : surfaces)
    for (int m = 0; m < size_history; m++) buf[n++] = s.history[i][m];
  for (int m = 0; m < kStateSize; m++) buf[n++] = last_state[i][m];
  buf[0] = n;    // other fixes skip our block by this count
  return n;
}

void FixAnnulusBoundary::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[nlocal][m]);
  const int count = static_cast<int>(extra[nlocal][m]);
  const double *block = &extra[nlocal][m + 1];
  const int nsurfaces = static_cast<int>(surfaces.size());
  set_arrays(nlocal);

  // The layout of the file's blocks: from its global record (restart(),
  // called first) or, for files of the first format, the one of this fix
  // without the stored forces and state.
  RestartLayout layout = restart_layout;
  if (!layout.known) {
    layout.old_format = true;
    layout.size_block = memory_slot + 1;
    layout.memory_slot = memory_slot;
    layout.copies = {{0, 0, memory_slot}};
  }
  const int expected = 1 + nsurfaces * layout.size_block + (layout.old_format ? 0 : kStateSize);
  if (count != expected) {
    if (layout.old_format)
      error->one(FLERR,
                 "Fix {}: the restart file holds {} contact-history values per grain and "
                 "surface, this fix's contact model keeps {}: the file was written with another "
                 "contact model (by an earlier version of the plugin, which did not store it); "
                 "give the model of the run that wrote it, or define the fix with another ID to "
                 "start without its contact histories and tallies",
                 style, (count - 1) / std::max(nsurfaces, 1) - 1, memory_slot);
    error->one(FLERR,
               "Fix {}: the restart file's per-atom block of atom {} has {} values where its "
               "layout gives {}: the file is damaged or was not written by this fix",
               style, atom->tag[nlocal], count, expected);
  }
  for (int k = 0; k < nsurfaces; k++) {
    const double *from = block + k * layout.size_block;
    double *to = surfaces[k].history[nlocal];
    for (const auto &c : layout.copies)
      for (int j = 0; j < c[2]; j++) to[c[1] + j] = from[c[0] + j];
    to[memory_slot] = from[layout.memory_slot];
    if (layout.forces)
      for (int j = 0; j < kForceValues; j++) to[force_slot + j] = from[layout.memory_slot + 1 + j];
  }
  if (layout.forces) {
    const double *state = block + nsurfaces * layout.size_block;
    for (int j = 0; j < kStateSize; j++) last_state[nlocal][j] = state[j];
  }
}

int FixAnnulusBoundary::size_restart(int /*nlocal*/)
{
  return 1 + size_history * static_cast<int>(surfaces.size()) + kStateSize;
}

int FixAnnulusBoundary::maxsize_restart()
{
  return size_restart(0);
}

/* ----------------------------------------------------------------------
   global restart: the cumulative tallies (summed over ranks), the layout of
   the per-atom contact history, a fingerprint of the model and geometry,
   and the derived fix's extras
------------------------------------------------------------------------- */

std::vector<double> FixAnnulusBoundary::restart_layout_values() const
{
  // size of a surface's block, the damping slot, then per sub-model type
  // its name code, the size and the index of its history.
  const GranularModel *m = surfaces.front().model;
  std::vector<double> values = {static_cast<double>(size_history), static_cast<double>(memory_slot),
                                static_cast<double>(NSUBMODELS)};
  for (int k = 0; k < NSUBMODELS; k++) {
    const GranSubMod *sub = m->sub_models[k];
    values.push_back(sub ? model_name_code(sub->name) : 0.0);
    values.push_back(sub ? sub->size_history : 0.0);
    values.push_back(sub ? sub->history_index : 0.0);
  }
  return values;
}

double FixAnnulusBoundary::restart_fingerprint() const
{
  std::string text = join(model_words) + "; " + geometry_description();
  for (const auto &s : surfaces)
    text += fmt::format("; {} {:.17g} {:.17g} {:.17g}", s.name, s.stiffness, s.restitution,
                        s.curvature_radius);
  return fingerprint_of(text);
}

void FixAnnulusBoundary::write_restart(FILE *fp)
{
  std::vector<double> list;
  list.push_back(-kRestartFormat);
  list.push_back(static_cast<double>(surfaces.size()));
  for (int k = 0; k < static_cast<int>(surfaces.size()); k++) {
    const Totals &t = totals(k);
    list.push_back(t.work);
    list.push_back(t.dissipated);
  }
  const std::vector<double> layout = restart_layout_values();
  list.insert(list.end(), layout.begin(), layout.end());
  list.push_back(restart_fingerprint());
  const std::vector<double> extra = restart_extra_values();
  list.insert(list.end(), extra.begin(), extra.end());
  if (comm->me == 0) {
    const int size = static_cast<int>(list.size() * sizeof(double));
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list.data(), sizeof(double), list.size(), fp);
  }
}

void FixAnnulusBoundary::restart(char *buf)
{
  auto *list = reinterpret_cast<double *>(buf);
  const bool old_format = list[0] > 0.0;
  if (!old_format && list[0] != -kRestartFormat)
    error->all(FLERR,
               "Fix {}: the restart file's record of this fix has format {}, this version of the "
               "plugin reads formats 1 and {}",
               style, -list[0], kRestartFormat);
  int at = old_format ? 0 : 1;
  const int n = static_cast<int>(list[at++]);
  if (n != static_cast<int>(surfaces.size()))
    error->all(FLERR, "Fix {}: restart file has {} surfaces, the fix defines {}", style, n,
               surfaces.size());
  for (int k = 0; k < n; k++) {
    // Totals live on rank 0 only, so that the sum over ranks is right.
    surfaces[k].work = (comm->me == 0) ? list[at + 2 * k] : 0.0;
    surfaces[k].dissipated = (comm->me == 0) ? list[at + 1 + 2 * k] : 0.0;
  }
  at += 2 * n;
  totals_valid = false;
  restart_layout = RestartLayout();
  if (old_format) {
    // No layout: unpack_restart() checks the block's size against this
    // model's history.
    read_restart_extra(list + at);
    return;
  }

  // The file's history layout against this fix's model, sub-model by
  // sub-model: the same model is copied; a model that keeps no history here
  // drops the file's; one that keeps a history here while the file's model
  // kept none starts from none, as a contact that begins now; two different
  // models that both keep one cannot be converted.
  RestartLayout &layout = restart_layout;
  layout.known = true;
  layout.size_block = static_cast<int>(list[at++]);
  layout.memory_slot = static_cast<int>(list[at++]);
  const int ntypes = static_cast<int>(list[at++]);
  const GranularModel *model = surfaces.front().model;
  bool same_layout = layout.size_block == size_history && layout.memory_slot == memory_slot &&
                     ntypes == NSUBMODELS;
  for (int k = 0; k < ntypes; k++) {
    const double code = list[at++];
    const int size = static_cast<int>(list[at++]);
    const int index = static_cast<int>(list[at++]);
    const GranSubMod *sub = k < NSUBMODELS ? model->sub_models[k] : nullptr;
    const int our_size = sub ? sub->size_history : 0;
    const bool same_model = sub && model_name_code(sub->name) == code && our_size == size;
    same_layout = same_layout && same_model && sub->history_index == index;
    if (our_size == 0 || size == 0) continue;
    if (!same_model)
      error->all(FLERR,
                 "Fix {}: the restart file holds the per-grain contact history of {} model {} "
                 "({} values per grain and surface), which {} model {} of this fix ({} values) "
                 "cannot use: give the {} model of the run that wrote the file, or define the "
                 "fix with another ID to start without the file's contact histories and tallies",
                 style, sub_model_kind(k), model_name_of_code(code), size, sub_model_kind(k),
                 sub->name, our_size, sub_model_kind(k));
    layout.copies.push_back({index, sub->history_index, size});
  }
  const double fingerprint = list[at++];
  read_restart_extra(list + at);
  // The forces of the file's last step are this fix's only with the same
  // model and geometry; otherwise the first setup evaluates them afresh.
  layout.forces = same_layout && fingerprint == restart_fingerprint();
}
