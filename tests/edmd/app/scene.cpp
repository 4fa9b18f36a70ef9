#include "scene.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <initializer_list>
#include <map>
#include <sstream>

namespace annulus::edmd::app {

namespace {

  // Random placement cannot reach dense packings (random sequential addition
  // of spheres jams near 0.38); above this the scene is rejected up front.
  constexpr double kMaxPlacementPackingFraction = 0.3;

  // Where the scene's values come from: the file, patched by --set options.
  struct Source {
    std::string file;
    std::vector<Override> overrides;

    // "<file>:<line>" of a node, or the --set option that wrote it (or a
    // mapping above it).
    std::string where(const std::string &path, const YAML::Node &node) const
    {
      for (auto it = overrides.rbegin(); it != overrides.rend(); ++it)
        if (path == it->key || path.rfind(it->key + ".", 0) == 0) return it->option;
      if (node.IsDefined() && node.Mark().line >= 0)
        return file + ":" + std::to_string(node.Mark().line + 1);
      return file;
    }
  };

  // A copy of a node in flow style throughout: a node read in block style
  // keeps that style when emitted, over the emitter's settings.
  YAML::Node flow_style(const YAML::Node &node)
  {
    YAML::Node copy = YAML::Clone(node);
    std::vector<YAML::Node> pending{copy};
    while (!pending.empty()) {
      YAML::Node n = pending.back();
      pending.pop_back();
      if (n.IsMap() || n.IsSequence()) n.SetStyle(YAML::EmitterStyle::Flow);
      if (n.IsMap())
        for (auto entry : n) pending.push_back(entry.second);
      else if (n.IsSequence())
        for (auto item : n) pending.push_back(item);
    }
    return copy;
  }

  // A value as the messages quote it, on one line.
  std::string describe(const YAML::Node &node)
  {
    if (!node.IsDefined() || node.IsNull()) return "nothing";
    if (node.IsScalar()) return "'" + node.Scalar() + "'";
    YAML::Emitter flow;
    flow << YAML::Flow << flow_style(node);
    std::string text = flow.c_str();
    std::replace(text.begin(), text.end(), '\n', ' ');
    return text;
  }

  bool is_none(const YAML::Node &node)
  {
    return node.IsNull() || (node.IsScalar() && node.Scalar() == "none");
  }

  // The units a quantity may be given in besides SI: {sigma: x} for lengths,
  // {periods: x} (drive periods) for times, {sqrt_g_sigma: x} for speeds.
  enum class Kind { Plain, Length, Time, Speed };

  struct Scales {
    double sigma = 0.0;     // grain diameter, once known
    double period = 0.0;    // drive period, 0 without a drive
    double gravity = 0.0;
  };

  // One mapping of the scene, read key by key with its dotted path.
  class Section {
   public:
    Section(const Source &source, const Scales &scales, YAML::Node node, std::string path) :
        source_(source), scales_(scales), node_(std::move(node)), path_(std::move(path))
    {
      if (node_.IsDefined() && !node_.IsNull() && !node_.IsMap())
        throw InputError(source_.where(path_, node_) + ": " +
                         (path_.empty() ? "the scene" : path_) +
                         " must be a mapping of keys to values (got " + describe(node_) + ")");
    }

    std::string key_path(const std::string &key) const
    {
      return path_.empty() ? key : path_ + "." + key;
    }
    bool present() const { return node_.IsDefined() && !node_.IsNull(); }
    bool has(const std::string &key) const { return present() && node(key).IsDefined(); }
    YAML::Node node(const std::string &key) const
    {
      const YAML::Node &self = node_;
      return present() ? self[key] : YAML::Node(YAML::NodeType::Undefined);
    }
    Section section(const std::string &key) const
    {
      return Section(source_, scales_, node(key), key_path(key));
    }

    // Where the key's value comes from and the value, or (absent) the
    // fallback quoted as the default.
    KeyOrigin origin(const std::string &key, const std::string &fallback) const
    {
      const YAML::Node value = node(key);
      if (value.IsDefined()) return {source_.where(key_path(key), value), describe(value)};
      return {source_.where(key_path(key), node_), "the default " + fallback};
    }

    [[noreturn]] void fail(const std::string &key, const std::string &what) const
    {
      const YAML::Node value = node(key);
      throw InputError(source_.where(key_path(key), value) + ": " + key_path(key) + " " + what +
                       " (got " + describe(value) + ")");
    }
    // Fails with a message that already names the key and its value.
    [[noreturn]] void fail_with(const std::string &key, const std::string &message) const
    {
      throw InputError(source_.where(key_path(key), node(key)) + ": " +
                       (path_.empty() ? "" : path_ + ".") + message);
    }
    [[noreturn]] void fail_missing(const std::string &key, const std::string &why = "") const
    {
      throw InputError(source_.where(key_path(key), node_) + ": missing key " + key_path(key) +
                       (why.empty() ? "" : " (" + why + ")"));
    }
    [[noreturn]] void fail_forbidden(const std::string &key, const std::string &why) const
    {
      fail(key, "is not allowed " + why);
    }

