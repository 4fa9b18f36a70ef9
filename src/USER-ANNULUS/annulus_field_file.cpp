#include "annulus_field_file.h"

#include "annulus_geometry.h"
#include "annulus_modes.h"
#include "annulus_output_file.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace annulus {

namespace {

  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

  // Factors from box to reduced units of each kind of column.
  struct Scales {
    double length = 1.0, velocity = 1.0, temperature = 1.0, flux = 1.0, stream = 1.0;
  };

  Scales scales_of(const FieldFileSettings &s)
  {
    Scales k;
    if (!s.reduced) return k;
    const double sigma = s.diameter, g = s.gravity;
    k.length = 1.0 / sigma;
    k.velocity = 1.0 / std::sqrt(g * sigma);
    k.temperature = 1.0 / (s.mass * g * sigma);
    k.flux =
        sigma * sigma * sigma / std::sqrt(g * sigma);    // number flux: sigma^3 / sqrt(g sigma)
    k.stream = std::sqrt(sigma / g);                     // psi is a rate
    return k;
  }

  const char *sense_name(int sign)
  {
    return sign > 0 ? "clockwise" : "counterclockwise";
  }

  std::string touches(const RollCell &c)
  {
    std::string t;
    for (const auto &[flag, name] : {std::pair<bool, const char *>{c.touches_inner, "inner"},
                                     {c.touches_outer, "outer"},
                                     {c.touches_base, "base"}})
      if (flag) t += (t.empty() ? "" : ",") + std::string(name);
    return t.empty() ? "none" : t;
  }

  void write_header(FILE *fp, const FieldAccumulator &acc, const FieldAnalysis &a,
                    const FieldFileSettings &s, const char *what)
  {
    const GridSpec &g = acc.grid().spec();
    std::fprintf(fp, "# USER-ANNULUS fields, format %d: %s\n", kFieldFileFormat, what);
    std::fprintf(fp, "# source: %s\n", s.source.c_str());
    std::fprintf(fp, "# time: %.10g\n", s.time);
    std::fprintf(
        fp,
        "# grid (box units): nr %d nz %d ntheta %d r %.10g %.10g z %.10g %.10g axis %.10g %.10g\n",
        g.nr, g.nz, g.ntheta, g.r_lo, g.r_hi, g.z_lo, g.z_hi, g.x0, g.y0);
    if (s.reduced)
      std::fprintf(fp,
                   "# units: reduced: lengths / sigma, velocities / sqrt(g sigma), temperatures / "
                   "(m g sigma), number fluxes * sigma^3 / sqrt(g sigma), psi * sqrt(sigma / g); "
                   "sigma %.10g m %.10g g %.10g\n",
                   s.diameter, s.mass, s.gravity);
    else
      std::fprintf(fp, "# units: box (the simulation's)\n");
    std::fprintf(fp, "# grains (box units): diameter %.10g mass %.10g\n", s.diameter, s.mass);
    std::fprintf(fp,
                 "# samples: %ld blocks: %d samples_per_block: %d weighting: %s min_weight: %g\n",
                 acc.samples(), acc.complete_blocks(), s.samples_per_block,
                 s.overlap_weighting ? "overlap" : "centre", s.min_weight);
    std::fprintf(fp, "# window (time units): start %.10g block_duration %.10g\n", s.window_start,
                 s.block_duration);
    const Scales k = scales_of(s);
    const RollAnalysis &r = a.rolls;
    std::fprintf(fp,
                 "# rolls: %s code %d strength %.6g strength_error %.6g order %.6g order_error "
                 "%.6g upflow_r %.6g\n",
                 roll_class_name(r.roll_class), static_cast<int>(r.roll_class),
                 r.strength * k.stream, r.strength_error * k.stream, r.order, r.order_error,
                 r.upflow_radius * k.length);
    if (!r.skipped.empty()) std::fprintf(fp, "# roll analysis skipped: %s\n", r.skipped.c_str());
    const RollCriterion &c = r.criterion;
    std::fprintf(fp,
                 "# roll criterion: wall_band %g bulk_fraction %g height_fraction %g flux_fraction "
                 "%g significance %g cell_significance %g\n",
                 c.wall_band, c.bulk_fraction, c.height_fraction, c.flux_fraction, c.significance,
                 c.cell_significance);
    std::fprintf(fp,
                 "# roll rows: z_min %.6g bulk_rows %d bulk_z %.6g %.6g bulk_top %.6g "
                 "flux_threshold %.6g\n",
                 s.roll_z_min * k.length, r.bulk_rows, r.bulk_z_lo * k.length,
                 (r.bulk_rows > 0 ? r.bulk_z_lo + (r.bulk_rows - 1) * acc.grid().dz() : kNaN) *
                     k.length,
                 r.bulk_z_top * k.length, r.flux_threshold * k.stream);
    for (const WallFlux *w : {&r.inner, &r.outer})
      std::fprintf(fp,
                   "# %s wall: %s band_edge_r %.6g rows %d down %d up %d confidence %.6g "
                   "mean_down_flux %.6g error %.6g\n",
                   w == &r.inner ? "inner" : "outer", wall_verdict_name(w->verdict),
                   acc.grid().r_edge(w->band_edge) * k.length, w->rows, w->down, w->up,
                   w->confidence, w->mean_flux * k.stream, w->mean_flux_error * k.stream);
    int kinds[3] = {0, 0, 0};
    for (const RollCell &cell : r.cells) ++kinds[static_cast<int>(cell.kind)];
    std::fprintf(fp, "# cells: %zu roll %d eddy %d cell %d\n", r.cells.size(), kinds[0], kinds[1],
                 kinds[2]);
    int n = 0;
    for (const RollCell &cell : r.cells)
      std::fprintf(fp,
                   "# cell %d: %s %s psi %.6g error %.6g r %.6g z %.6g extent_r %.6g %.6g "
                   "extent_z %.6g %.6g centre %.6g %.6g edges %d height_share %.4g touches %s\n",
                   ++n, sense_name(cell.sign), cell_kind_name(cell.kind), cell.psi * k.stream,
                   cell.error * k.stream, cell.r * k.length, cell.z * k.length,
                   cell.r_min * k.length, cell.r_max * k.length, cell.z_min * k.length,
                   cell.z_max * k.length, cell.r_centre * k.length, cell.z_centre * k.length,
                   cell.edges, cell.height_share, touches(cell).c_str());
    std::fprintf(fp,
                 "# extremes: positive psi %.6g error %.6g r %.6g z %.6g negative psi %.6g error "
                 "%.6g r %.6g z %.6g\n",
                 r.positive.psi * k.stream, r.positive.error * k.stream, r.positive.r * k.length,
                 r.positive.z * k.length, r.negative.psi * k.stream, r.negative.error * k.stream,
                 r.negative.r * k.length, r.negative.z * k.length);
    if (s.inner_restitution > 0.0 && s.outer_radius > 0.0)
      std::fprintf(
          fp, "# walls: e_iw %.6g e_ow %.6g equal-dissipation e_ow (Eq. 5) %.6g\n",
          s.inner_restitution, s.outer_restitution,
          equal_dissipation_outer_restitution(s.inner_radius, s.outer_radius, s.inner_restitution));
    for (const ContactSummary &c : s.contacts)
      std::fprintf(fp, "# %s\n", contact_line(c, k.temperature).c_str());
  }

