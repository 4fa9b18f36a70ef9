#include "run.h"

#include "annulus_field_file.h"
#include "annulus_fields.h"
#include "data_file.h"
#include "placement.h"
#include "run_log.h"
#include "snapshot_file.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <sstream>

namespace annulus::edmd::app {

namespace {

  // Times origin + k step for k = 1..last, the last one clamped to `end`:
  // computed from k, not accumulated, so that a restarted run stops at the
  // same times as an uninterrupted one.
  class Series {
   public:
    Series(double origin, double step, long long last, double end) :
        origin_(origin), step_(step), last_(last), end_(end)
    {}
    // Skip the times up to and including t (done before a restart).
    void skip_through(double t)
    {
      k_ = std::max(1LL, static_cast<long long>(std::floor((t - origin_) / step_)) - 1);
      while (pending() && time() <= t) k_++;
    }
    bool pending() const { return k_ <= last_; }
    double time() const { return std::min(origin_ + static_cast<double>(k_) * step_, end_); }
    void advance() { k_++; }

   private:
    double origin_, step_;
    long long last_, k_ = 1;
    double end_;
  };

  class Progress {
   public:
    Progress(std::ostream *err, double t0, double t_end) : err_(err), t0_(t0), t_end_(t_end) {}
    void update(double t)
    {
      if (!err_) return;
      const auto now = std::chrono::steady_clock::now();
      if (now - last_ < std::chrono::milliseconds(250)) return;
      last_ = now;
      const double elapsed = std::chrono::duration<double>(now - start_).count();
      const double done = (t - t0_) / (t_end_ - t0_);
      const double eta = done > 0.0 ? elapsed * (1.0 - done) / done : 0.0;
      char text[160];
      std::snprintf(
          text, sizeof text, "\rannulus-edmd: t = %.4g of %.4g s (%3.0f%%), ETA %02d:%02d:%02d", t,
          t_end_, 100.0 * done, static_cast<int>(eta / 3600),
          static_cast<int>(std::fmod(eta / 60, 60)), static_cast<int>(std::fmod(eta, 60)));
      *err_ << text << std::flush;
    }
    // Erases the line, before a log row is written to the same terminal.
    void clear()
    {
      if (err_) *err_ << "\r\033[K" << std::flush;
    }

   private:
    std::ostream *err_;
    double t0_, t_end_;
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now(), last_{};
  };

  bool same(double a, double b, double tolerance)
  {
    return std::fabs(a - b) <= tolerance * std::max(std::fabs(a), std::fabs(b));
  }

  std::unique_ptr<Engine> make_engine(const Scene &scene, const RunOptions &options)
  {
    try {
      if (!options.restart.empty()) {
        const Snapshot snapshot = read_snapshot(options.restart);
        if (scene.grains && snapshot.particles.size() != scene.grains)
          throw InputError(options.restart + ": the snapshot holds " +
                           std::to_string(snapshot.particles.size()) + " grains, the scene " +
                           std::to_string(scene.grains) + " (grains.count)");
        if (snapshot.time >= scene.run.end_time())
          throw InputError(options.restart + ": the snapshot time " + format_number(snapshot.time) +
                           " s is not before the end of the run, " +
                           format_number(scene.run.end_time()) + " s");
        return std::make_unique<Engine>(scene.engine, snapshot);
      }
      return std::make_unique<Engine>(scene.engine, initial_state(scene));
    } catch (const std::invalid_argument &e) {
      const std::string source = !options.restart.empty() ? options.restart
                                 : !scene.initial.data_file.empty()
                                     ? scene.initial.data_file
                                     : scene.path + ": initial placement";
      const bool from_data_file = options.restart.empty() && !scene.initial.data_file.empty();
      throw InputError(
          source + ": the engine rejects the initial state: " + e.what() +
          (from_data_file ? " (particles are numbered from 0 in order of atom ID)" : ""));
    }
  }

  void describe_scene(RunLog &log, const Scene &scene, const Engine &engine)
  {
    const EngineConfig &c = scene.engine;
    log.comment("annulus-edmd: event-driven hard spheres; scene " + scene.path);
    log.comment("grains " + std::to_string(engine.size()) + " sigma " + format_number(c.diameter) +
                " m mass " + format_number(c.mass) + " kg gravity " + format_number(c.gravity) +
                " m/s^2 seed " + std::to_string(scene.seed));
    if (c.domain == Domain::Annulus) {
      log.comment("annulus R_i " + format_number(c.inner_radius) + " m R_o " +
                  format_number(c.outer_radius) + " m lid " +
                  (std::isfinite(c.lid_height) ? format_number(c.lid_height) + " m" : "none"));
      log.comment(std::string("drive ") + drive_shape_name(c.drive.shape()) + " amplitude " +
                  format_number(c.drive.amplitude()) + " m frequency " +
                  format_number(c.drive.frequency()) + " Hz phase " +
                  format_number(c.drive.phase()));
      log.comment("restitution grain " + format_number(c.e_grain) + " base " +
                  format_number(c.e_base) + " inner " + format_number(c.e_inner) + " outer " +
                  format_number(c.e_outer) + " lid " + format_number(c.e_lid));
    } else {
      log.comment("periodic box " + format_number(c.box[0]) + " x " + format_number(c.box[1]) +
                  " x " + format_number(c.box[2]) + " m restitution grain " +
                  format_number(c.e_grain));
    }
    log.comment("tc " + format_number(c.tc) + " s; start " + format_number(engine.time()) +
                " s, equilibration until " + format_number(scene.run.equilibration) + " s, end " +
                format_number(scene.run.end_time()) + " s");
  }

