// Scene files of annulus-edmd: a YAML description of one run (grains,
// domain, drive, restitutions, initial state, run times, binning, outputs),
// read into the engine's EngineConfig and the front end's run settings.
// The keys, units and defaults are documented in docs/annulus_edmd.rst.
#ifndef ANNULUS_EDMD_APP_SCENE_H
#define ANNULUS_EDMD_APP_SCENE_H

#include "annulus_binning.h"
#include "annulus_field_file.h"
#include "edmd_engine.h"

#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace annulus::edmd::app {

// A user error in the input, already formatted as "<where>: <what> (got
// <value>)", where <where> is "<file>:<line>" or the command-line option.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// One --set KEY=VALUE of the command line: KEY is a dotted path into the
// scene (e.g. drive.amplitude), VALUE is parsed as YAML (e.g. {sigma: 3.5}).
struct Override {
  std::string key;
  std::string value;
  std::string option;    // as the messages show it, e.g. "--set seed=3" or "--seed 3"
};
// Splits "KEY=VALUE"; throws InputError without '=' or with an empty key.
Override parse_override(const std::string &assignment);

struct InitialSettings {
  std::string data_file;    // LAMMPS data file (resolved path); empty: random placement
  // Random placement: grain centres at heights from height_from to height_to
  // above the highest base position (annulus), velocity components normal
  // with standard deviation velocity_sd.
  double height_from = 0.0, height_to = 0.0;
  double velocity_sd = 0.0;
};

struct RunSettings {
  double equilibration = 0.0;      // s, no sampling before this time
  double averaging = 0.0;          // s, sampling from equilibration to equilibration + averaging
  double sample_interval = 0.0;    // s, time between field samples
  std::uint64_t max_events = 0;    // 0: no limit
  double end_time() const { return equilibration + averaging; }
};

struct BinningSettings {
  double dr = 0.5, dz = 0.5;    // requested bin widths, in sigma
  double z_hi = 0.0;            // top of the grid (m); the bottom is the base's mean height
  bool overlap_weighting = false;
  int sectors = 1;
  int block = 10;
  double min_weight = 10.0;
  double band_lo = 0.0, band_hi = 0.0;    // absolute heights (m) of the radial profiles' band
  bool reduced = false;
};

// Resolved output paths; an empty path is not written.
struct OutputSettings {
  std::string directory;
  std::string fields, log, snapshot, data_file, equilibrated_data_file;
  double log_interval = 0.1;         // s
  double snapshot_interval = 0.0;    // s between periodic snapshots; 0: none
  // The tracer trajectory (empty: none): these grains' positions every
  // tracer_interval over the averaging window.
  std::string tracers;
  std::vector<std::size_t> tracer_ids;
  double tracer_interval = 0.0;    // s
};

// Where a key's value came from, for messages about it found after reading
// (an output that cannot be written, a snapshot of other grains): "<file>:
// <line>", the command-line option, or the scene file for a default; and the
// value as the messages quote it ('run/log.edmd', {sigma: 3}).
struct KeyOrigin {
  std::string where;
  std::string got;
};

// Bounds of what a scene may ask for (docs/annulus_edmd.rst): each is far
// above any study's needs and far below what would overflow a count, fill a
// disk or run forever.
constexpr double kMaxSamples = 1.0e8;          // field samples over the window
constexpr double kMaxLogRows = 1.0e6;          // rows of the log (~150 MB)
constexpr double kMaxSnapshots = 1.0e5;        // periodic snapshots over the run
constexpr double kMaxTracerLines = 1.0e8;      // lines of the tracer file (~8 GB)
constexpr double kMaxRunTimeScales = 1.0e6;    // end time, in sigma / v_ref

struct Scene {
  std::string path;    // the scene file
  EngineConfig engine;
  std::size_t grains = 0;    // 0 with a data file that gives the count
  std::uint64_t seed = 1;
  InitialSettings initial;
  RunSettings run;
  BinningSettings binning;    // used when output.fields is not empty
  RollCriterion criterion;    // of the roll analysis of the fields
  OutputSettings output;
  // The origins of the keys named by messages after reading: grains.count,
  // grains.diameter, grains.mass (or density), domain.outer_radius,
  // domain.box, initial.data_file, run.equilibration, run.averaging and
  // every output.* key.
  std::map<std::string, KeyOrigin> origins;
  // "<where>: <key> <what> (got <value>)", the program's error line for a
  // key of the scene.
  std::string key_message(const std::string &key, const std::string &what) const;
  double grain_volume() const;
  double density() const { return engine.mass / grain_volume(); }
};

// x with up to 10 significant digits, as the messages and the log write numbers.
std::string format_number(double x);

// v_ref, the speed scale of the engine's guards (docs/annulus_edmd.rst):
// the larger of sqrt(g sigma) and the drive's peak speed in the annulus,
// else sqrt(3) initial.velocity_sd; 0 when the scene has none (then the
// initial state's rms speed is used).
double scene_speed_scale(const Scene &scene);
// The error line when the run cannot end at the scene's end time, else "":
// the end must lie within kMaxRunTimeScales sigma / v_ref, beyond which the
// round-off of the event times (t 2^-52) alone makes overlaps of ~1e-9
// sigma, a tenth of the engine's limit, and within the drive clock's range
// (issue 15, item 7: run.averaging = 1e300 never ended). which: what v_ref is.
std::string end_time_problem(const Scene &scene, double v_ref, const std::string &which);

// Reads, overrides and validates a scene; throws InputError naming the file
// and line (or the --set option) of the offending key and its value.
Scene load_scene(const std::string &path, const std::vector<Override> &overrides = {});

// The binning of the fields: radial range R_i..R_o, heights from the base's
// mean height to z_hi, widths rounded to whole bins as compute annulus/bin does.
GridSpec field_grid(const Scene &scene);
// The headers of the field files (time is set when writing).
FieldFileSettings field_file_settings(const Scene &scene);

}    // namespace annulus::edmd::app

#endif