  void write_field(FILE *fp, const BinField &f, double scale)
  {
    std::fprintf(fp, " %.8g %.4g", f.value * scale, f.error * scale);
  }

  // One writer per file of the set: FILE, then FILE.SUFFIX.
  using SectionWriter = void (*)(FILE *fp, const FieldAccumulator &acc, const FieldAnalysis &a,
                                 const FieldFileSettings &s);

  void write_bin_rows(FILE *fp, const FieldAccumulator &acc, const FieldAnalysis &a,
                      const FieldFileSettings &s)
  {
    const CylindricalGrid &grid = acc.grid();
    const Scales k = scales_of(s);
    const StreamFunction &psi = a.rolls.psi;
    write_header(fp, acc, a, s, "(r, z) bins");
    std::fprintf(fp,
                 "# psi is at the bin's outer radial edge and the bin's height (psi = 0 at both "
                 "walls: each row's net flux removed)\n"
                 "# columns: ir iz r z count eta eta_err v_r v_r_err v_theta v_theta_err v_z "
                 "v_z_err T2_r T2_r_err T2_theta T2_theta_err T2_z T2_z_err T2_x T2_x_err T2_iso "
                 "T2_iso_err Tf_r Tf_r_err Tf_theta Tf_theta_err Tf_z Tf_z_err Tf_x Tf_x_err "
                 "Tf_iso Tf_iso_err j_r j_r_err j_z j_z_err psi psi_err reliable\n");
    for (int iz = 0; iz < grid.nz(); iz++)
      for (int ir = 0; ir < grid.nr(); ir++) {
        const int b = grid.bin(ir, iz);
        const BinStatistics &st = a.bins[b];
        std::fprintf(fp, "%d %d %.8g %.8g %.8g", ir, iz, grid.r_centre(ir) * k.length,
                     grid.z_centre(iz) * k.length, st.weight_per_sample);
        write_field(fp, st.eta, 1.0);
        for (int c = 0; c < 3; c++) write_field(fp, st.velocity[c], k.velocity);
        for (int c = 0; c < NUM_COMPONENTS; c++)
          write_field(fp, st.second_moment[c], k.temperature);
        write_field(fp, st.second_moment_iso, k.temperature);
        for (int c = 0; c < NUM_COMPONENTS; c++) write_field(fp, st.fluctuation[c], k.temperature);
        write_field(fp, st.fluctuation_iso, k.temperature);
        write_field(fp, st.number_flux[COMP_R], k.flux);
        write_field(fp, st.number_flux[COMP_Z], k.flux);
        std::fprintf(fp, " %.8g %.4g %d\n", psi.at(ir + 1, iz) * k.stream,
                     psi.error_at(ir + 1, iz) * k.stream, st.reliable ? 1 : 0);
      }
  }