    void allow_only(std::initializer_list<const char *> known) const
    {
      allow_only(std::vector<const char *>(known));
    }
    void allow_only(const std::vector<const char *> &known) const
    {
      if (!present()) return;
      for (const auto &entry : node_) {
        const std::string key = entry.first.Scalar();
        if (std::none_of(known.begin(), known.end(), [&](const char *k) { return key == k; })) {
          std::string list;
          for (const char *k : known) list += std::string(list.empty() ? "" : ", ") + k;
          const std::string path = key_path(key);
          throw InputError(source_.where(path, entry.first) + ": unknown key " + path +
                           " (known keys" + (path_.empty() ? "" : " of " + path_) + ": " + list +
                           ")");
        }
      }
    }

    double number(const std::string &key, Kind kind = Kind::Plain) const
    {
      if (!has(key)) fail_missing(key);
      const YAML::Node value = node(key);
      double scale = 1.0, x = 0.0;
      YAML::Node plain = value;
      if (value.IsMap() && kind != Kind::Plain) {
        if (value.size() != 1) fail(key, "needs one unit key: " + unit_help(kind));
        const std::string unit = value.begin()->first.Scalar();
        plain.reset(value.begin()->second);    // rebinds; operator= would overwrite the scene
        scale = unit_scale(key, kind, unit);
      }
      if (!plain.IsScalar() || !YAML::convert<double>::decode(plain, x))
        fail(key, "must be a number" + (kind == Kind::Plain ? "" : " or " + unit_help(kind)));
      if (!std::isfinite(x)) fail(key, "must be a finite number");
      return x * scale;
    }
    double number(const std::string &key, Kind kind, double fallback) const
    {
      return has(key) ? number(key, kind) : fallback;
    }
    double positive(const std::string &key, Kind kind = Kind::Plain) const
    {
      const double x = number(key, kind);
      if (x <= 0.0) fail(key, "must be > 0");
      return x;
    }
    double positive(const std::string &key, Kind kind, double fallback) const
    {
      return has(key) ? positive(key, kind) : fallback;
    }
    double non_negative(const std::string &key, Kind kind, double fallback) const
    {
      const double x = number(key, kind, fallback);
      if (x < 0.0) fail(key, "must be >= 0");
      return x;
    }
    long long integer(const std::string &key, long long lo, long long hi, long long fallback) const
    {
      if (!has(key)) return fallback;
      long long x = 0;
      if (!node(key).IsScalar() || !YAML::convert<long long>::decode(node(key), x))
        fail(key, "must be a whole number");
      if (x < lo || x > hi)
        fail(key, "must be from " + std::to_string(lo) + " to " + std::to_string(hi));
      return x;
    }
    bool boolean(const std::string &key, bool fallback) const
    {
      if (!has(key)) return fallback;
      bool x = false;
      if (!node(key).IsScalar() || !YAML::convert<bool>::decode(node(key), x))
        fail(key, "must be true or false (yes/no)");
      return x;
    }
    std::string word(const std::string &key, const std::string &fallback) const
    {
      if (!has(key)) return fallback;
      if (!node(key).IsScalar() || node(key).Scalar().empty()) fail(key, "must be a word");
      return node(key).Scalar();
    }
    // A pair [a, b] of quantities, a < b.
    std::pair<double, double> range(const std::string &key, Kind kind,
                                    std::pair<double, double> fallback) const
    {
      if (!has(key)) return fallback;
      const YAML::Node value = node(key);
      if (!value.IsSequence() || value.size() != 2) fail(key, "must be a pair [from, to]");
      YAML::Node pair;
      pair["from"] = value[0];
      pair["to"] = value[1];
      const Section items(source_, scales_, pair, key_path(key));
      const std::pair<double, double> r = {items.number("from", kind), items.number("to", kind)};
      if (r.second <= r.first) fail(key, "needs from < to");
      return r;
    }

   private:
    static std::string unit_help(Kind kind)
    {
      switch (kind) {
      case Kind::Length:
        return "{sigma: x} (grain diameters)";
      case Kind::Time:
        return "{periods: x} (drive periods)";
      case Kind::Speed:
        return "{sqrt_g_sigma: x}";
      default:
        return "";
      }
    }
    double unit_scale(const std::string &key, Kind kind, const std::string &unit) const
    {
      if (kind == Kind::Length && unit == "sigma") return scales_.sigma;
      if (kind == Kind::Time && unit == "periods") {
        if (scales_.period <= 0.0) fail(key, "in periods needs a drive with amplitude > 0");
        return scales_.period;
      }
      if (kind == Kind::Speed && unit == "sqrt_g_sigma") {
        if (scales_.gravity <= 0.0) fail(key, "in sqrt_g_sigma needs gravity > 0");
        return std::sqrt(scales_.gravity * scales_.sigma);
      }
      fail(key, "has an unknown unit '" + unit + "'; use a number (SI) or " + unit_help(kind));
    }

    const Source &source_;
    const Scales &scales_;
    YAML::Node node_;
    std::string path_;
  };

