// Malformed input to fix annulus/base and fix annulus/wall.
//
// Every bad line must end in a LAMMPS ERROR whose headline (the first line of
// the message, without the "(file:line)" location) names the style and the
// offending value or the problem; no crash, no hang, nothing silently
// accepted. After the error the same LAMMPS instance must still take a
// correct line where LAMMPS allows it. Correct lines, including energy
// injecting walls (restitution > 1), must be accepted.
//
// Only the headline is searched: LAMMPS appends the echoed input line to the
// message, which would otherwise contain the offending word in every case.

#include "annulus_drive.h"
#include "lammps_session.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <csignal>
#include <cstring>
#include <string>
#include <unistd.h>
#include <vector>

using annulus_test::granular_box;
using annulus_test::LammpsSession;

namespace {

// ---------------------------------------------------------------------------
// A watchdog: a case that hangs ends the program with its name instead of
// blocking the test run.

constexpr unsigned kCaseTimeoutSeconds = 120;
const char *volatile current_case = "(none)";

extern "C" void on_watchdog(int)
{
  const char prefix[] = "\ntest_bad_input: HANG: case '";
  const char suffix[] = "' did not finish in time\n";
  const char *name = current_case;
  ssize_t ignored = write(STDERR_FILENO, prefix, sizeof(prefix) - 1);
  ignored = write(STDERR_FILENO, name, strlen(name));
  ignored = write(STDERR_FILENO, suffix, sizeof(suffix) - 1);
  (void) ignored;
  _exit(3);
}

class Watchdog {
 public:
  explicit Watchdog(const char *name)
  {
    current_case = name;
    std::signal(SIGALRM, on_watchdog);
    alarm(kCaseTimeoutSeconds);
  }
  ~Watchdog()
  {
    alarm(0);
    current_case = "(none)";
  }
  Watchdog(const Watchdog &) = delete;
  Watchdog &operator=(const Watchdog &) = delete;
};

// ---------------------------------------------------------------------------
// Set-up lines.

// Grains of 4 mm diameter; stiffness and timestep resolve a contact well.
constexpr double kHalfWidth = 0.2;
constexpr double kZlo = -0.05;
constexpr double kZhi = 0.3;
constexpr double kStiffness = 1000.0;
constexpr double kGrainRestitution = 0.9;
constexpr double kTimestep = 1.0e-5;

std::string box()
{
  return granular_box(kHalfWidth, kZlo, kZhi, kStiffness, kGrainRestitution, kTimestep);
}

// The granular box with another boundary ("p f f", ...).
std::string box_with_boundary(const std::string &boundary)
{
  std::string lines = box();
  const std::string fixed = "boundary f f f";
  const auto at = lines.find(fixed);
  if (at == std::string::npos) return "error: granular_box has no '" + fixed + "' line\n";
  return lines.replace(at, fixed.size(), "boundary " + boundary);
}

// The granular box in 2-d (which needs a periodic z).
std::string box_2d()
{
  std::string lines = box_with_boundary("f f p");
  const std::string units = "units si\n";
  return lines.replace(lines.find(units), units.size(), units + "dimension 2\n");
}

// A box of point particles without radius, rmass, omega or torque.
std::string atomic_box()
{
  return "units si\n"
         "atom_style atomic\n"
         "boundary f f f\n"
         "region box block -0.2 0.2 -0.2 0.2 -0.05 0.3\n"
         "create_box 1 box\n"
         "mass 1 1.0e-4\n";
}

// One grain of diameter 4 mm; grains must be created in ID order 1, 2, ...
std::string grain(int id, double x, double y, double z, double diameter = 0.004)
{
  return "create_atoms 1 single " + std::to_string(x) + " " + std::to_string(y) + " " +
         std::to_string(z) + " units box\n" + "set atom " + std::to_string(id) + " diameter " +
         std::to_string(diameter) + " density 2500\n";
}

// Correct fix lines (the ones a bad line is a corruption of).
const std::string kBase = "fix b all annulus/base granular hooke 1000 0.9 drive sine 0.001 50\n";
const std::string kWall = "fix w all annulus/wall granular hooke 1000 0.9 inner 0.05 outer 0.1\n";
const std::string kBaseAndRun = kBase + "run 0\n";
const std::string kWallAndRun = kWall + "run 0\n";

// Another base, for the styles that need to be told which base to take.
const std::string kSecondBase =
    "fix b2 all annulus/base granular hooke 1000 0.9 drive sine 0.001 50\n";

// An integrator that takes point particles.
const std::string kPointIntegrator = "unfix integrate\nfix integrate all nve\n";

// A grain well inside the annulus of kWall, above the base of kBase.
const std::string kGoodGrain = grain(1, 0.075, 0.0, 0.01);

// ---------------------------------------------------------------------------
// The table.

struct BadCase {
  const char *name;                     // test name suffix
  std::string setup;                    // lines that must pass first
  std::string bad;                      // lines that must fail
  std::vector<std::string> expected;    // substrings of the error headline (case-insensitive)
  std::string recovery;                 // lines that must pass afterwards ("" = none)
};

void PrintTo(const BadCase &c, std::ostream *os)
{
  *os << c.name;
}

std::string base_line(const std::string &args)
{
  return "fix b all annulus/base " + args + "\n";
}
std::string wall_line(const std::string &args)
{
  return "fix w all annulus/wall " + args + "\n";
}

const std::string kModel = "granular hooke 1000 0.9 ";
const std::string kDrive = " drive sine 0.001 50";
const std::string kRadii = " inner 0.05 outer 0.1";

std::vector<BadCase> bad_cases()
{
  const std::string B = "annulus/base", W = "annulus/wall";
  std::vector<BadCase> cases = {
      // ---- annulus/base: the contact model (shared parser) ----
      {"base_no_arguments", box(), base_line(""), {B, "missing argument"}, kBaseAndRun},
      {"base_missing_granular",
       box(),
       base_line("hooke 1000 0.9" + kDrive),
       {B, "'granular'", "'hooke'"},
       kBaseAndRun},
      {"base_granular_without_model",
       box(),
       base_line("granular"),
       {B, "missing normal contact model"},
       kBaseAndRun},
      {"base_unsupported_normal",
       box(),
       base_line("granular jkr 1000 0.9 0.3 0" + kDrive),
       {B, "unsupported normal contact model", "'jkr'"},
       kBaseAndRun},
      {"base_normal_missing_coefficient",
       box(),
       base_line("granular hooke 1000"),
       {B, "hooke", "needs 2 coefficients"},
       kBaseAndRun},
      {"base_stiffness_not_number",
       box(),
       base_line("granular hooke stiff 0.9" + kDrive),
       {B, "stiffness", "must be a number", "'stiff'"},
       kBaseAndRun},
      {"base_stiffness_negative",
       box(),
       base_line("granular hooke -1000 0.9" + kDrive),
       {B, "stiffness", "> 0", "'-1000'"},
       kBaseAndRun},
      {"base_restitution_zero",
       box(),
       base_line("granular hooke 1000 0" + kDrive),
       {B, "restitution", "> 0", "'0'"},
       kBaseAndRun},
      {"base_restitution_negative",
       box(),
       base_line("granular hooke 1000 -0.5" + kDrive),
       {B, "restitution", "> 0", "'-0.5'"},
       kBaseAndRun},
      {"base_restitution_not_number",
       box(),
       base_line("granular hooke 1000 e" + kDrive),
       {B, "restitution", "must be a number", "'e'"},
       kBaseAndRun},
      {"base_hertz_material_missing_poisson",
       box(),
       base_line("granular hertz/material 1e7 0.9" + kDrive),
       {B, "poisson", "'drive'"},
       kBaseAndRun},
      {"base_hertz_material_poisson_out_of_range",
       box(),
       base_line("granular hertz/material 1e7 0.9 1.5" + kDrive),
       {B, "poisson", "1.5"},
       kBaseAndRun},
      {"base_unsupported_damping",
       box(),
       base_line(kModel + "damping viscoelastic" + kDrive),
       {B, "unsupported damping model", "'viscoelastic'"},
       kBaseAndRun},
      {"base_unsupported_tangential",
       box(),
       base_line(kModel + "tangential hooke 0 0" + kDrive),
       {B, "unsupported tangential model", "'hooke'"},
       kBaseAndRun},
      {"base_tangential_without_name",
       box(),
       base_line(kModel + "tangential"),
       {B, "missing model name", "'tangential'"},
       kBaseAndRun},
      {"base_tangential_too_few_coefficients",
       box(),
       base_line(kModel + "tangential linear_history 1000 0.5"),
       {B, "linear_history", "needs 3 coefficients"},
       kBaseAndRun},
      {"base_tangential_coefficient_not_number",
       box(),
       base_line(kModel + "tangential linear_nohistory abc 0.5" + kDrive),
       {B, "tangential linear_nohistory coefficient", "must be a number", "'abc'"},
       kBaseAndRun},
      {"base_tangential_negative_friction",
       box(),
       base_line(kModel + "tangential linear_nohistory 0 -0.5" + kDrive),
       {B, "-0.5"},
       kBaseAndRun},
      {"base_unsupported_rolling",
       box(),
       base_line(kModel + "rolling spring 1 1 1" + kDrive),
       {B, "unsupported rolling model", "'spring'"},
       kBaseAndRun},
      {"base_unsupported_twisting",
       box(),
       base_line(kModel + "twisting tors 1 1" + kDrive),
       {B, "unsupported twisting model", "'tors'"},
       kBaseAndRun},
      {"base_heat_model",
       box(),
       base_line(kModel + "heat area 1" + kDrive),
       {B, "heat"},
       kBaseAndRun},

      // ---- annulus/base: the drive ----
      {"base_missing_drive",
       box(),
       base_line("granular hooke 1000 0.9"),
       {B, "'drive", "end of line"},
       kBaseAndRun},
      {"base_other_word_instead_of_drive",
       box(),
       base_line("granular hooke 1000 0.9 vibrate sine 0.001 50"),
       {B, "'drive", "'vibrate'"},
       kBaseAndRun},
      {"base_drive_too_few_values",
       box(),
       base_line(kModel + "drive sine 0.001"),
       {B, "'drive' needs a shape, an amplitude and a frequency"},
       kBaseAndRun},
      {"base_unknown_drive",
       box(),
       base_line(kModel + "drive square 0.001 50"),
       {B, "unknown drive shape", "'square'"},
       kBaseAndRun},
      {"base_amplitude_negative",
       box(),
       base_line(kModel + "drive sine -0.001 50"),
       {B, "amplitude", ">= 0", "'-0.001'"},
       kBaseAndRun},
      {"base_amplitude_not_number",
       box(),
       base_line(kModel + "drive sawtooth big 50"),
       {B, "amplitude", "must be a number", "'big'"},
       kBaseAndRun},
      {"base_frequency_zero",
       box(),
       base_line(kModel + "drive ramp 0.001 0"),
       {B, "frequency", "> 0", "'0'"},
       kBaseAndRun},
      {"base_frequency_negative",
       box(),
       base_line(kModel + "drive sine 0.001 -50"),
       {B, "frequency", "> 0", "'-50'"},
       kBaseAndRun},
      {"base_frequency_not_number",
       box(),
       base_line(kModel + "drive sine 0.001 fifty"),
       {B, "frequency", "must be a number", "'fifty'"},
       kBaseAndRun},
      {"base_frequency_infinite",
       box(),
       base_line(kModel + "drive sine 0.001 1e999"),
       {B, "frequency", "finite", "'1e999'"},
       kBaseAndRun},
      {"base_phase_missing_value",
       box(),
       base_line(kModel + "drive sine 0.001 50 phase"),
       {B, "missing value", "phase"},
       kBaseAndRun},
      {"base_phase_not_number",
       box(),
       base_line(kModel + "drive sine 0.001 50 phase x"),
       {B, "phase", "must be a number", "'x'"},
       kBaseAndRun},
      {"base_zero_not_number",
       box(),
       base_line(kModel + "drive sine 0.001 50 zero top"),
       {B, "zero", "must be a number", "'top'"},
       kBaseAndRun},
      {"base_time_origin_missing_value",
       box(),
       base_line(kModel + "drive sine 0.001 50 time_origin"),
       {B, "missing value", "time_origin"},
       kBaseAndRun},
      {"base_impact_speed_zero",
       box(),
       base_line(kModel + "drive sine 0.001 50 impact_speed 0"),
       {B, "impact_speed", "> 0", "'0'"},
       kBaseAndRun},
      {"base_impact_speed_negative",
       box(),
       base_line(kModel + "drive sine 0.001 50 impact_speed -2"),
       {B, "impact_speed", "'-2'"},
       kBaseAndRun},
      {"base_unknown_keyword",
       box(),
       base_line(kModel + "drive sine 0.001 50 amplitude 3"),
       {B, "unknown keyword", "'amplitude'"},
       kBaseAndRun},
      {"base_wall_keyword",
       box(),
       base_line(kModel + "drive sine 0.001 50 outer 0.1"),
       {B, "unknown keyword", "'outer'"},
       kBaseAndRun},

      // ---- annulus/base: the system ----
      {"base_periodic_z", box_with_boundary("f f p"), kBase, {B, "periodic z"}, kWallAndRun},
      {"base_atom_style_atomic",
       atomic_box(),
       kBase,
       {B, "radius", "rmass", "atom_style sphere"},
       "fix n all nve\nrun 0\n"},
      // Issue 15, item 10: 2-d was accepted, with 3-d volumes.
      {"base_dimension_2", box_2d(), kBase, {B, "needs a 3-d simulation", "dimension 2"}, ""},
      // Issue 15, item 12: a time origin the drive's clock cannot resolve
      // froze the base at its mean height while it imparted its velocity.
      {"base_time_origin_unresolved",
       box(),
       base_line(kModel + "drive sine 0.001 50 time_origin 1e300"),
       {B, "time origin 1e+300", "periods"},
       kBaseAndRun},
      // Issue 15, item 15: a nonzero number below the smallest double.
      {"base_number_underflows",
       box(),
       base_line(kModel + "drive sine 0.001 50 zero 1e-400"),
       {B, "mean base height", "'1e-400'", "too close to 0"},
       kBaseAndRun},
      // Issue 15, item 15: the base sinking below the box, or rising above
      // it, ended in LAMMPS's "Lost atoms".
      {"base_below_the_box",
       box() + kGoodGrain,
       base_line(kModel + "drive sine 0.001 50 zero -0.0495") + "run 0\n",
       {B, "lowest position z0 - A = -0.0505", "below the bottom of the box at z = -0.05"},
       "unfix b\n" + kBaseAndRun},
      {"base_above_the_box",
       box() + kGoodGrain,
       base_line(kModel + "drive sine 0.001 50 zero 0.3") + "run 0\n",
       {B, "highest position z0 + A = 0.301", "top of the box at z = 0.3"},
       "unfix b\n" + kBaseAndRun},
      // Issue 15, item 15: a zero-radius grain (moved by fix nve: fix
      // nve/sphere refuses point particles) fell through the base and was
      // reported as "the timestep is too large".
      {"base_zero_radius_grain",
       box() + kGoodGrain + grain(2, 0.075, 0.02, 0.01, 0.0) + kPointIntegrator,
       kBase + "run 6000\n",
       {B, "atom 2 has radius 0", "radius > 0"},
       "set atom 2 diameter 0.004 density 2500\nrun 1\n"},
      {"base_grain_below_base",
       box() + kGoodGrain + grain(2, 0.075, 0.02, -0.02),
       kBase + "run 1\n",
       {B, "atom 2 ", "below the base"},
       "set atom 2 z 0.01\nrun 1\n"},

      // ---- annulus/wall: the contact model (shared parser) ----
      {"wall_no_arguments", box(), wall_line(""), {W, "missing argument"}, kWallAndRun},
      {"wall_missing_granular",
       box(),
       wall_line(kRadii),
       {W, "'granular'", "'inner'"},
       kWallAndRun},
      {"wall_unsupported_normal",
       box(),
       wall_line("granular dmt 1000 0.9 0.3 0" + kRadii),
       {W, "unsupported normal contact model", "'dmt'"},
       kWallAndRun},
      {"wall_restitution_zero",
       box(),
       wall_line("granular hertz 1e6 0" + kRadii),
       {W, "restitution", "> 0", "'0'"},
       kWallAndRun},
      {"wall_unsupported_damping",
       box(),
       wall_line(kModel + "damping tsuji" + kRadii),
       {W, "unsupported damping model", "'tsuji'"},
       kWallAndRun},
      {"wall_unsupported_tangential",
       box(),
       wall_line(kModel + "tangential linear_nohistry 0 0" + kRadii),
       {W, "unsupported tangential model", "'linear_nohistry'"},
       kWallAndRun},
      {"wall_mindlin_null_stiffness_with_hooke",
       box(),
       wall_line(kModel + "tangential mindlin NULL 1.0 0.5" + kRadii),
       {W, "mindlin"},
       kWallAndRun},

      // ---- annulus/wall: radii ----
      {"wall_missing_inner",
       box(),
       wall_line(kModel + "outer 0.1"),
       {W, "missing 'inner"},
       kWallAndRun},
      {"wall_missing_outer",
       box(),
       wall_line(kModel + "inner 0.05"),
       {W, "missing 'outer"},
       kWallAndRun},
      {"wall_missing_both_radii",
       box(),
       wall_line("granular hooke 1000 0.9"),
       {W, "missing 'inner"},
       kWallAndRun},
      {"wall_inner_missing_value",
       box(),
       wall_line(kModel + "outer 0.1 inner"),
       {W, "missing value", "inner radius"},
       kWallAndRun},
      {"wall_outer_missing_value",
       box(),
       wall_line(kModel + "inner 0.05 outer"),
       {W, "missing value", "outer radius"},
       kWallAndRun},
      {"wall_inner_not_number",
       box(),
       wall_line(kModel + "inner small outer 0.1"),
       {W, "inner radius", "must be a number", "'small'"},
       kWallAndRun},
      {"wall_inner_negative",
       box(),
       wall_line(kModel + "inner -0.01 outer 0.1"),
       {W, "inner radius", ">= 0", "'-0.01'"},
       kWallAndRun},
      {"wall_outer_zero",
       box(),
       wall_line(kModel + "inner none outer 0"),
       {W, "outer radius", "> 0", "'0'"},
       kWallAndRun},
      {"wall_outer_negative",
       box(),
       wall_line(kModel + "inner none outer -0.1"),
       {W, "outer radius", "> 0", "'-0.1'"},
       kWallAndRun},
      {"wall_inner_equals_outer",
       box(),
       wall_line(kModel + "inner 0.1 outer 0.1"),
       {W, "inner radius 0.1", "smaller than outer radius 0.1"},
       kWallAndRun},
      {"wall_inner_above_outer",
       box(),
       wall_line(kModel + "inner 0.2 outer 0.1"),
       {W, "inner radius 0.2", "smaller than outer radius 0.1"},
       kWallAndRun},

      // ---- annulus/wall: keywords ----
      {"wall_inner_restitution_zero",
       box(),
       wall_line(kModel + kRadii + " restitution/inner 0"),
       {W, "inner-wall restitution", "> 0", "'0'"},
       kWallAndRun},
      {"wall_outer_restitution_negative",
       box(),
       wall_line(kModel + kRadii + " restitution/outer -1"),
       {W, "outer-wall restitution", "> 0", "'-1'"},
       kWallAndRun},
      {"wall_lid_restitution_not_number",
       box(),
       wall_line(kModel + kRadii + " lid 0.25 restitution/lid high"),
       {W, "lid restitution", "must be a number", "'high'"},
       kWallAndRun},
      {"wall_inner_stiffness_zero",
       box(),
       wall_line(kModel + kRadii + " stiffness/inner 0"),
       {W, "inner-wall stiffness", "> 0", "'0'"},
       kWallAndRun},
      {"wall_outer_stiffness_negative",
       box(),
       wall_line(kModel + kRadii + " stiffness/outer -5"),
       {W, "outer-wall stiffness", "> 0", "'-5'"},
       kWallAndRun},
      {"wall_lid_stiffness_missing_value",
       box(),
       wall_line(kModel + kRadii + " lid 0.25 stiffness/lid"),
       {W, "missing value", "lid stiffness"},
       kWallAndRun},
      {"wall_axis_one_value",
       box(),
       wall_line(kModel + kRadii + " axis 0.0"),
       {W, "missing value", "axis y0"},
       kWallAndRun},
      {"wall_axis_not_number",
       box(),
       wall_line(kModel + kRadii + " axis centre 0.0"),
       {W, "axis x0", "must be a number", "'centre'"},
       kWallAndRun},
      {"wall_lid_not_number",
       box(),
       wall_line(kModel + kRadii + " lid top"),
       {W, "lid height", "must be a number", "'top'"},
       kWallAndRun},
      {"wall_impact_speed_negative",
       box(),
       wall_line(kModel + kRadii + " impact_speed -1"),
       {W, "impact_speed", "> 0", "'-1'"},
       kWallAndRun},
      {"wall_unknown_keyword",
       box(),
       wall_line(kModel + kRadii + " radius 0.1"),
       {W, "unknown keyword", "'radius'"},
       kWallAndRun},
      {"wall_base_keyword",
       box(),
       wall_line(kModel + kRadii + " drive sine 0.001 50"),
       {W, "unknown keyword", "'drive'"},
       kWallAndRun},

      // ---- annulus/wall: the system ----
      {"wall_periodic_x", box_with_boundary("p f f"), kWall, {W, "periodic x"}, kBaseAndRun},
      {"wall_periodic_y", box_with_boundary("f p f"), kWall, {W, "periodic", "y"}, kBaseAndRun},
      {"wall_atom_style_atomic",
       atomic_box(),
       kWall,
       {W, "radius", "rmass", "atom_style sphere"},
       "fix n all nve\nrun 0\n"},
      // Issue 15, item 10.
      {"wall_dimension_2", box_2d(), kWall, {W, "needs a 3-d simulation", "dimension 2"}, ""},
      // Issue 15, item 15: walls or a lid outside the box lost atoms.
      {"wall_outer_wall_outside_the_box",
       box() + kGoodGrain,
       wall_line(kModel + "inner 0.05 outer 0.25") + "run 0\n",
       {W, "outer wall (radius 0.25", "reaches x = -0.25", "outside the box"},
       "unfix w\n" + kWallAndRun},
      {"wall_axis_puts_the_wall_outside_the_box",
       box() + grain(1, 0.15, 0.075, 0.01),
       wall_line(kModel + kRadii + " axis 0.15 0") + "run 0\n",
       {W, "reaches x = 0.25", "outside the box"},
       "unfix w\nset atom 1 x 0.075 y 0\n" + kWallAndRun},
      {"wall_lid_above_the_box",
       box() + kGoodGrain,
       wall_line(kModel + kRadii + " lid 0.35") + "run 0\n",
       {W, "lid at z = 0.35", "above the top of the box"},
       "unfix w\n" + kWallAndRun},
      {"wall_zero_radius_grain",
       box() + kGoodGrain + grain(2, -0.075, 0.0, 0.01, 0.0) + kPointIntegrator,
       kWall + "run 1\n",
       {W, "atom 2 has radius 0"},
       "set atom 2 diameter 0.004 density 2500\nrun 1\n"},
      {"wall_grain_outside_outer_wall",
       box() + kGoodGrain + grain(2, 0.15, 0.0, 0.01),
       kWall + "run 1\n",
       {W, "atom 2 ", "outside the annulus"},
       "set atom 2 x 0.07 y 0.03\nrun 1\n"},
      {"wall_grain_inside_inner_wall",
       box() + kGoodGrain + grain(2, 0.0, 0.01, 0.01),
       kWall + "run 1\n",
       {W, "atom 2 ", "outside the annulus"},
       "set atom 2 x -0.07 y -0.03\nrun 1\n"},
      {"wall_grain_above_lid",
       box() + kGoodGrain + grain(2, -0.075, 0.0, 0.27),
       wall_line(kModel + kRadii + " lid 0.25") + "run 1\n",
       {W, "atom 2 ", "above the lid"},
       "set atom 2 z 0.2\nrun 1\n"},
      {"wall_annulus_narrower_than_grain",
       box() + grain(1, 0.051, 0.0, 0.01),
       wall_line(kModel + "inner 0.05 outer 0.052") + "run 0\n",
       {W, "narrower than a grain", "0.002"},
       "unfix w\nset atom 1 x 0.075\n" + kWallAndRun},

      // ---- annulus/wall: the base whose impact speed a Hertz wall takes ----
      {"wall_hertz_with_two_bases",
       box() + kGoodGrain + kBase + kSecondBase,
       wall_line("granular hertz 1e6 0.9" + kRadii) + "run 0\n",
       {W, "2 fixes annulus/base (b, b2)", "'base ID'"},
       "unfix w\n" + wall_line("granular hertz 1e6 0.9" + kRadii + " base b2") + "run 0\n"},
      {"wall_base_missing_id",
       box(),
       wall_line(kModel + kRadii + " base"),
       {W, "missing fix ID after 'base'"},
       kWallAndRun},
      {"wall_base_no_such_fix",
       box() + kGoodGrain,
       wall_line(kModel + kRadii + " base b") + "run 0\n",
       {W, "base 'b' is not the ID of a fix", "'base ID'"},
       "unfix w\n" + kWallAndRun},
      {"wall_base_not_a_base",
       box() + kGoodGrain,
       wall_line(kModel + kRadii + " base integrate") + "run 0\n",
       {W, "base 'integrate' is a fix nve/sphere, not a fix annulus/base"},
       "unfix w\n" + kWallAndRun},
  };
  return cases;
}

// ---------------------------------------------------------------------------

std::string lower(std::string s)
{
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// First line of a LAMMPS error message without the "(file:line)" location.
std::string headline(const std::string &message)
{
  std::string first = message.substr(0, message.find('\n'));
  const auto location = first.rfind(" (");
  if (location != std::string::npos && !first.empty() && first.back() == ')') first.erase(location);
  return first;
}

class BadInput : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadInput, IsAnErrorNamingTheProblem)
{
  const BadCase &c = GetParam();
  Watchdog watchdog(c.name);
  LammpsSession lmp;
  const std::string setup_error = lmp.error_of(c.setup);
  ASSERT_EQ(setup_error, "") << "set-up of the case failed";