  void write_height_profiles(FILE *fp, const FieldAccumulator &acc, const FieldAnalysis &a,
                             const FieldFileSettings &s)
  {
    const CylindricalGrid &grid = acc.grid();
    const Scales k = scales_of(s);
    const StreamFunction &psi = a.rolls.psi;
    write_header(fp, acc, a, s, "profiles against height");
    std::fprintf(fp, "# net_flux: the row's net upward flux (psi units, 0 in a steady state); "
                     "inner, outer: the wall's down-flux on the bulk rows (psi units), with its "
                     "side of the flux threshold (1 above: down, -1 below, 0 not examined); "
                     "bulk: 1 on the bulk rows\n");
    std::fprintf(fp, "# columns: iz z eta eta_err net_flux net_flux_err inner inner_err "
                     "inner_state outer outer_err outer_state bulk\n");
    const RollAnalysis &r = a.rolls;
    for (int iz = 0; iz < grid.nz(); iz++) {
      std::fprintf(fp, "%d %.8g", iz, grid.z_centre(iz) * k.length);
      write_field(fp, a.eta_profile[iz], 1.0);
      const bool have_net = static_cast<std::size_t>(iz) < psi.net.size();
      write_field(fp, {have_net ? psi.net[iz] : kNaN, have_net ? psi.net_error[iz] : kNaN},
                  k.stream);
      for (const WallFlux *w : {&r.inner, &r.outer}) {
        const bool row = static_cast<std::size_t>(iz) < w->flux.size();
        write_field(fp, {row ? w->flux[iz] : kNaN, row ? w->flux_error[iz] : kNaN}, k.stream);
        std::fprintf(fp, " %d", row ? w->state[iz] : 0);
      }
      const bool bulk = r.bulk_rows > 0 && grid.z_centre(iz) >= r.bulk_z_lo - 1e-9 * grid.dz() &&
                        grid.z_centre(iz) <= r.bulk_z_top;
      std::fprintf(fp, " %d\n", bulk ? 1 : 0);
    }
  }

  void write_radial_profiles(FILE *fp, const FieldAccumulator &acc, const FieldAnalysis &a,
                             const FieldFileSettings &s)
  {
    const CylindricalGrid &grid = acc.grid();
    const Scales k = scales_of(s);
    write_header(fp, acc, a, s, "radial temperature profiles over a height band");
    std::fprintf(fp, "# band: z from %.8g to %.8g\n", s.band_lo * k.length, s.band_hi * k.length);
    std::fprintf(fp, "# columns: ir r T2_x T2_x_err T2_z T2_z_err Tf_x Tf_x_err Tf_z Tf_z_err\n");
    for (int ir = 0; ir < grid.nr(); ir++) {
      std::fprintf(fp, "%d %.8g", ir, grid.r_centre(ir) * k.length);
      for (const auto &profile : a.temperature_profiles)
        write_field(fp, profile[ir], k.temperature);
      std::fprintf(fp, "\n");
    }
  }

  void write_modes(FILE *fp, const FieldAccumulator &acc, const FieldAnalysis &a,
                   const FieldFileSettings &s)
  {
    write_header(fp, acc, a, s, "azimuthal modes of the time-averaged density");
    std::fprintf(fp, "# floor_independent, floor_one_sample: amplitude of the mode for grains "
                     "placed at random, all samples' grains independent or one sample's\n");
    std::fprintf(fp, "# columns: m amplitude floor_independent floor_one_sample\n");
    for (size_t m = 0; m < a.mode_amplitudes.size(); m++)
      std::fprintf(fp, "%zu %.8g %.6g %.6g\n", m, a.mode_amplitudes[m], a.mode_floor_independent[m],
                   a.mode_floor_one_sample[m]);
  }