  // yaml-cpp keeps every entry of a mapping but finds the first of equal
  // keys: a key given twice would silently lose its second value. `where`
  // gives the place of a node: its file line, or the --set option.
  void refuse_duplicate_keys(const YAML::Node &node, const std::string &path,
                             const std::function<std::string(const YAML::Node &)> &where)
  {
    if (node.IsMap()) {
      std::map<std::string, int> seen;    // key -> line
      for (const auto &entry : node) {
        const std::string key =
            entry.first.IsScalar() ? entry.first.Scalar() : describe(entry.first);
        const std::string child = path.empty() ? key : path + "." + key;
        const auto [first, fresh] = seen.emplace(key, entry.first.Mark().line + 1);
        if (!fresh)
          throw InputError(where(entry.first) + ": duplicate key " + child + " (given first" +
                           (first->second > 0 ? " at line " + std::to_string(first->second) : "") +
                           "; each key may be given once) (got " + describe(entry.second) + ")");
        refuse_duplicate_keys(entry.second, child, where);
      }
    } else if (node.IsSequence()) {
      for (std::size_t i = 0; i < node.size(); i++)
        refuse_duplicate_keys(node[i], path + "[" + std::to_string(i) + "]", where);
    }
  }

  // Writes --set KEY=VALUE into the document, creating missing mappings.
  void apply_override(YAML::Node &root, const Override &o)
  {
    YAML::Node value;
    try {
      value = YAML::Load(o.value);
    } catch (const YAML::Exception &e) {
      throw InputError(o.option + ": the value is not valid YAML (" + e.msg + ")");
    }
    refuse_duplicate_keys(value, o.key, [&](const YAML::Node &) { return o.option; });
    std::stringstream parts(o.key);
    std::vector<std::string> keys;
    for (std::string part; std::getline(parts, part, '.');) {
      if (part.empty()) throw InputError(o.option + ": the key has an empty part");
      keys.push_back(part);
    }
    YAML::Node parent;
    parent.reset(root);
    for (size_t i = 0; i + 1 < keys.size(); i++) {
      YAML::Node child = parent[keys[i]];
      if (child.IsDefined() && !child.IsNull() && !child.IsMap())
        throw InputError(o.option + ": " + keys[i] + " is not a mapping in the scene");
      if (!child.IsMap()) parent[keys[i]] = YAML::Node(YAML::NodeType::Map);
      YAML::Node next = parent[keys[i]];
      parent.reset(next);
    }
    parent[keys.back()] = value;
  }

  std::string resolve(const std::string &directory, const std::string &name)
  {
    const std::filesystem::path p(name);
    return p.is_absolute() ? name
                           : (std::filesystem::path(directory) / p).lexically_normal().string();
  }

  void read_restitution(const Section &s, EngineConfig &c)
  {
    const bool annulus = c.domain == Domain::Annulus;
    if (annulus)
      s.allow_only({"grain", "base", "inner", "outer", "lid"});
    else
      s.allow_only({"grain"});
    auto coefficient = [&](const char *key) {
      const double e = s.number(key);
      if (e < 0.0) s.fail(key, "must be >= 0 (values above 1 are accepted)");
      return e;
    };
    c.e_grain = coefficient("grain");
    if (!annulus) return;
    c.e_base = coefficient("base");
    c.e_inner = coefficient("inner");
    c.e_outer = coefficient("outer");
    c.e_lid = s.has("lid") ? coefficient("lid") : 1.0;
  }

  // Rough grains (docs/physics.rst section 8): friction.KIND.mu and
  // friction.KIND.beta0 for each kind of contact, smooth where absent.
  void read_friction(const Section &s, const Section &grains, EngineConfig &c)
  {
    const bool annulus = c.domain == Domain::Annulus;
    if (annulus)
      s.allow_only({"grain", "base", "inner", "outer", "lid"});
    else
      s.allow_only({"grain"});
    for (const ContactKind &k : kContactKinds) {
      const std::string key = k.tally == &Tallies::grain ? "grain" : k.name;
      if (!s.has(key)) continue;
      const Section contact = s.section(key);
      contact.allow_only({"mu", "beta0"});
      Roughness &r = c.*k.roughness;
      r.friction = contact.non_negative("mu", Kind::Plain, 0.0);
      if (!std::isfinite(r.friction)) contact.fail("mu", "must be finite");
      if (!contact.has("beta0"))
        contact.fail_missing("beta0", "the tangential restitution at sticking, in [-1, 1]");
      r.tangential_restitution = contact.number("beta0");
      if (!(r.tangential_restitution >= -1.0 && r.tangential_restitution <= 1.0))
        contact.fail("beta0", "must lie in [-1, 1] (-1: smooth, 1: perfectly rough)");
    }
    c.inertia = grains.number("inertia", Kind::Plain, 0.4);
    if (c.rotation() && !(c.inertia > 0.0 && std::isfinite(c.inertia)))
      grains.fail("inertia", "must be > 0: friction turns the grains, which needs their moment "
                             "of inertia I = inertia m (sigma/2)^2 (0.4 for a solid sphere)");
    if (c.rotation() && c.inertia > 2.0 / 3.0)
      grains.fail("inertia", "must be at most 2/3 (a thin spherical shell)");
  }

