#include "annulus_field_file.h"

#include "annulus_geometry.h"
#include "annulus_modes.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace annulus {

namespace {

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

  class File {
   public:
    explicit File(const std::string &path) : path_(path), temporary_(path + ".part")
    {
      fp_ = std::fopen(temporary_.c_str(), "w");
      if (!fp_) throw std::runtime_error("cannot open " + temporary_ + " for writing");
    }
    ~File()
    {
      if (fp_) {
        std::fclose(fp_);
        std::remove(temporary_.c_str());
      }
    }
    FILE *get() { return fp_; }
    void commit()
    {
      const bool failed = std::ferror(fp_) != 0;
      const bool closed = std::fclose(fp_) == 0;
      fp_ = nullptr;
      if (failed || !closed || std::rename(temporary_.c_str(), path_.c_str()) != 0) {
        std::remove(temporary_.c_str());
        throw std::runtime_error("cannot write " + path_);
      }
    }

   private:
    std::string path_, temporary_;
    FILE *fp_ = nullptr;
  };

  void write_header(FILE *fp, const FieldAccumulator &acc, const FieldAnalysis &a,
                    const FieldFileSettings &s, const char *what)
  {
    const GridSpec &g = acc.grid().spec();
    std::fprintf(fp, "# USER-ANNULUS fields, format 1: %s\n", what);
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
    std::fprintf(fp,
                 "# samples: %ld blocks: %d samples_per_block: %d weighting: %s min_weight: %g\n",
                 acc.samples(), acc.complete_blocks(), s.samples_per_block,
                 s.overlap_weighting ? "overlap" : "centre", s.min_weight);
    const Scales k = scales_of(s);
    const RollClassification &r = a.rolls;
    std::fprintf(fp,
                 "# rolls: %s code %d strength %.6g strength_error %.6g upflow_r %.6g significance "
                 "%g\n",
                 roll_class_name(r.roll_class), static_cast<int>(r.roll_class),
                 r.strength * k.stream, r.strength_error * k.stream, r.upflow_radius * k.length,
                 r.significance);
    if (std::isfinite(s.roll_z_min))
      std::fprintf(fp, "# roll rows: z from %.6g (above the base's stroke)\n",
                   s.roll_z_min * k.length);
    for (const RollCell *c : {&r.positive, &r.negative})
      std::fprintf(fp, "# %s cell: psi %.6g error %.6g r %.6g z %.6g significant %d\n",
                   c == &r.positive ? "positive" : "negative", c->psi * k.stream,
                   c->error * k.stream, c->r * k.length, c->z * k.length, c->significant ? 1 : 0);
    if (s.inner_restitution > 0.0 && s.outer_radius > 0.0)
      std::fprintf(
          fp, "# walls: e_iw %.6g e_ow %.6g equal-dissipation e_ow (Eq. 5) %.6g\n",
          s.inner_restitution, s.outer_restitution,
          equal_dissipation_outer_restitution(s.inner_radius, s.outer_radius, s.inner_restitution));
  }

  void write_field(FILE *fp, const BinField &f, double scale)
  {
    std::fprintf(fp, " %.8g %.4g", f.value * scale, f.error * scale);
  }

}    // namespace

FieldAnalysis analyse_fields(const FieldAccumulator &acc, const FieldFileSettings &settings,
                             const std::vector<double> &sector_counts)
{
  FieldAnalysis a;
  const CylindricalGrid &grid = acc.grid();
  a.bins = acc.statistics(settings.min_weight);
  std::vector<double> jz(grid.nbins());
  for (int b = 0; b < grid.nbins(); b++) jz[b] = a.bins[b].number_flux[COMP_Z].value;
  // psi of the whole window (consistent with its j_z columns), with the
  // errors of the complete blocks; before the first block there are no
  // errors, which the classifier calls unclear.
  a.psi = stream_function(grid, jz);
  if (acc.complete_blocks() >= 1)
    a.psi.error = stream_function(grid, acc.block_number_flux(COMP_Z)).error;
  std::vector<bool> usable(grid.nbins());
  for (int b = 0; b < grid.nbins(); b++)
    usable[b] = a.bins[b].reliable && grid.z_centre(b / grid.nr()) >= settings.roll_z_min;
  a.rolls = classify_rolls(grid, a.psi, jz, settings.significance, usable);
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
  const CylindricalGrid &grid = acc.grid();
  const Scales k = scales_of(s);

  {
    File file(path);
    FILE *fp = file.get();
    write_header(fp, acc, a, s, "(r, z) bins");
    std::fprintf(fp,
                 "# psi is at the bin's outer radial edge and the bin's height (psi = 0 at r_lo)\n"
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
        std::fprintf(fp, " %.8g %.4g %d\n", a.psi.at(ir + 1, iz) * k.stream,
                     a.psi.error_at(ir + 1, iz) * k.stream, st.reliable ? 1 : 0);
      }
    file.commit();
  }
  {
    File file(path + ".z");
    FILE *fp = file.get();
    write_header(fp, acc, a, s, "packing fraction over the cross-section against height");
    std::fprintf(fp, "# columns: iz z eta eta_err\n");
    for (int iz = 0; iz < grid.nz(); iz++) {
      std::fprintf(fp, "%d %.8g", iz, grid.z_centre(iz) * k.length);
      write_field(fp, a.eta_profile[iz], 1.0);
      std::fprintf(fp, "\n");
    }
    file.commit();
  }
  {
    File file(path + ".r");
    FILE *fp = file.get();
    write_header(fp, acc, a, s, "radial temperature profiles over a height band");
    std::fprintf(fp, "# band: z from %.8g to %.8g\n", s.band_lo * k.length, s.band_hi * k.length);
    std::fprintf(fp, "# columns: ir r T2_x T2_x_err T2_z T2_z_err Tf_x Tf_x_err Tf_z Tf_z_err\n");
    for (int ir = 0; ir < grid.nr(); ir++) {
      std::fprintf(fp, "%d %.8g", ir, grid.r_centre(ir) * k.length);
      for (const auto &profile : a.temperature_profiles)
        write_field(fp, profile[ir], k.temperature);
      std::fprintf(fp, "\n");
    }
    file.commit();
  }
  if (!a.mode_amplitudes.empty()) {
    File file(path + ".modes");
    FILE *fp = file.get();
    write_header(fp, acc, a, s, "azimuthal modes of the time-averaged density");
    std::fprintf(fp, "# floor_independent, floor_one_sample: amplitude of the mode for grains "
                     "placed at random, all samples' grains independent or one sample's\n");
    std::fprintf(fp, "# columns: m amplitude floor_independent floor_one_sample\n");
    for (size_t m = 0; m < a.mode_amplitudes.size(); m++)
      std::fprintf(fp, "%zu %.8g %.6g %.6g\n", m, a.mode_amplitudes[m], a.mode_floor_independent[m],
                   a.mode_floor_one_sample[m]);
    file.commit();
  }
}

}    // namespace annulus