  // The time averages of the fields: samples of the grains at the times
  // equilibration + k * sample_interval, k = 1..count().
  class FieldSampler {
   public:
    explicit FieldSampler(const Scene &scene) :
        scene_(scene), accumulator_(CylindricalGrid(field_grid(scene)),
                                    scene.binning.overlap_weighting, scene.binning.block),
        sums_(accumulator_.empty_sums())
    {
      if (scene.binning.sectors > 1) sector_counts_.assign(scene.binning.sectors, 0.0);
    }

    long long count() const
    {
      return static_cast<long long>(
          std::floor(scene_.run.averaging / scene_.run.sample_interval + 1e-9));
    }

    std::string describe() const
    {
      return "fields: " + std::to_string(accumulator_.grid().nr()) + " x " +
             std::to_string(accumulator_.grid().nz()) + " bins, " + std::to_string(count()) +
             " samples every " + format_number(scene_.run.sample_interval) + " s from " +
             format_number(scene_.run.equilibration) + " s";
    }

    void sample(const Engine &engine)
    {
      grains_.clear();
      const double mass = scene_.engine.mass, radius = 0.5 * scene_.engine.diameter;
      for (const auto &p : engine.state_now())
        grains_.push_back({p.x, p.y, p.z, p.vx, p.vy, p.vz, mass, radius});
      accumulator_.add_grains(grains_, sums_);
      accumulator_.commit_sample(sums_);
      if (!sector_counts_.empty()) add_sector_counts(accumulator_.grid(), grains_, sector_counts_);
    }

    // Writes the files when there was a sample; returns the log's note.
    std::string write(double time) const
    {
      if (accumulator_.samples() == 0)
        return "fields: no sample in this run, no field file written";
      FieldFileSettings settings = field_file_settings(scene_);
      settings.time = time;
      const FieldAnalysis analysis = analyse_fields(accumulator_, settings, sector_counts_);
      write_field_files(scene_.output.fields, accumulator_, analysis, settings);
      return "fields: " + std::to_string(accumulator_.samples()) + " samples, " +
             std::to_string(accumulator_.complete_blocks()) + " blocks, rolls " +
             roll_class_name(analysis.rolls.roll_class) + ", order parameter " +
             format_number(analysis.rolls.order) + " +- " +
             format_number(analysis.rolls.order_error) + ", written to " + scene_.output.fields;
    }

   private:
    const Scene &scene_;
    FieldAccumulator accumulator_;
    SampleSums sums_;
    std::vector<double> sector_counts_;
    std::vector<Grain> grains_;
  };

  // The log's last line: the events, the largest overlap, the energy balance.
  std::string end_note(const Engine &engine)
  {
    return "end: " + std::to_string(engine.tallies().events) + " events, largest overlap seen " +
           format_number(engine.max_overlap_seen()) + " sigma, energy balance residual " +
           format_number(engine.energy_residual());
  }