  // Output file names: absent keys take their default, 'none' disables one.
  std::string output_path(const Section &s, const std::string &key, const std::string &fallback,
                          const std::string &directory)
  {
    std::string name = fallback;
    if (s.has(key)) name = is_none(s.node(key)) ? "" : s.word(key, "");
    return name.empty() ? "" : resolve(directory, name);
  }

}    // namespace

Override parse_override(const std::string &assignment)
{
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--set " + assignment + ": needs KEY=VALUE, e.g. --set drive.amplitude=0.001");
  return {assignment.substr(0, eq), assignment.substr(eq + 1), "--set " + assignment};
}

double scene_speed_scale(const Scene &scene)
{
  const EngineConfig &c = scene.engine;
  double v = 0.0;
  if (c.domain == Domain::Annulus)
    v = std::max(std::sqrt(c.gravity * c.diameter), c.drive.peak_speed());
  if (!(v > 0.0) && scene.initial.data_file.empty()) v = std::sqrt(3.0) * scene.initial.velocity_sd;
  return v;
}

std::string end_time_problem(const Scene &scene, double v_ref, const std::string &which)
{
  const EngineConfig &c = scene.engine;
  const double t_end = scene.run.end_time();
  const std::string key =
      scene.run.averaging >= scene.run.equilibration ? "run.averaging" : "run.equilibration";
  if (v_ref > 0.0 && std::isfinite(v_ref)) {
    const double limit = kMaxRunTimeScales * c.diameter / v_ref;
    if (!(t_end <= limit))
      return scene.key_message(
          key, "makes the run end at t = " + format_number(t_end) +
                   " s, later than 10^6 sigma/v_ref = " + format_number(limit) +
                   " s (v_ref = " + format_number(v_ref) + " m/s, " + which +
                   "): beyond it the round-off of the event times alone makes overlaps of "
                   "about 1e-9 sigma, near the engine's limit");
  }
  if (c.domain == Domain::Annulus && (c.drive.amplitude() > 0.0 || c.flat_base)) {
    const std::string problem = c.drive.clock_problem(t_end);
    if (!problem.empty())
      return scene.key_message(key,
                               "makes the run end where the drive cannot follow it: " + problem);
  }
  return "";
}

std::string Scene::key_message(const std::string &key, const std::string &what) const
{
  const auto it = origins.find(key);
  const KeyOrigin origin = it != origins.end() ? it->second : KeyOrigin{path, "nothing"};
  return origin.where + ": " + key + " " + what + " (got " + origin.got + ")";
}

std::string format_number(double x)
{
  std::ostringstream s;
  s.precision(10);
  s << x;
  return s.str();
}

double Scene::grain_volume() const
{
  return M_PI * std::pow(engine.diameter, 3) / 6.0;
}

namespace {

  // The steps of load_scene, in the order the scene is read (the first
  // problem found is the one reported).