  void write_roll_series(FILE *fp, const FieldAccumulator &acc, const FieldAnalysis &a,
                         const FieldFileSettings &s)
  {
    const Scales k = scales_of(s);
    write_header(fp, acc, a, s, "roll series, one row per complete block");
    const RollAnalysis &r = a.rolls;
    std::fprintf(fp,
                 "# autocorrelation (lag 1, over blocks): psi_positive %.4g psi_negative %.4g "
                 "order %.4g\n",
                 r.autocorrelation[0], r.autocorrelation[1], r.autocorrelation[2]);
    std::fprintf(fp, "# psi_positive, psi_negative: the block's psi at the window's extremes; "
                     "inner_flux, outer_flux: the walls' mean down-flux over the bulk rows; "
                     "order: the block's own order parameter; t_start, t_end in time units\n");
    std::fprintf(fp, "# columns: block t_start t_end psi_positive psi_negative inner_flux "
                     "outer_flux order\n");
    for (std::size_t b = 0; b < r.blocks.size(); ++b) {
      const BlockRolls &row = r.blocks[b];
      const double t0 = s.window_start + static_cast<double>(b) * s.block_duration;
      const bool timed = s.block_duration > 0.0;
      std::fprintf(fp, "%zu %.10g %.10g %.6g %.6g %.6g %.6g %.6g\n", b + 1, timed ? t0 : kNaN,
                   timed ? t0 + s.block_duration : kNaN, row.psi_positive * k.stream,
                   row.psi_negative * k.stream, row.inner_flux * k.stream,
                   row.outer_flux * k.stream, row.order);
    }
  }

  void write_block_data(FILE *fp, const FieldAccumulator &acc, const FieldAnalysis &a,
                        const FieldFileSettings &s)
  {
    const Scales k = scales_of(s);
    write_header(fp, acc, a, s, "block counts and number fluxes");
    std::fprintf(fp, "# layout: for each complete block B, a line 'count B' with the mean grains "
                     "per sample of every bin, then a line 'j_z B' with its number flux (file "
                     "units); bins in the order of FILE's rows (r fastest)\n");
    const auto counts = acc.block_counts();
    const auto fluxes = acc.block_number_flux(COMP_Z);
    for (std::size_t b = 0; b < counts.size(); ++b) {
      std::fprintf(fp, "count %zu", b + 1);
      for (double c : counts[b]) std::fprintf(fp, " %.5g", c);
      std::fprintf(fp, "\nj_z %zu", b + 1);
      for (double j : fluxes[b]) std::fprintf(fp, " %.4g", j * k.flux);
      std::fprintf(fp, "\n");
    }
  }

  // --- reading ---------------------------------------------------------------

  [[noreturn]] void fail(const std::string &path, int line, const std::string &what)
  {
    throw std::runtime_error(path + (line > 0 ? ":" + std::to_string(line) : "") + ": " + what);
  }

  double to_number(const std::string &text, const std::string &path, int line)
  {
    const char *begin = text.c_str();
    char *end = nullptr;
    errno = 0;
    const double value = std::strtod(begin, &end);
    if (end == begin || *end != '\0') fail(path, line, "'" + text + "' is not a number");
    return value;
  }

  std::vector<std::string> words_of(const std::string &line)
  {
    std::istringstream in(line);
    std::vector<std::string> words;
    for (std::string w; in >> w;) words.push_back(w);
    return words;
  }

  // The number after `key` in a header line's words.
  double value_after(const std::vector<std::string> &words, const std::string &key, int offset,
                     const std::string &path, int line)
  {
    for (std::size_t i = 0; i + offset < words.size(); ++i)
      if (words[i] == key) return to_number(words[i + offset], path, line);
    fail(path, line, "no '" + key + "' in this header line");
  }

  bool starts_with(const std::string &s, const char *prefix)
  {
    return s.compare(0, std::strlen(prefix), prefix) == 0;
  }

  std::vector<std::string> read_lines(const std::string &path)
  {
    std::ifstream in(path);
    if (!in) fail(path, 0, std::string("cannot read: ") + std::strerror(errno));
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    if (lines.empty()) fail(path, 0, "empty file");
    return lines;
  }

  void check_format(const std::string &path, const std::string &first)
  {
    int format = 0;
    if (std::sscanf(first.c_str(), "# USER-ANNULUS fields, format %d:", &format) != 1)
      fail(path, 1,
           "not a USER-ANNULUS field file (expected '# USER-ANNULUS fields, format N: ...')");
    if (format != kFieldFileFormat)
      fail(path, 1,
           "format " + std::to_string(format) + " is not supported (this build reads format " +
               std::to_string(kFieldFileFormat) +
               "; format 1 files have no block data: rerun the scene)");
  }

  // What FILE's header gives besides the window's own fields.
  struct FieldHeader {
    GridSpec spec;    // in box units
    bool have_grid = false, have_samples = false;
    double sigma_box = 0.0;
    std::vector<std::string> columns;
    std::string time_line, samples_line;    // the writing's identity, for FILE.blocks
    std::size_t data_start = 0;             // the first line after the header
  };

