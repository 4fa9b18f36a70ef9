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
  double log_interval = 0.1;    // s
};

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
  double grain_volume() const;
  double density() const { return engine.mass / grain_volume(); }
};

// x with up to 10 significant digits, as the messages and the log write numbers.
std::string format_number(double x);

// The highest and the lowest base height over a drive period (a flat base
// stays at its mean height).
double base_top(const EngineConfig &config);
double base_bottom(const EngineConfig &config);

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