  const std::string message = lmp.error_of(c.bad);
  ASSERT_NE(message, "") << "bad input was silently accepted:\n" << c.bad;
  const std::string head = headline(message);
  RecordProperty("error", head);    // in --gtest_output=xml, for review
  EXPECT_EQ(head.rfind("ERROR", 0), 0u) << "not an ERROR: " << message;
  for (const auto &word : c.expected) {
    EXPECT_NE(lower(head).find(lower(word)), std::string::npos)
        << "the error does not name '" << word << "'\n  input:  " << c.bad << "  actual: " << head;
  }

  if (!c.recovery.empty()) {
    EXPECT_EQ(lmp.error_of(c.recovery), "")
        << "LAMMPS is not usable after the error; recovery lines:\n"
        << c.recovery;
  }
}

INSTANTIATE_TEST_SUITE_P(Fixes, BadInput, ::testing::ValuesIn(bad_cases()),
                         [](const ::testing::TestParamInfo<BadCase> &info) {
                           return std::string(info.param.name);
                         });

// Bad lines of compute annulus/bin and fix annulus/ave (the binning styles).
const std::string kBins = "compute bins all annulus/bin wall w z 0 0.05 bin 1 1 sigma\n";

std::vector<BadCase> binning_bad_cases()
{
  const std::string setup = box() + kWall + kGoodGrain;
  const std::string with_bins = setup + kBins;
  auto bin_line = [](const std::string &args) {
    return "compute c all annulus/bin " + args + "\n";
  };
  auto ave_line = [](const std::string &args) { return "fix a all annulus/ave " + args + "\n"; };
  const std::string recover_bin = kBins;
  const std::string recover_ave = "fix good all annulus/ave 10 bins file /dev/null\n";
  std::vector<BadCase> cases = {
      {"bin_no_radii",
       setup,
       bin_line("z 0 0.05 bin 1 1 sigma"),
       {"annulus/bin", "radii"},
       recover_bin},
      {"bin_wall_not_a_wall_fix",
       setup + "fix nothing all nve/sphere\n",
       bin_line("wall nothing z 0 0.05 bin 1 1 sigma"),
       {"annulus/bin", "nothing"},
       recover_bin},
      {"bin_wall_missing_id", setup, bin_line("wall"), {"annulus/bin", "wall"}, recover_bin},
      {"bin_radii_inverted",
       setup,
       bin_line("radii 0.1 0.05 z 0 0.05 bin 1 1 sigma"),
       {"annulus/bin", "0.1"},
       recover_bin},
      {"bin_radii_not_number",
       setup,
       bin_line("radii abc 0.1 z 0 0.05 bin 1 1 sigma"),
       {"annulus/bin", "abc"},
       recover_bin},
      {"bin_no_z", setup, bin_line("wall w bin 1 1 sigma"), {"annulus/bin", "z"}, recover_bin},
      {"bin_z_inverted",
       setup,
       bin_line("wall w z 0.05 0 bin 1 1 sigma"),
       {"annulus/bin", "z_hi"},
       recover_bin},
      {"bin_z_base_without_base",
       setup,
       bin_line("wall w z base 0.05 bin 1 1 sigma"),
       {"annulus/bin", "annulus/base"},
       recover_bin},
      {"bin_no_bin", setup, bin_line("wall w z 0 0.05"), {"annulus/bin", "bin"}, recover_bin},
      {"bin_width_zero",
       setup,
       bin_line("wall w z 0 0.05 bin 0 1 sigma"),
       {"annulus/bin", "0"},
       recover_bin},
      {"bin_width_units_unknown",
       setup,
       bin_line("wall w z 0 0.05 bin 1 1 parsec"),
       {"annulus/bin", "parsec"},
       recover_bin},
      {"bin_width_infinite",
       setup,
       bin_line("wall w z 0 0.05 bin 1e999 1 sigma"),
       {"annulus/bin", "1e999"},
       recover_bin},
      {"bin_sectors_zero",
       setup,
       bin_line("wall w z 0 0.05 bin 1 1 sigma sectors 0"),
       {"annulus/bin", "sectors", "0"},
       recover_bin},
      {"bin_sectors_fraction",
       setup,
       bin_line("wall w z 0 0.05 bin 1 1 sigma sectors 2.5"),
       {"annulus/bin", "2.5"},
       recover_bin},
      {"bin_weighting_unknown",
       setup,
       bin_line("wall w z 0 0.05 bin 1 1 sigma weighting mass"),
       {"annulus/bin", "mass"},
       recover_bin},
      {"bin_diameter_negative",
       setup,
       bin_line("wall w z 0 0.05 bin 1 1 sigma diameter -1"),
       {"annulus/bin", "-1"},
       recover_bin},
      {"bin_unknown_keyword",
       setup,
       bin_line("wall w z 0 0.05 bin 1 1 sigma colour red"),
       {"annulus/bin", "colour"},
       recover_bin},
      {"bin_atom_style_atomic",
       atomic_box(),
       bin_line("radii 0.05 0.1 z 0 0.05 bin 1 1 box"),
       {"annulus/bin", "radius"},
       "fix n all nve\nrun 0\n"},
      {"ave_not_a_bin_compute",
       with_bins + "compute k all ke\n",
       ave_line("10 k file out"),
       {"annulus/ave", "k"},
       recover_ave},
      {"ave_nevery_zero",
       with_bins,
       ave_line("0 bins file out"),
       {"annulus/ave", "Nevery", "0"},
       recover_ave},
      {"ave_missing_file",
       with_bins,
       ave_line("10 bins output out"),
       {"annulus/ave", "file"},
       recover_ave},
      {"ave_block_zero",
       with_bins,
       ave_line("10 bins file out block 0"),
       {"annulus/ave", "block"},
       recover_ave},
      {"ave_band_inverted",
       with_bins,
       ave_line("10 bins file out band 0.02 0.01"),
       {"annulus/ave", "band"},
       recover_ave},
      {"ave_significance_negative",
       with_bins,
       ave_line("10 bins file out significance -3"),
       {"annulus/ave", "significance must be > 0, got -3"},
       recover_ave},
      {"ave_wall_band_zero",
       with_bins,
       ave_line("10 bins file out wall_band 0"),
       {"annulus/ave", "wall_band must be > 0 (grain diameters), got 0"},
       recover_ave},
      {"ave_wall_band_too_wide",
       with_bins,
       ave_line("10 bins file out wall_band 40"),
       {"annulus/ave", "wall_band 40", "wider than half the grid's radial range", "bins"},
       recover_ave},
      {"ave_bulk_fraction_above_one",
       with_bins,
       ave_line("10 bins file out bulk_fraction 1.5"),
       {"annulus/ave", "bulk_fraction must be in (0, 1], got 1.5"},
       recover_ave},
      {"ave_height_fraction_zero",
       with_bins,
       ave_line("10 bins file out height_fraction 0"),
       {"annulus/ave", "height_fraction must be in (0, 1], got 0"},
       recover_ave},
      {"ave_flux_fraction_one",
       with_bins,
       ave_line("10 bins file out flux_fraction 1"),
       {"annulus/ave", "flux_fraction must be in [0, 1), got 1"},
       recover_ave},
      {"ave_cell_significance_text",
       with_bins,
       ave_line("10 bins file out cell_significance many"),
       {"annulus/ave", "cell_significance", "many"},
       recover_ave},
      {"ave_height_fraction_missing",
       with_bins,
       ave_line("10 bins file out height_fraction"),
       {"annulus/ave", "height_fraction"},
       recover_ave},
      {"ave_gravity_zero",
       with_bins,
       ave_line("10 bins file out reduced yes gravity 0"),
       {"annulus/ave", "gravity"},
       recover_ave},
      {"ave_unknown_keyword",
       with_bins,
       ave_line("10 bins file out smooth yes"),
       {"annulus/ave", "smooth"},
       recover_ave},
      {"bin_z_base_with_two_bases",
       setup + kBase + kSecondBase,
       bin_line("wall w z base 0.05 bin 1 1 sigma"),
       {"annulus/bin", "2 fixes annulus/base (b, b2)", "'base ID'"},
       bin_line("wall w z base 0.05 bin 1 1 sigma base b2")},
      {"bin_base_no_such_fix",
       setup + kBase,
       bin_line("wall w z base 0.05 bin 1 1 sigma base nobase"),
       {"annulus/bin", "base 'nobase' is not the ID of a fix"},
       bin_line("wall w z base 0.05 bin 1 1 sigma base b")},
      {"bin_base_not_a_base",
       setup + kBase,
       bin_line("wall w z base 0.05 bin 1 1 sigma base w"),
       {"annulus/bin", "base 'w' is a fix annulus/wall, not a fix annulus/base"},
       bin_line("wall w z base 0.05 bin 1 1 sigma")},
      {"bin_base_missing_id",
       setup + kBase,
       bin_line("wall w z base 0.05 bin 1 1 sigma base"),
       {"annulus/bin", "missing fix ID after 'base'"},
       recover_bin},
      {"ave_two_bases",
       with_bins + kBase + kSecondBase,
       "fix a all annulus/ave 10 bins file /dev/null\nrun 0\n",
       {"annulus/ave", "2 fixes annulus/base (b, b2)", "'base ID'"},
       "unfix a\nfix a all annulus/ave 10 bins file /dev/null base b\nrun 0\n"},
      {"ave_base_not_a_base",
       with_bins + kBase,
       ave_line("10 bins file /dev/null base integrate") + "run 0\n",
       {"annulus/ave", "base 'integrate' is a fix nve/sphere, not a fix annulus/base"},
       "unfix a\n" + recover_ave + "run 0\n"},
      {"ave_base_missing_id",
       with_bins,
       ave_line("10 bins file out base"),
       {"annulus/ave", "missing fix ID after 'base'"},
       recover_ave},
      {"ave_unwritable_file",
       with_bins,
       "fix a all annulus/ave 1 bins file /nonexistent-dir/fields.txt\nrun 2\n",
       {"annulus/ave", "/nonexistent-dir/fields.txt"},
       ""},
  };
  return cases;
}

INSTANTIATE_TEST_SUITE_P(Binning, BadInput, ::testing::ValuesIn(binning_bad_cases()),
                         [](const ::testing::TestParamInfo<BadCase> &info) {
                           return std::string(info.param.name);
                         });

TEST(BadInputTable, BinningHasAtLeast15DistinctCases)
{
  const auto cases = binning_bad_cases();
  EXPECT_GE(cases.size(), 15u);
  std::vector<std::string> names;
  for (const auto &c : cases) names.push_back(c.name);
  std::sort(names.begin(), names.end());
  EXPECT_EQ(std::adjacent_find(names.begin(), names.end()), names.end());
}

// ---------------------------------------------------------------------------
// The table has enough cases.

TEST(BadInputTable, HasAtLeast25DistinctCases)
{
  const auto cases = bad_cases();
  EXPECT_GE(cases.size(), 25u);
  std::vector<std::string> names;
  for (const auto &c : cases) names.emplace_back(c.name);
  std::sort(names.begin(), names.end());
  EXPECT_EQ(std::adjacent_find(names.begin(), names.end()), names.end()) << "duplicate case name";
}

// ---------------------------------------------------------------------------
// Controls: correct lines are accepted, so that the bad cases can fail.

TEST(GoodInput, MinimalLinesAreAccepted)
{
  Watchdog watchdog("GoodInput.MinimalLinesAreAccepted");
  LammpsSession lmp;
  ASSERT_EQ(lmp.error_of(box() + kGoodGrain), "");
  EXPECT_EQ(lmp.error_of(kBase + kWall + "run 100\n"), "");
  EXPECT_EQ(lmp.natoms(), 1);
}

TEST(GoodInput, EveryKeywordIsAccepted)
{
  Watchdog watchdog("GoodInput.EveryKeywordIsAccepted");
  LammpsSession lmp;
  ASSERT_EQ(lmp.error_of(box() + kGoodGrain), "");
  const std::string base =
      "fix b all annulus/base granular hooke 1000 0.9 damping coeff_restitution "
      "tangential linear_history 1000 0.5 0.3 rolling sds 100 10 0.1 twisting marshall "
      "limit_damping drive sawtooth 0.001 50 phase 0.25 zero 0.0 time_origin 0 "
      "impact_speed 0.3\n";
  const std::string wall =
      "fix w all annulus/wall granular hertz 1e6 0.9 tangential mindlin 1000 0.5 0.3 "
      "inner 0.05 outer 0.1 restitution/inner 0.8 restitution/outer 0.85 restitution/lid 0.9 "
      "stiffness/inner 2e6 stiffness/outer 2e6 stiffness/lid 1.5e6 axis 0 0 lid 0.25 "
      "impact_speed 0.5\n";
  EXPECT_EQ(lmp.error_of(base + wall + "run 100\n"), "");
}

// Two bases need the keyword base only where a style takes one: a Hooke
// wall takes none, nor a binning with numbers for z.
TEST(GoodInput, TwoBasesNeedTheBaseKeywordOnlyWhereUsed)
{
  Watchdog watchdog("GoodInput.TwoBasesNeedTheBaseKeywordOnlyWhereUsed");
  LammpsSession lmp;
  ASSERT_EQ(lmp.error_of(box() + kGoodGrain + kBase + kSecondBase), "");
  EXPECT_EQ(lmp.error_of(kWall + kBins + "run 10\n"), "");
  EXPECT_EQ(lmp.error_of("compute bins2 all annulus/bin wall w z base 0.05 bin 1 1 sigma base b\n"
                         "fix a all annulus/ave 10 bins2 file /dev/null base b2\nrun 10\n"),
            "");
}

TEST(GoodInput, NoInnerWallIsAccepted)
{
  Watchdog watchdog("GoodInput.NoInnerWallIsAccepted");
  LammpsSession lmp;
  ASSERT_EQ(lmp.error_of(box() + grain(1, 0.0, 0.0, 0.01)), "");
  EXPECT_EQ(lmp.error_of(kBase + wall_line(kModel + "inner none outer 0.1") + "run 100\n"), "");
}

TEST(GoodInput, HertzMaterialIsAccepted)
{
  Watchdog watchdog("GoodInput.HertzMaterialIsAccepted");
  LammpsSession lmp;
  ASSERT_EQ(lmp.error_of(box() + kGoodGrain), "");
  EXPECT_EQ(lmp.error_of(base_line("granular hertz/material 1e7 0.9 0.3" + kDrive) +
                         wall_line("granular hertz/material 1e7 0.9 0.3" + kRadii) + "run 100\n"),
            "");
}

// Issue 15, item 15: a subnormal number (below 2.2e-308, above 0) is finite:
// it was refused as "must be a finite number".
TEST(GoodInput, SubnormalNumbersAreAccepted)
{
  Watchdog watchdog("GoodInput.SubnormalNumbersAreAccepted");
  LammpsSession lmp;
  ASSERT_EQ(lmp.error_of(box() + kGoodGrain), "");
  EXPECT_EQ(lmp.error_of(base_line(kModel + "drive sine 0.001 50 phase 1e-310 zero 1e-310") +
                         wall_line(kModel + kRadii + " axis 1e-310 -4.9e-324") + "run 10\n"),
            "");
}

// Issue 15, item 12: a phase far beyond a double's resolution of a cycle is
// reduced modulo 2 pi on input: the base moves (it froze at its mean height,
// still imparting its velocity, from about 1e16 rad) and follows the core
// drive of that phase.
TEST(GoodInput, HugePhasesStillDriveTheBase)
{
  Watchdog watchdog("GoodInput.HugePhasesStillDriveTheBase");
  for (const char *phase : {"6e16", "1e300"}) {
    LammpsSession lmp;
    ASSERT_EQ(lmp.error_of(box() + kGoodGrain), "");
    ASSERT_EQ(lmp.error_of(base_line(kModel + "drive sine 0.001 50 phase " + phase) + "run 0\n"),
              "");
    const annulus::BaseDrive drive(annulus::DriveShape::Sine, 0.001, 50.0, std::stod(phase));
    double lowest = 1.0, highest = -1.0;
    for (int k = 0; k < 10; k++) {
      const double t = k * kTimestep * 200.0;    // 10 samples over one period (20 ms)
      const double z = lmp.fix_vector("b", 0), v = lmp.fix_vector("b", 1);
      EXPECT_NEAR(z, drive.position(t), 1e-12) << "phase " << phase << " t " << t;
      EXPECT_NEAR(v, drive.velocity(t), 1e-9) << "phase " << phase << " t " << t;
      lowest = std::min(lowest, z);
      highest = std::max(highest, z);
      ASSERT_EQ(lmp.error_of("run 200\n"), "");
    }
    EXPECT_GT(highest - lowest, 1.5e-3) << "the base does not move with phase " << phase;
  }
}

// Walls that inject energy (restitution > 1) are legal input.
TEST(GoodInput, EnergyInjectingWallsAreAccepted)
{
  Watchdog watchdog("GoodInput.EnergyInjectingWallsAreAccepted");
  LammpsSession lmp;
  // Grains just off the base and the walls, moving, so that every surface is hit.
  ASSERT_EQ(lmp.error_of(box() + grain(1, 0.0979, 0.0, 0.0021) + grain(2, -0.0521, 0.0, 0.0021) +
                         grain(3, 0.0, 0.075, 0.2479) + "velocity all set 0.05 0.05 0.05\n"),
            "");
  EXPECT_EQ(lmp.error_of("fix b all annulus/base granular hooke 1000 1.2 drive sine 0.001 50\n"),
            "");
  EXPECT_EQ(lmp.error_of("fix w all annulus/wall granular hooke 1000 0.9 inner 0.05 outer 0.1 "
                         "restitution/inner 1.2 restitution/outer 1.2 lid 0.25 "
                         "restitution/lid 1.2\n"),
            "");
  EXPECT_EQ(lmp.error_of("run 2000\n"), "");
  EXPECT_EQ(lmp.natoms(), 3);
}

TEST(GoodInput, EnergyInjectingHertzIsAccepted)
{
  Watchdog watchdog("GoodInput.EnergyInjectingHertzIsAccepted");
  LammpsSession lmp;
  ASSERT_EQ(lmp.error_of(box() + kGoodGrain), "");
  EXPECT_EQ(lmp.error_of(base_line("granular hertz 1e6 1.2" + kDrive) +
                         wall_line("granular hertz 1e6 1.2" + kRadii) + "run 100\n"),
            "");
}

// One instance takes a series of bad lines, each followed by nothing, and then
// the correct lines still work.
TEST(Recovery, CorrectLinesWorkAfterManyErrors)
{
  Watchdog watchdog("Recovery.CorrectLinesWorkAfterManyErrors");
  LammpsSession lmp;
  ASSERT_EQ(lmp.error_of(box() + kGoodGrain), "");
  int errors = 0;
  for (const auto &c : bad_cases()) {
    if (c.setup != box()) continue;    // cases that need their own set-up
    if (!lmp.error_of(c.bad).empty()) {
      ++errors;
    } else {
      // Accepted (a failure reported by BadInput): remove it, since LAMMPS
      // cannot survive a failed replacement of an existing fix.
      lmp.error_of("unfix b");
      lmp.error_of("unfix w");
    }
  }
  EXPECT_GT(errors, 25);
  EXPECT_EQ(lmp.error_of(kBase + kWall + "run 100\n"), "");
}

}    // namespace