  // Header line n of path, l, into w and h.
  void read_header_line(const std::string &l, const std::string &path, int n, FieldWindow &w,
                        FieldHeader &h)
  {
    const std::vector<std::string> words = words_of(l);
    if (starts_with(l, "# time:")) h.time_line = l;
    if (starts_with(l, "# samples:")) h.samples_line = l;
    if (starts_with(l, "# source: ")) {
      w.source = l.substr(10);
    } else if (starts_with(l, "# grid (box units):")) {
      GridSpec &spec = h.spec;
      spec.nr = static_cast<int>(value_after(words, "nr", 1, path, n));
      spec.nz = static_cast<int>(value_after(words, "nz", 1, path, n));
      spec.ntheta = static_cast<int>(value_after(words, "ntheta", 1, path, n));
      spec.r_lo = value_after(words, "r", 1, path, n);
      spec.r_hi = value_after(words, "r", 2, path, n);
      spec.z_lo = value_after(words, "z", 1, path, n);
      spec.z_hi = value_after(words, "z", 2, path, n);
      spec.x0 = value_after(words, "axis", 1, path, n);
      spec.y0 = value_after(words, "axis", 2, path, n);
      h.have_grid = true;
    } else if (starts_with(l, "# units: reduced")) {
      w.reduced = true;
      w.length_unit = value_after(words, "sigma", 1, path, n);
    } else if (starts_with(l, "# grains (box units):")) {
      h.sigma_box = value_after(words, "diameter", 1, path, n);
    } else if (starts_with(l, "# samples:")) {
      w.samples_per_block = static_cast<int>(value_after(words, "samples_per_block:", 1, path, n));
      w.min_weight = value_after(words, "min_weight:", 1, path, n);
      h.have_samples = true;
    } else if (starts_with(l, "# window (time units):")) {
      w.window_start = value_after(words, "start", 1, path, n);
      w.block_duration = value_after(words, "block_duration", 1, path, n);
    } else if (starts_with(l, "# roll criterion:")) {
      RollCriterion &c = w.criterion;
      c.wall_band = value_after(words, "wall_band", 1, path, n);
      c.bulk_fraction = value_after(words, "bulk_fraction", 1, path, n);
      c.height_fraction = value_after(words, "height_fraction", 1, path, n);
      c.flux_fraction = value_after(words, "flux_fraction", 1, path, n);
      c.significance = value_after(words, "significance", 1, path, n);
      c.cell_significance = value_after(words, "cell_significance", 1, path, n);
    } else if (starts_with(l, "# roll rows:")) {
      w.input.z_min = value_after(words, "z_min", 1, path, n);
    } else if (starts_with(l, "# walls:")) {
      w.walls = true;
      w.inner_restitution = value_after(words, "e_iw", 1, path, n);
      w.outer_restitution = value_after(words, "e_ow", 1, path, n);
      w.equal_dissipation = to_number(words.back(), path, n);
    } else if (starts_with(l, "# columns:")) {
      h.columns.assign(words.begin() + 2, words.end());
    }
  }

  FieldHeader read_header(const std::vector<std::string> &lines, const std::string &path,
                          FieldWindow &w)
  {
    FieldHeader h;
    h.data_start = lines.size();
    for (std::size_t i = 1; i < lines.size(); ++i) {
      if (!starts_with(lines[i], "#")) {
        h.data_start = i;
        break;
      }
      read_header_line(lines[i], path, static_cast<int>(i) + 1, w, h);
    }
    return h;
  }

  // w's grid and grain diameter, in the file's length unit.
  void set_grid(const FieldHeader &h, const std::string &path, FieldWindow &w)
  {
    if (!h.have_grid || !h.have_samples || h.sigma_box <= 0.0 || h.columns.empty())
      fail(path, 0,
           "incomplete header (no '# grid', '# samples:', '# grains' or '# columns:' line)");
    if (!(w.length_unit > 0.0)) fail(path, 0, "the reduced units give sigma <= 0");
    if (!w.reduced) w.length_unit = 1.0;
    const double to_file = 1.0 / w.length_unit;
    GridSpec spec = h.spec;
    spec.r_lo *= to_file;
    spec.r_hi *= to_file;
    spec.z_lo *= to_file;
    spec.z_hi *= to_file;
    spec.x0 *= to_file;
    spec.y0 *= to_file;
    try {
      w.grid = CylindricalGrid(spec);
    } catch (const std::invalid_argument &e) {
      fail(path, 0, std::string("bad grid: ") + e.what());
    }
    w.input.diameter = h.sigma_box * to_file;
  }

  // FILE's own window, per bin.
  struct BinValues {
    std::vector<double> jz, count;
    std::vector<bool> reliable;
  };