  // The scene file's mapping, with the --set options applied.
  YAML::Node read_scene_file(const std::string &path, const std::vector<Override> &overrides)
  {
    if (!std::filesystem::is_regular_file(path))
      throw InputError(path + ": cannot open the scene file (no such file)");
    YAML::Node root;
    try {
      root = YAML::LoadFile(path);
    } catch (const YAML::ParserException &e) {
      throw InputError(path + ":" + std::to_string(e.mark.line + 1) +
                       ": YAML syntax error: " + e.msg);
    } catch (const YAML::Exception &e) {
      throw InputError(path + ": cannot read the scene file: " + e.msg);
    }
    if (!root.IsDefined() || root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
    refuse_duplicate_keys(root, "", [&](const YAML::Node &key) {
      return path + ":" + std::to_string(key.Mark().line + 1);
    });
    if (root.IsMap())
      for (const auto &o : overrides) apply_override(root, o);
    return root;
  }

  // The grains' diameter (the unit of lengths in sigma) and mass.
  void read_grain_properties(const Section &grains, Scene &scene, Scales &scales)
  {
    EngineConfig &c = scene.engine;
    c.diameter = grains.positive("diameter");
    scales.sigma = c.diameter;
    if (grains.has("mass") && grains.has("density"))
      grains.fail("density", "cannot be given with grains.mass: give one of them");
    if (!grains.has("mass") && !grains.has("density"))
      grains.fail_missing("mass", "or grains.density");
    c.mass = grains.has("mass") ? grains.positive("mass")
                                : grains.positive("density") * scene.grain_volume();
    scene.origins["grains.diameter"] = grains.origin("diameter", "");
    if (grains.has("mass"))
      scene.origins["grains.mass"] = grains.origin("mass", "");
    else
      scene.origins["grains.density"] = grains.origin("density", "");
  }

  // An annulus or a periodic box.
  void read_domain(const Section &domain, const Source &source, const Scales &scales, Scene &scene)
  {
    EngineConfig &c = scene.engine;
    const std::string type = domain.word("type", "annulus");
    if (type == "annulus") {
      c.domain = Domain::Annulus;
      domain.allow_only({"type", "inner_radius", "outer_radius", "lid"});
      const double inner_radius = domain.non_negative("inner_radius", Kind::Length, 0.0);
      c.geometry = AnnulusGeometry(inner_radius, domain.positive("outer_radius", Kind::Length));
      scene.origins["domain.outer_radius"] = domain.origin("outer_radius", "");
      if (c.geometry.outer_radius() <= c.geometry.inner_radius() + c.diameter)
        domain.fail("outer_radius", "must exceed inner_radius + sigma = " +
                                        format_number(c.geometry.inner_radius() + c.diameter) +
                                        " m");
    } else if (type == "box") {
      c.domain = Domain::PeriodicBox;
      domain.allow_only({"type", "box"});
      if (!domain.has("box")) domain.fail_missing("box", "the periodic box lengths [Lx, Ly, Lz]");
      const YAML::Node box = domain.node("box");
      scene.origins["domain.box"] = domain.origin("box", "");
      if (!box.IsSequence() || box.size() != 3) domain.fail("box", "must be a list [Lx, Ly, Lz]");
      YAML::Node lengths;
      lengths["x"] = box[0];
      lengths["y"] = box[1];
      lengths["z"] = box[2];
      const Section edges(source, scales, lengths, domain.key_path("box"));
      for (int k = 0; k < 3; k++) {
        const char *axis = k == 0 ? "x" : k == 1 ? "y" : "z";
        c.box[k] = edges.number(axis, Kind::Length);
        if (c.box[k] < 2.0 * c.diameter) domain.fail("box", "lengths must be at least 2 sigma");
      }
    } else {
      domain.fail("type", "must be annulus or box");
    }
  }

  // The base's motion; its period is the unit of the times given in periods.
  void read_drive(const Section &drive, EngineConfig &c, Scales &scales)
  {
    drive.allow_only({"shape", "amplitude", "frequency", "phase", "flat_base"});
    DriveShape shape = DriveShape::Sawtooth;
    if (!parse_drive_shape(drive.word("shape", "sawtooth"), shape))
      drive.fail("shape", "must be sawtooth, ramp or sine");
    const double amplitude = drive.number("amplitude", Kind::Length);
    if (amplitude < 0.0) drive.fail("amplitude", "must be >= 0");
    const double frequency = drive.positive("frequency");
    c.drive = BaseDrive(shape, amplitude, frequency, drive.number("phase", Kind::Plain, 0.0));
    c.flat_base = drive.boolean("flat_base", false);
    if (amplitude > 0.0) scales.period = c.drive.period();
  }

  // A data file, or random placement in a height range with a velocity spread.
  void read_initial_state(const Section &initial, const std::string &scene_dir, Scene &scene)
  {
    const EngineConfig &c = scene.engine;
    const bool annulus = c.domain == Domain::Annulus;
    const double highest_base = c.base_top();
    initial.allow_only({"data_file", "height", "velocity_sd"});
    InitialSettings &init = scene.initial;
    if (initial.has("data_file")) {
      for (const char *key : {"height", "velocity_sd"})
        if (initial.has(key)) initial.fail_forbidden(key, "with initial.data_file");
      init.data_file = resolve(scene_dir, initial.word("data_file", ""));
      scene.origins["initial.data_file"] = {initial.origin("data_file", "").where,
                                            "'" + init.data_file + "'"};
      if (!std::filesystem::is_regular_file(init.data_file))
        initial.fail("data_file", "names no readable file (" + init.data_file + ")");
    } else {
      if (!initial.has("velocity_sd")) initial.fail_missing("velocity_sd", "or initial.data_file");
      init.velocity_sd = initial.non_negative("velocity_sd", Kind::Speed, 0.0);
      if (annulus) {
        std::tie(init.height_from, init.height_to) =
            initial.range("height", Kind::Length, {0.5 * c.diameter, 20.0 * c.diameter});
        if (init.height_from < 0.5 * c.diameter)
          initial.fail("height", "must start at least sigma/2 above the highest base position");
        if (c.lid_height < highest_base + init.height_to + 0.5 * c.diameter)
          initial.fail("height", "must end at least sigma/2 below the lid");
      } else if (initial.has("height")) {
        initial.fail_forbidden("height", "in a periodic box (grains fill the box)");
      }
    }
  }

  // The number of grains: a count, a packing fraction of the box, or those
  // of the initial data file; not too many to place at random.
  void read_grain_count(const Section &grains, Scene &scene)
  {
    const EngineConfig &c = scene.engine;
    const bool annulus = c.domain == Domain::Annulus;
    const InitialSettings &init = scene.initial;
    const double box_volume = c.box[0] * c.box[1] * c.box[2];
    if (grains.has("packing_fraction")) {
      if (annulus) grains.fail_forbidden("packing_fraction", "in the annulus; give grains.count");
      if (grains.has("count")) grains.fail("count", "and grains.packing_fraction: give only one");
      const double eta = grains.positive("packing_fraction");
      scene.origins["grains.packing_fraction"] = grains.origin("packing_fraction", "");
      scene.grains =
          static_cast<std::size_t>(std::llround(eta * box_volume / scene.grain_volume()));
      if (scene.grains == 0) grains.fail("packing_fraction", "gives no grain in the box");
    } else if (grains.has("count")) {
      scene.grains = static_cast<std::size_t>(grains.integer("count", 1, 100000000, 0));
      scene.origins["grains.count"] = grains.origin("count", "");
    } else if (init.data_file.empty()) {
      grains.fail_missing("count");
    }
    if (init.data_file.empty()) {
      const double ri = c.geometry.inner_radius(), ro = c.geometry.outer_radius();
      const double space =
          annulus ? M_PI * (ro * ro - ri * ri) * (init.height_to - init.height_from + c.diameter)
                  : box_volume;
      const double eta = scene.grains * scene.grain_volume() / space;
      if (eta > kMaxPlacementPackingFraction) {
        const char *key = grains.has("count") ? "count" : "packing_fraction";
        grains.fail(key, "is too many to place at random: packing fraction " + format_number(eta) +
                             " of the placement volume exceeds " +
                             format_number(kMaxPlacementPackingFraction) +
                             (annulus ? "; raise initial.height" : ""));
      }
    }
  }

  // The run's length, not beyond what the event times' round-off allows.
  void read_run_times(const Section &run, Scene &scene)
  {
    const EngineConfig &c = scene.engine;
    const bool annulus = c.domain == Domain::Annulus;
    run.allow_only({"equilibration", "averaging", "sample_interval", "max_events"});
    RunSettings &r = scene.run;
    r.equilibration = run.non_negative("equilibration", Kind::Time, 0.0);
    r.averaging = run.non_negative("averaging", Kind::Time, 0.0);
    if (r.end_time() <= 0.0) run.fail("averaging", "and run.equilibration must not both be 0");
    scene.origins["run.equilibration"] = run.origin("equilibration", "0");
    scene.origins["run.averaging"] = run.origin("averaging", "0");
    if (scene_speed_scale(scene) > 0.0) {
      const bool own = annulus && std::max(c.gravity, c.drive.peak_speed()) > 0.0;
      const std::string problem =
          end_time_problem(scene, scene_speed_scale(scene),
                           own ? "the larger of sqrt(g sigma) and the drive's peak speed"
                               : "sqrt(3) initial.velocity_sd");
      if (!problem.empty()) throw InputError(problem);
    }
    r.max_events = static_cast<std::uint64_t>(run.integer("max_events", 0, INT64_MAX, 0));
  }

  // The tracers' grains and interval, with output.tracers (their file).
  void read_tracers(const Section &output, Scene &scene)
  {
    OutputSettings &o = scene.output;
    if (o.tracers.empty()) {
      for (const char *key : {"tracer_ids", "tracer_interval"})
        if (output.has(key)) output.fail(key, "needs output.tracers, the file of the trajectory");
      return;
    }
    if (!(scene.run.averaging > 0.0))
      output.fail("tracers", "needs run.averaging > 0: the tracers are sampled over the "
                             "averaging window");
    if (!output.has("tracer_ids")) output.fail_missing("tracer_ids", "the grains to follow");
    if (!output.has("tracer_interval"))
      output.fail_missing("tracer_interval", "the time between two positions");
    const YAML::Node ids = output.node("tracer_ids");
    if (!ids.IsSequence() || ids.size() == 0)
      output.fail("tracer_ids", "must be a list of grain numbers, e.g. [0, 17]");
    for (std::size_t k = 0; k < ids.size(); k++) {
      long long id = -1;
      if (!ids[k].IsScalar() || !YAML::convert<long long>::decode(ids[k], id) || id < 0)
        output.fail("tracer_ids", "must hold whole numbers >= 0 (grains are numbered from 0)");
      const auto n = static_cast<std::size_t>(id);
      if (std::find(o.tracer_ids.begin(), o.tracer_ids.end(), n) != o.tracer_ids.end())
        output.fail("tracer_ids", "names grain " + std::to_string(id) + " twice");
      o.tracer_ids.push_back(n);
    }
    scene.origins["output.tracer_ids"] = output.origin("tracer_ids", "");
    o.tracer_interval = output.positive("tracer_interval", Kind::Time);
    const double lines = scene.run.averaging / o.tracer_interval * double(o.tracer_ids.size());
    if (!(lines <= kMaxTracerLines))
      output.fail("tracer_interval", "gives " + format_number(lines) +
                                         " lines of tracer positions over run.averaging, more "
                                         "than " +
                                         format_number(kMaxTracerLines));
  }

  // The output files (each key's origin kept for the messages) and their
  // intervals, bounded.
  void read_outputs(const Section &output, Scene &scene)
  {
    const bool annulus = scene.engine.domain == Domain::Annulus;
    const RunSettings &r = scene.run;
    output.allow_only({"directory", "fields", "log", "snapshot", "snapshot_interval", "data_file",
                       "equilibrated_data_file", "log_interval", "tracers", "tracer_ids",
                       "tracer_interval"});
    OutputSettings &o = scene.output;
    o.directory = output.word("directory", ".");
    const KeyOrigin directory = output.origin("directory", "'.'");
    // The origin of a file name: its key, else output.directory when that was
    // given (it makes the path), else the scene; the path as resolved.
    auto file_key = [&](const char *key, const std::string &fallback) {
      const std::string file = output_path(output, key, fallback, o.directory);
      KeyOrigin where = output.origin(key, "");
      if (!output.has(key) && output.has("directory")) where.where = directory.where;
      where.got = "'" + file + "'" + (output.has(key) ? "" : ", the default");
      scene.origins[std::string("output.") + key] = where;
      return file;
    };
    o.fields = file_key("fields", annulus ? "fields.txt" : "");
    if (!annulus && !o.fields.empty()) output.fail_forbidden("fields", "in a periodic box");
    o.log = file_key("log", "log.edmd");
    o.snapshot = file_key("snapshot", "final.snapshot");
    o.data_file = file_key("data_file", "final.data");
    o.equilibrated_data_file = file_key("equilibrated_data_file", "");
    o.tracers = file_key("tracers", "");
    o.log_interval = output.positive("log_interval", Kind::Time, o.log_interval);
    scene.origins["output.log_interval"] = output.origin("log_interval", "0.1");
    // Unbounded outputs are refused (issue 15, item 7): a log row costs a line
    // and a state check, so rows at every event would fill a disk.
    const double log_rows = r.end_time() / o.log_interval;
    if (!(log_rows <= kMaxLogRows))
      output.fail("log_interval", "gives " + format_number(log_rows) +
                                      " log rows up to t = " + format_number(r.end_time()) +
                                      " s, more than " + format_number(kMaxLogRows));
    if (output.has("snapshot_interval") && !is_none(output.node("snapshot_interval"))) {
      o.snapshot_interval = output.positive("snapshot_interval", Kind::Time);
      scene.origins["output.snapshot_interval"] = output.origin("snapshot_interval", "none");
      if (o.snapshot.empty())
        output.fail("snapshot_interval", "needs output.snapshot, the file the snapshots replace");
      const double snapshots = r.end_time() / o.snapshot_interval;
      if (!(snapshots <= kMaxSnapshots))
        output.fail("snapshot_interval", "gives " + format_number(snapshots) +
                                             " snapshots up to t = " + format_number(r.end_time()) +
                                             " s, more than " + format_number(kMaxSnapshots));
    }
    read_tracers(output, scene);
  }

  // The sampling interval of the fields, over run.averaging.
  void read_sampling(const Section &run, Scene &scene)
  {
    RunSettings &r = scene.run;
    if (r.averaging > 0.0) {
      if (!run.has("sample_interval")) run.fail_missing("sample_interval", "to sample the fields");
      r.sample_interval = run.positive("sample_interval", Kind::Time);
      if (r.sample_interval > r.averaging)
        run.fail("sample_interval", "must not exceed run.averaging");
      // The sample count is a whole number computed from this ratio.
      const double samples = r.averaging / r.sample_interval;
      if (!(samples <= kMaxSamples))
        run.fail("sample_interval", "gives " + format_number(samples) +
                                        " samples over run.averaging, more than " +
                                        format_number(kMaxSamples));
      scene.origins["run.sample_interval"] = run.origin("sample_interval", "");
    }
  }

  // The binning of the fields; the grid it gives.
  GridSpec read_binning(const Section &binning, Scene &scene)
  {
    const EngineConfig &c = scene.engine;
    if (binning.has("significance"))
      binning.fail("significance", "is now a key of the rolls section (rolls.significance)");
    binning.allow_only(
        {"dr", "dz", "z_hi", "weighting", "sectors", "block", "min_weight", "band", "reduced"});
    BinningSettings &b = scene.binning;
    b.dr = binning.positive("dr", Kind::Plain, b.dr);
    b.dz = binning.positive("dz", Kind::Plain, b.dz);
    b.z_hi = binning.number("z_hi", Kind::Length, 20.0 * c.diameter);
    const double z_lo = c.drive.mean_height();
    if (b.z_hi <= z_lo) binning.fail("z_hi", "must be above the base's mean height");
    const std::string weighting = binning.word("weighting", "centre");
    if (weighting != "centre" && weighting != "center" && weighting != "overlap")
      binning.fail("weighting", "must be centre, center or overlap");
    b.overlap_weighting = weighting == "overlap";
    b.sectors = static_cast<int>(binning.integer("sectors", 1, 100000, 1));
    b.block = static_cast<int>(binning.integer("block", 1, INT32_MAX, b.block));
    b.min_weight = binning.non_negative("min_weight", Kind::Plain, b.min_weight);
    const HeightBand band = default_temperature_band(z_lo, c.diameter);
    std::tie(b.band_lo, b.band_hi) = binning.range("band", Kind::Length, {band.lo, band.hi});
    b.reduced = binning.boolean("reduced", b.reduced);
    if (b.reduced && c.gravity <= 0.0) binning.fail("reduced", "needs gravity > 0");
    // The bin counts (issue 15, item 11: a huge ratio overflowed the int
    // count, and --check passed the scene).
    try {
      bin_count(c.geometry.inner_radius(), c.geometry.outer_radius(), b.dr * c.diameter);
    } catch (const std::invalid_argument &e) {
      binning.fail("dr", std::string("(in sigma) gives no usable radial bins: ") + e.what());
    }
    try {
      bin_count(z_lo, b.z_hi, b.dz * c.diameter);
    } catch (const std::invalid_argument &e) {
      binning.fail("dz", std::string("(in sigma) gives no usable height bins: ") + e.what());
    }
    const GridSpec spec = field_grid(scene);
    if (static_cast<double>(spec.nr) * spec.nz > static_cast<double>(kMaxBins))
      binning.fail("dr", "and binning.dz give " + std::to_string(spec.nr) + " x " +
                             std::to_string(spec.nz) + " bins, too many");
    return spec;
  }

  // The roll criterion: each key a field of RollCriterion, checked by the
  // core (whose message names the key and its value) as it is read, so that
  // an error is the key's just read.
  void read_roll_criterion(const Section &rolls, const GridSpec &spec, Scene &scene)
  {
    RollCriterion &criterion = scene.criterion;
    std::vector<const char *> names;
    for (const CriterionKey &key : kCriterionKeys) names.push_back(key.name);
    rolls.allow_only(names);
    for (const CriterionKey &key : kCriterionKeys) {
      criterion.*key.field = rolls.number(key.name, Kind::Plain, criterion.*key.field);
      const std::string invalid = criterion_error(criterion);
      if (!invalid.empty()) rolls.fail_with(key.name, invalid);
    }
    // Wall bands that do not fit the grid: an error when asked for, else no
    // roll analysis (the field files say why).
    const std::string unsuitable =
        criterion_error(criterion, CylindricalGrid(spec), scene.engine.diameter);
    if (!unsuitable.empty() && rolls.has("wall_band")) rolls.fail_with("wall_band", unsuitable);
  }

}    // namespace

Scene load_scene(const std::string &path, const std::vector<Override> &overrides)
{
  YAML::Node root = read_scene_file(path, overrides);
  const Source source{path, overrides};

  Scene scene;
  scene.path = path;
  EngineConfig &c = scene.engine;
  Scales scales;
  const Section top(source, scales, root, "");
  top.allow_only({"description", "grains", "domain", "gravity", "drive", "restitution", "friction",
                  "tc", "seed", "initial", "run", "binning", "rolls", "output"});
  const std::string scene_dir = std::filesystem::path(path).parent_path().string();

  // Grains first: sigma is the unit of the lengths given in diameters.
  const Section grains = top.section("grains");
  grains.allow_only({"diameter", "mass", "density", "count", "packing_fraction", "inertia"});
  read_grain_properties(grains, scene, scales);
  const Section domain = top.section("domain");
  read_domain(domain, source, scales, scene);
  const bool annulus = c.domain == Domain::Annulus;

  c.gravity = top.non_negative("gravity", Kind::Plain, annulus ? reference::kGravity : 0.0);
  if (!annulus && c.gravity != 0.0) top.fail("gravity", "must be 0 in a periodic box");
  scales.gravity = c.gravity;
  if (top.has("drive")) {
    if (!annulus) top.fail_forbidden("drive", "in a periodic box");
    read_drive(top.section("drive"), c, scales);
  }
  const double highest_base = c.base_top();
  if (annulus && domain.has("lid") && !is_none(domain.node("lid"))) {
    c.lid_height = domain.number("lid", Kind::Length);
    if (c.lid_height < highest_base + c.diameter)
      domain.fail("lid", "must be at least one sigma above the highest base position (" +
                             format_number(highest_base + c.diameter) + " m)");
  }

  if (!top.has("restitution")) top.fail_missing("restitution");
  read_restitution(top.section("restitution"), c);
  read_friction(top.section("friction"), grains, c);

  if (top.has("tc") && !(top.node("tc").IsScalar() && top.node("tc").Scalar() == "default")) {
    c.tc = top.non_negative("tc", Kind::Time, 0.0);
  } else {
    c.tc = Engine::default_tc(c);
  }
  scene.seed = static_cast<std::uint64_t>(top.integer("seed", 0, INT64_MAX, 1));

  read_initial_state(top.section("initial"), scene_dir, scene);
  read_grain_count(grains, scene);
  const Section run = top.section("run");
  read_run_times(run, scene);
  read_outputs(top.section("output"), scene);

  // Sampling and binning of the fields.
  // Without fields (output.fields: none) the binning and sampling keys are
  // not used, so that one option turns the fields off.
  const Section binning = top.section("binning");
  if (!annulus && binning.present()) top.fail_forbidden("binning", "in a periodic box");
  if (scene.output.fields.empty()) return scene;
  read_sampling(run, scene);
  const GridSpec spec = read_binning(binning, scene);
  read_roll_criterion(top.section("rolls"), spec, scene);
  return scene;
}

GridSpec field_grid(const Scene &scene)
{
  const EngineConfig &c = scene.engine;
  const BinningSettings &b = scene.binning;
  GridSpec spec;
  spec.r_lo = c.geometry.inner_radius();
  spec.r_hi = c.geometry.outer_radius();
  spec.z_lo = c.drive.mean_height();
  spec.z_hi = b.z_hi;
  // Whole bins: the widths are rounded so that the bins tile the ranges, by
  // the core's one conversion (compute annulus/bin's too), which refuses a
  // count beyond kMaxBins before it overflows an int.
  spec.nr = bin_count(spec.r_lo, spec.r_hi, b.dr * c.diameter);
  spec.nz = bin_count(spec.z_lo, spec.z_hi, b.dz * c.diameter);
  spec.ntheta = b.sectors;
  return spec;
}

FieldFileSettings field_file_settings(const Scene &scene)
{
  const EngineConfig &c = scene.engine;
  const BinningSettings &b = scene.binning;
  FieldFileSettings s;
  s.source = "annulus-edmd";
  s.reduced = b.reduced;
  s.diameter = c.diameter;
  s.mass = c.mass;
  s.gravity = c.gravity;
  s.band_lo = b.band_lo;
  s.band_hi = b.band_hi;
  s.overlap_weighting = b.overlap_weighting;
  s.samples_per_block = b.block;
  s.min_weight = b.min_weight;
  s.criterion = scene.criterion;
  s.window_start = scene.run.equilibration;
  s.block_duration = b.block * scene.run.sample_interval;
  set_walls(s, c.geometry, c.e_inner, c.e_outer);
  if (c.domain == Domain::Annulus) s.roll_z_min = roll_rows_bottom(c.base_top(), c.diameter);
  return s;
}

}    // namespace annulus::edmd::app