  void ensure_parent(const std::string &path)
  {
    if (path.empty()) return;
    const auto parent = std::filesystem::path(path).parent_path();
    std::error_code error;
    if (!parent.empty()) std::filesystem::create_directories(parent, error);
    if (error)
      throw std::runtime_error(parent.string() + ": cannot make the output directory (" +
                               error.message() + ")");
  }

}    // namespace

std::vector<ParticleState> initial_state(const Scene &scene)
{
  if (scene.initial.data_file.empty()) return place_grains(scene);
  const std::string &path = scene.initial.data_file;
  DataFileGrains data = read_data_file(path);
  const EngineConfig &c = scene.engine;
  if (scene.grains && data.particles.size() != scene.grains)
    throw InputError(path + ": the data file holds " + std::to_string(data.particles.size()) +
                     " atoms, the scene's grains.count is " + std::to_string(scene.grains));
  // The engine is monodisperse: every grain must be the scene's grain.
  for (size_t i = 0; i < data.particles.size(); i++) {
    if (!same(data.diameters[i], c.diameter, 1e-12))
      throw InputError(path + ": atom " + std::to_string(i + 1) + " (in ID order) has diameter " +
                       format_number(data.diameters[i]) + ", the scene's grains.diameter is " +
                       format_number(c.diameter));
    if (!same(data.densities[i], scene.density(), 1e-9))
      throw InputError(path + ": atom " + std::to_string(i + 1) + " (in ID order) has density " +
                       format_number(data.densities[i]) + ", the scene's grains give " +
                       format_number(scene.density()) + " kg/m^3");
  }
  if (c.domain == Domain::PeriodicBox)
    for (int k = 0; k < 3; k++) {
      if (!same(data.box_hi[k] - data.box_lo[k], c.box[k], 1e-12))
        throw InputError(path + ": the data file's box length " +
                         format_number(data.box_hi[k] - data.box_lo[k]) +
                         " differs from the scene's domain.box " + format_number(c.box[k]));
      for (auto &p : data.particles) (&p.x)[k] -= data.box_lo[k];
    }
  return data.particles;
}

void run_scene(const Scene &scene, const RunOptions &options, std::ostream &out, std::ostream &err)
{
  const OutputSettings &o = scene.output;
  const std::unique_ptr<Engine> engine = make_engine(scene, options);
  if (options.check_only) {
    RunLog summary("", &out);
    describe_scene(summary, scene, *engine);
    summary.comment("check: the scene and its initial state are valid");
    return;
  }
  for (const auto *path : {&o.fields, &o.log, &o.snapshot, &o.data_file, &o.equilibrated_data_file})
    ensure_parent(*path);

  RunLog log(o.log, options.echo ? &out : nullptr);
  describe_scene(log, scene, *engine);
  const double t_start = engine->time(), t_end = scene.run.end_time();
  const double t_eq = scene.run.equilibration;

  std::optional<FieldSampler> fields;
  if (!o.fields.empty() && scene.run.averaging > 0.0) {
    fields.emplace(scene);
    log.comment(fields->describe());
  }
  Series samples(t_eq, scene.run.sample_interval, fields ? fields->count() : 0, t_end);
  Series logs(0.0, o.log_interval, static_cast<long long>(std::ceil(t_end / o.log_interval)),
              t_end);
  samples.skip_through(t_start);
  logs.skip_through(t_start);
  bool equilibrated_pending = !o.equilibrated_data_file.empty() && t_eq >= t_start;

  log.columns();
  log.row(*engine);
  double logged_at = t_start;
  Progress progress(options.progress ? &err : nullptr, t_start, t_end);
  const std::uint64_t events_at_start = engine->tallies().events;
  // A failed guard (RunFailure: collapse, a grain beyond a wall, a runaway
  // speed, ...) ends the run with a last log row and a note; the files
  // written until then stay valid, the final ones are not written.
  try {
    for (double t = t_start; t < t_end || equilibrated_pending;) {
      double stop = t_end;
      if (samples.pending()) stop = std::min(stop, samples.time());
      if (logs.pending()) stop = std::min(stop, logs.time());
      if (equilibrated_pending) stop = std::min(stop, t_eq);
      if (stop > t) {
        std::uint64_t budget = UINT64_MAX;
        if (scene.run.max_events) {
          const std::uint64_t used = engine->tallies().events - events_at_start;
          budget = used < scene.run.max_events ? scene.run.max_events - used : 0;
        }
        if (!engine->run_until(stop, budget)) {
          progress.clear();
          if (!o.snapshot.empty()) write_snapshot(o.snapshot, engine->snapshot());
          throw std::runtime_error(
              "run.max_events (" + std::to_string(scene.run.max_events) +
              ") reached at t = " + format_number(engine->time()) + " s" +
              (o.snapshot.empty() ? "" : "; snapshot written to " + o.snapshot));
        }
        t = stop;
      }
      if (samples.pending() && samples.time() == t) {
        fields->sample(*engine);
        samples.advance();
      }
      if (logs.pending() && logs.time() == t) {
        if (t != logged_at) {
          progress.clear();
          engine->check();
          log.row(*engine);
        }
        logged_at = t;
        logs.advance();
      }
      if (equilibrated_pending && t == t_eq) {
        write_data_file(o.equilibrated_data_file, scene.engine, engine->state_now(), t);
        equilibrated_pending = false;
      }
      progress.update(t);
    }
    engine->check();
  } catch (const RunFailure &failure) {
    progress.clear();
    log.row(*engine);
    log.comment(std::string("stopped: ") + failure.what());
    log.comment(end_note(*engine));
    const bool equilibrated_written = !equilibrated_pending && !o.equilibrated_data_file.empty();
    throw std::runtime_error(std::string(failure.what()) + "; the run stopped there: " +
                             (equilibrated_written
                                  ? "the log and the equilibrated data file written so far stay"
                                  : "the log written so far stays") +
                             " valid; no field, data or snapshot file was written at the end");
  }
  progress.clear();
  if (logged_at != t_end) log.row(*engine);

  if (fields) log.comment(fields->write(engine->time()));
  if (!o.data_file.empty()) write_data_file(o.data_file, scene.engine, engine->state_now(), t_end);
  if (!o.snapshot.empty()) write_snapshot(o.snapshot, engine->snapshot());
  log.comment(end_note(*engine));
}

}    // namespace annulus::edmd::app