  // FILE's rows after the header: every bin of the grid once.
  BinValues read_bin_values(const std::vector<std::string> &lines, const FieldHeader &h,
                            const std::string &path, const CylindricalGrid &grid)
  {
    const std::vector<std::string> &columns = h.columns;
    auto column = [&](const char *name) {
      for (std::size_t i = 0; i < columns.size(); ++i)
        if (columns[i] == name) return static_cast<int>(i);
      fail(path, 0, std::string("no column '") + name + "'");
    };
    const int c_ir = column("ir"), c_iz = column("iz"), c_count = column("count"),
              c_jz = column("j_z"), c_reliable = column("reliable");
    const std::size_t nbins = static_cast<std::size_t>(grid.nbins());
    BinValues own{std::vector<double>(nbins, kNaN), std::vector<double>(nbins, kNaN),
                  std::vector<bool>(nbins, false)};
    std::vector<bool> seen(nbins, false);
    for (std::size_t i = h.data_start; i < lines.size(); ++i) {
      const int n = static_cast<int>(i) + 1;
      const std::vector<std::string> v = words_of(lines[i]);
      if (v.empty()) continue;
      if (v.size() != columns.size())
        fail(path, n,
             std::to_string(v.size()) + " values, the '# columns:' line names " +
                 std::to_string(columns.size()));
      const int ir = static_cast<int>(to_number(v[c_ir], path, n));
      const int iz = static_cast<int>(to_number(v[c_iz], path, n));
      if (ir < 0 || ir >= grid.nr() || iz < 0 || iz >= grid.nz())
        fail(path, n, "bin (" + v[c_ir] + ", " + v[c_iz] + ") is outside the grid");
      const std::size_t b = static_cast<std::size_t>(grid.bin(ir, iz));
      own.jz[b] = to_number(v[c_jz], path, n);
      own.count[b] = to_number(v[c_count], path, n);
      own.reliable[b] = to_number(v[c_reliable], path, n) != 0.0;
      seen[b] = true;
    }
    for (std::size_t b = 0; b < nbins; ++b)
      if (!seen[b]) fail(path, 0, "bin " + std::to_string(b) + " has no row");
    return own;
  }

  // The blocks must be those of FILE's window: the same writing, whose time
  // and samples every file's header gives.
  void check_same_writing(const std::vector<std::string> &block_lines, const FieldHeader &h,
                          const std::string &path, const std::string &blocks_path)
  {
    for (const std::string *line : {&h.time_line, &h.samples_line}) {
      const std::string key = line == &h.time_line ? "# time:" : "# samples:";
      std::string theirs;
      for (const std::string &l : block_lines) {
        if (!starts_with(l, "#")) break;
        if (starts_with(l, key.c_str())) {
          theirs = l;
          break;
        }
      }
      if (theirs != *line) {
        auto value = [&](const std::string &l) {
          if (l.empty()) return std::string("missing");
          std::string v = l.substr(key.size());
          if (!v.empty() && v[0] == ' ') v.erase(0, 1);
          return "'" + v + "'";
        };
        fail(blocks_path, 0,
             "not from the same writing as " + path + ": " + key.substr(2) + " " + value(theirs) +
                 " here, " + value(*line) + " in " + path +
                 " (a set mixed by a writer stopped while replacing it, or by two writers: "
                 "write it again)");
      }
    }
  }

  // FILE.blocks's values, per block and bin.
  struct BlockValues {
    std::vector<std::vector<double>> count, jz;
  };

  BlockValues read_block_values(const std::vector<std::string> &block_lines, std::size_t nbins,
                                const std::string &blocks_path)
  {
    BlockValues blocks;
    for (std::size_t i = 1; i < block_lines.size(); ++i) {
      const int n = static_cast<int>(i) + 1;
      const std::string &l = block_lines[i];
      if (l.empty() || starts_with(l, "#")) continue;
      const std::vector<std::string> v = words_of(l);
      const bool is_count = v[0] == "count";
      if (!is_count && v[0] != "j_z") fail(blocks_path, n, "expected 'count B ...' or 'j_z B ...'");
      if (v.size() != nbins + 2)
        fail(blocks_path, n,
             std::to_string(v.size() - 2) + " values, the grid has " + std::to_string(nbins) +
                 " bins");
      auto &target = is_count ? blocks.count : blocks.jz;
      if (to_number(v[1], blocks_path, n) != static_cast<double>(target.size() + 1))
        fail(blocks_path, n, "block " + v[1] + " out of order");
      std::vector<double> values(nbins);
      for (std::size_t b = 0; b < nbins; ++b) values[b] = to_number(v[b + 2], blocks_path, n);
      target.push_back(std::move(values));
    }
    if (blocks.count.size() != blocks.jz.size())
      fail(blocks_path, 0, "the count and j_z lines of the blocks do not pair up");
    return blocks;
  }

  // w's window: FILE's own (blocks 1 to 0), else the mean of blocks
  // first_block..last_block.
  void select_window(int first_block, int last_block, BinValues own, const BlockValues &blocks,
                     const std::string &blocks_path, FieldWindow &w)
  {
    const bool whole = first_block == 1 && last_block == 0;
    if (whole) last_block = w.blocks_in_file;
    if (first_block < 1 || last_block < first_block || last_block > w.blocks_in_file)
      fail(blocks_path, 0,
           "blocks " + std::to_string(first_block) + " to " + std::to_string(last_block) +
               " are not within the file's " + std::to_string(w.blocks_in_file) +
               " complete blocks");
    w.first_block = first_block;
    w.last_block = last_block;
    w.input.block_jz.assign(blocks.jz.begin() + (first_block - 1), blocks.jz.begin() + last_block);
    if (whole) {
      w.input.jz = std::move(own.jz);
      w.input.count = std::move(own.count);
      w.input.reliable = std::move(own.reliable);
      return;
    }
    const std::size_t nbins = own.jz.size();
    const int nb = last_block - first_block + 1;
    w.input.jz.assign(nbins, 0.0);
    w.input.count.assign(nbins, 0.0);
    w.input.reliable.assign(nbins, false);
    for (std::size_t b = 0; b < nbins; ++b) {
      int with_grains = 0;
      for (int k = first_block - 1; k < last_block; ++k) {
        w.input.jz[b] += blocks.jz[k][b] / nb;
        w.input.count[b] += blocks.count[k][b] / nb;
        if (blocks.count[k][b] > 0.0) ++with_grains;
      }
      w.input.reliable[b] =
          bin_reliable(w.input.count[b] * nb * w.samples_per_block, with_grains, w.min_weight);
    }
    w.window_start += (first_block - 1) * w.block_duration;
  }

}    // namespace

std::string contact_line(const ContactSummary &c, double energy_scale)
{
  char text[320];
  std::snprintf(text, sizeof text,
                "contacts %s: collisions %llu tc_elastic_share %.6g graze_share %.6g dissipated "
                "%.10g e_set %.10g e_energy %.10g e_collision %.10g",
                c.name.c_str(), c.collisions, c.tc_elastic_share, c.graze_share,
                c.dissipated * energy_scale, c.configured, c.energy_weighted, c.collision_weighted);
  return text;
}

FieldAnalysis analyse_fields(const FieldAccumulator &acc, const FieldFileSettings &settings,
                             const std::vector<double> &sector_counts)
{
  FieldAnalysis a;
  const CylindricalGrid &grid = acc.grid();
  a.bins = acc.statistics(settings.min_weight);
  RollInput in;
  in.jz.resize(grid.nbins());
  in.reliable.resize(grid.nbins());
  in.count.resize(grid.nbins());
  for (int b = 0; b < grid.nbins(); b++) {
    in.jz[b] = a.bins[b].number_flux[COMP_Z].value;
    in.reliable[b] = a.bins[b].reliable;
    in.count[b] = a.bins[b].weight_per_sample;
  }
  // psi of the whole window (consistent with its j_z columns), with the
  // errors of the complete blocks; before the first block there are no
  // errors, and the class is unclear.
  in.block_jz = acc.block_number_flux(COMP_Z);
  in.diameter = settings.diameter;
  in.z_min = settings.roll_z_min;
  if (acc.samples() > 0) {
    a.rolls = analyse_rolls(grid, in, settings.criterion);
  } else {
    // No sample: nothing to analyse, but the criterion is still checked.
    a.rolls.criterion = settings.criterion;
    a.rolls.psi = stream_function(grid, std::vector<double>(grid.nbins(), 0.0));
  }
  a.eta_profile = packing_fraction_profile(acc);
  const double lo = settings.band_lo, hi = settings.band_hi;
  a.temperature_profiles[0] = temperature_profile(acc, COMP_X, false, lo, hi);
  a.temperature_profiles[1] = temperature_profile(acc, COMP_Z, false, lo, hi);
  a.temperature_profiles[2] = temperature_profile(acc, COMP_X, true, lo, hi);
  a.temperature_profiles[3] = temperature_profile(acc, COMP_Z, true, lo, hi);
  if (grid.ntheta() > 1 && static_cast<int>(sector_counts.size()) == grid.ntheta()) {
    AzimuthalModes modes(grid.ntheta());
    a.mode_amplitudes = modes.amplitudes(sector_counts);
    double total = 0.0;
    for (double c : sector_counts) total += c;
    const double per_sample = acc.samples() > 0 ? total / acc.samples() : 0.0;
    const int nmodes = static_cast<int>(a.mode_amplitudes.size());
    a.mode_floor_independent.assign(nmodes, 0.0);
    a.mode_floor_one_sample.assign(nmodes, 0.0);
    if (total > 0.0)
      for (int m = 1; m < nmodes; m++) {
        a.mode_floor_independent[m] = random_mode_amplitude(total, m, grid.ntheta());
        a.mode_floor_one_sample[m] = random_mode_amplitude(per_sample, m, grid.ntheta());
      }
  }
  return a;
}

void write_field_files(const std::string &path, const FieldAccumulator &acc, const FieldAnalysis &a,
                       const FieldFileSettings &s)
{
  // The files of the set, in their order in a device.
  std::vector<std::pair<const char *, SectionWriter>> sections{
      {"", write_bin_rows}, {".z", write_height_profiles}, {".r", write_radial_profiles}};
  if (!a.mode_amplitudes.empty()) sections.emplace_back(".modes", write_modes);
  sections.emplace_back(".rolls", write_roll_series);
  sections.emplace_back(".blocks", write_block_data);

  // A device or a FIFO takes the whole set in turn, in one opening (all of
  // /dev/null, say, rather than new files in /dev); else every file is
  // written to its temporary and all are complete before any replaces the
  // old one, so that a failure leaves the whole old set.
  if (is_special_file(path)) {
    OutputFile file(path);
    for (const auto &section : sections) section.second(file.get(), acc, a, s);
    file.commit();
    return;
  }
  std::vector<std::unique_ptr<OutputFile>> files;
  for (const auto &section : sections) {
    files.push_back(std::make_unique<OutputFile>(path + section.first));
    section.second(files.back()->get(), acc, a, s);
    files.back()->finish();
  }
  for (auto &file : files) file->commit();
}

std::vector<std::string> field_file_paths(const std::string &path, bool modes)
{
  if (is_special_file(path)) return {path};
  std::vector<std::string> paths;
  for (const char *suffix : {"", ".z", ".r", ".modes", ".rolls", ".blocks"})
    if (modes || std::strcmp(suffix, ".modes") != 0) paths.push_back(path + suffix);
  return paths;
}

std::string field_files_problem(const std::string &path, bool modes)
{
  for (const std::string &file : field_file_paths(path, modes)) {
    const std::string problem = output_problem(file);
    if (!problem.empty()) return file == path ? problem : file + ": " + problem;
  }
  return "";
}

std::vector<std::string> field_file_destinations(const std::string &path,
                                                 const std::string &fallback_name)
{
  namespace fs = std::filesystem;
  std::vector<std::string> destinations{path};
  std::error_code ec;
  const fs::path absolute_file = fs::absolute(path, ec).lexically_normal();
  std::vector<fs::path> directories;
  const fs::path cwd = fs::current_path(ec);
  if (!ec) directories.push_back(cwd);
  const fs::path tmp = fs::temp_directory_path(ec);
  if (!ec) directories.push_back(tmp);
  for (const fs::path &directory : directories) {
    const std::string fallback = (directory / fallback_name).lexically_normal().string();
    if (fallback != absolute_file.string() &&
        std::find(destinations.begin(), destinations.end(), fallback) == destinations.end())
      destinations.push_back(fallback);
  }
  return destinations;
}

FieldFilesWritten write_field_files_to_first(const std::vector<std::string> &paths,
                                             const FieldAccumulator &acc,
                                             const FieldAnalysis &analysis,
                                             const FieldFileSettings &settings)
{
  FieldFilesWritten result;
  for (std::size_t i = 0; i < paths.size(); ++i) {
    try {
      write_field_files(paths[i], acc, analysis, settings);
      result.index = static_cast<int>(i);
      return result;
    } catch (const std::exception &e) {
      result.failures.push_back(e.what());
    }
  }
  return result;
}

FieldWindow read_field_window(const std::string &path, int first_block, int last_block)
{
  FieldWindow w;
  const std::vector<std::string> lines = read_lines(path);
  check_format(path, lines[0]);
  const FieldHeader header = read_header(lines, path, w);
  set_grid(header, path, w);
  BinValues own = read_bin_values(lines, header, path, w.grid);

  const std::string blocks_path = path + ".blocks";
  const std::vector<std::string> block_lines = read_lines(blocks_path);
  check_format(blocks_path, block_lines[0]);
  check_same_writing(block_lines, header, path, blocks_path);
  const BlockValues blocks =
      read_block_values(block_lines, static_cast<std::size_t>(w.grid.nbins()), blocks_path);
  w.blocks_in_file = static_cast<int>(blocks.jz.size());
  select_window(first_block, last_block, std::move(own), blocks, blocks_path, w);
  return w;
}

}    // namespace annulus
