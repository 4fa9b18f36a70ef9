#include "run.h"

#include "annulus_field_file.h"
#include "annulus_fields.h"
#include "annulus_output_file.h"
#include "data_file.h"
#include "placement.h"
#include "run_log.h"
#include "snapshot_file.h"
#include "tracer_file.h"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>

namespace annulus::edmd::app {

namespace {

  namespace fs = std::filesystem;

  // Events between two looks at the signal flag: a few hundredths of a
  // second of a run.
  constexpr std::uint64_t kEventsPerChunk = 1u << 16;
  // The share of the machine's memory a run may plan to take.
  constexpr double kMemoryShare = 0.8;

  // ------------------------------------------------------------ signals --

  volatile std::sig_atomic_t g_signal = 0;

  extern "C" void on_stop_signal(int signal)
  {
    // A second signal ends the program at once (files are written whole:
    // the last complete ones stay).
    if (g_signal != 0) {
      std::signal(signal, SIG_DFL);
      std::raise(signal);
      return;
    }
    g_signal = signal;
  }

  const char *signal_name(int signal)
  {
    return signal == SIGTERM ? "SIGTERM" : signal == SIGINT ? "SIGINT" : "a signal";
  }

  // SIGTERM (a batch system's time limit, kill) and SIGINT (Ctrl-C) set a
  // flag that the run looks at between chunks of events; SIGPIPE is ignored
  // (a log FIFO whose reader goes away is a write error, not a death). The
  // previous handlers come back at the end of the run.
  class StopSignals {
   public:
    StopSignals()
    {
      g_signal = 0;
      struct sigaction action {};
      action.sa_handler = on_stop_signal;
      sigemptyset(&action.sa_mask);
      sigaction(SIGTERM, &action, &old_term_);
      sigaction(SIGINT, &action, &old_int_);
      struct sigaction ignore {};
      ignore.sa_handler = SIG_IGN;
      sigemptyset(&ignore.sa_mask);
      sigaction(SIGPIPE, &ignore, &old_pipe_);
    }
    ~StopSignals()
    {
      sigaction(SIGTERM, &old_term_, nullptr);
      sigaction(SIGINT, &old_int_, nullptr);
      sigaction(SIGPIPE, &old_pipe_, nullptr);
      g_signal = 0;
    }
    StopSignals(const StopSignals &) = delete;
    StopSignals &operator=(const StopSignals &) = delete;
    int received() const { return g_signal; }

   private:
    struct sigaction old_term_ {
    }, old_int_{}, old_pipe_{};
  };

  // ------------------------------------------------------------- series --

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
      if (!(step_ > 0.0)) return;
      const double k = std::floor((t - origin_) / step_) - 1.0;
      k_ = k > 1.0 ? static_cast<long long>(std::min(k, static_cast<double>(last_))) : 1;
      while (pending() && time() <= t) k_++;
    }
    void start_at(long long k) { k_ = k; }
    long long index() const { return k_; }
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

  std::string hex(double x)
  {
    char text[40];
    std::snprintf(text, sizeof text, "%a", x);
    return text;
  }

  // ------------------------------------------------------------- fields --

  // The time averages of the fields: samples of the grains at the times
  // equilibration + k * sample_interval, k = 1..count(). The accumulator
  // gets whole blocks only (a block's sums, then empty samples to complete
  // it); the block being filled is kept here. Its state is then the
  // complete blocks and the current one, which a snapshot carries and a
  // restart replays exactly, so that a run continued from a snapshot
  // averages bitwise as the uninterrupted one (issue 15, item 6).
  class FieldSampler {
   public:
    explicit FieldSampler(const Scene &scene) :
        scene_(scene), accumulator_(CylindricalGrid(field_grid(scene)),
                                    scene.binning.overlap_weighting, scene.binning.block),
        sums_(accumulator_.empty_sums()), empty_(accumulator_.empty_sums()),
        current_(sums_.values.size(), 0.0), window_start_(scene.run.equilibration)
    {
      if (scene.binning.sectors > 1) sector_counts_.assign(scene.binning.sectors, 0.0);
    }

    long long count() const
    {
      return static_cast<long long>(
          std::floor(scene_.run.averaging / scene_.run.sample_interval + 1e-9));
    }
    long long samples() const { return samples_; }

    // The settings the window depends on: equal signatures, equal sample
    // times and bins.
    std::string signature() const
    {
      const GridSpec &g = accumulator_.grid().spec();
      std::ostringstream s;
      s << "grid " << g.nr << ' ' << g.nz << ' ' << g.ntheta << " r " << hex(g.r_lo) << ' '
        << hex(g.r_hi) << " z " << hex(g.z_lo) << ' ' << hex(g.z_hi) << " weighting "
        << (accumulator_.overlap_weighting() ? "overlap" : "centre") << " block "
        << accumulator_.samples_per_block() << " samples " << hex(scene_.run.equilibration) << ' '
        << hex(scene_.run.sample_interval);
      return s.str();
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
      for (std::size_t i = 0; i < current_.size(); i++) current_[i] += sums_.values[i];
      samples_++;
      if (++in_block_ == accumulator_.samples_per_block()) {
        commit(current_, in_block_);
        std::fill(current_.begin(), current_.end(), 0.0);
        in_block_ = 0;
      }
      if (!sector_counts_.empty()) add_sector_counts(accumulator_.grid(), grains_, sector_counts_);
    }

    FieldWindowState state() const
    {
      FieldWindowState s;
      s.signature = signature();
      s.samples = samples_;
      s.samples_in_block = in_block_;
      s.current_block = current_;
      s.blocks = accumulator_.block_sums();
      s.sector_counts = sector_counts_;
      s.start_tallies = start_tallies_;
      return s;
    }

    // Continues the window of a snapshot; returns why not ("") when its
    // settings differ. Throws InputError (naming `path`) on a window that
    // does not add up.
    std::string restore(const FieldWindowState &s, const std::string &path)
    {
      if (s.signature != signature())
        return "the snapshot's window has other settings (" + s.signature +
               "; the scene's: " + signature() + ")";
      const std::size_t values = current_.size();
      const int block = accumulator_.samples_per_block();
      bool whole =
          s.current_block.size() == values && s.samples_in_block >= 0 &&
          s.samples_in_block < block &&
          s.samples == static_cast<long long>(s.blocks.size()) * block + s.samples_in_block &&
          s.sector_counts.size() == sector_counts_.size();
      for (const auto &b : s.blocks) whole = whole && b.size() == values;
      if (!whole)
        throw InputError(path + ": the fields' window does not match its own settings (" +
                         std::to_string(s.samples) + " samples, " +
                         std::to_string(s.blocks.size()) + " blocks of " + std::to_string(block) +
                         ", " + std::to_string(s.samples_in_block) + " in the current one)");
      for (const auto &b : s.blocks) commit(b, block);
      current_ = s.current_block;
      in_block_ = s.samples_in_block;
      samples_ = s.samples;
      sector_counts_ = s.sector_counts;
      start_tallies_ = s.start_tallies;
      return "";
    }

    // The window's start: the end of the equilibration, or a restart that
    // does not continue a window. The field files give its time, and the
    // collisions since then (the contacts lines).
    void start_window(double t, const Tallies &tallies)
    {
      window_start_ = t;
      start_tallies_ = tallies;
    }

    // The outcome of write(): the log's note, and when the set could not be
    // written to output.fields, why and where it went instead.
    struct Written {
      std::string note;
      std::string fallback;    // empty when the set is at output.fields
    };

    // Writes the files when there was a sample. The accumulator then holds
    // the block being filled too: the last call. A set that cannot be
    // written to output.fields goes whole to the first fallback that takes
    // it (issue 15, item 3: the averages are kept), as fix annulus/ave
    // does; throws when none does.
    Written write(const Engine &engine)
    {
      const double time = engine.time();
      if (samples_ == 0) return {"fields: no sample in this run, no field file written", ""};
      if (in_block_ > 0) commit(current_, in_block_);
      in_block_ = 0;
      FieldFileSettings settings = field_file_settings(scene_);
      settings.time = time;
      settings.window_start = window_start_;
      settings.contacts = contact_summaries(engine.tallies().since(start_tallies_), scene_.engine);
      const FieldAnalysis analysis = analyse_fields(accumulator_, settings, sector_counts_);
      const std::string &path = scene_.output.fields;
      const std::vector<std::string> destinations =
          field_file_destinations(path, "annulus-edmd-" + std::to_string(getpid()) + "-" +
                                            fs::path(path).filename().string());
      const FieldFilesWritten written =
          write_field_files_to_first(destinations, accumulator_, analysis, settings);
      std::string failures;
      for (const std::string &failure : written.failures)
        failures += (failures.empty() ? "" : "; ") + failure;
      if (written.index < 0)
        throw std::runtime_error("the averages of " + std::to_string(accumulator_.samples()) +
                                 " samples are lost: " + failures);
      const std::string &where = destinations[written.index];
      Written result;
      result.note = "fields: " + std::to_string(accumulator_.samples()) + " samples, " +
                    std::to_string(accumulator_.complete_blocks()) + " blocks, rolls " +
                    roll_class_name(analysis.rolls.roll_class) + ", order parameter " +
                    format_number(analysis.rolls.order) + " +- " +
                    format_number(analysis.rolls.order_error) + ", written to " + where;
      if (written.index > 0) {
        std::string set;
        for (const std::string &file : field_file_paths(where, scene_.binning.sectors > 1))
          set += (set.empty() ? "" : " ") + file;
        result.fallback = failures + "; the field files were written to " + where +
                          " instead (the whole set: " + set + ")";
      }
      return result;
    }

   private:
    // `sums` as one sample, then `samples - 1` empty ones: the accumulator
    // counts them all, and its sums are exact functions of the blocks'.
    void commit(const std::vector<double> &sums, int samples)
    {
      SampleSums block;
      block.values = sums;
      accumulator_.commit_sample(block);
      for (int k = 1; k < samples; k++) accumulator_.commit_sample(empty_);
    }

    const Scene &scene_;
    FieldAccumulator accumulator_;
    SampleSums sums_, empty_;
    std::vector<double> current_;    // the sums of the block being filled
    int in_block_ = 0;
    long long samples_ = 0;
    std::vector<double> sector_counts_;
    std::vector<Grain> grains_;
    double window_start_;
    Tallies start_tallies_;
  };

  // ------------------------------------------------------------ outputs --

  // An output file of the run: the scene key that names it and the path (a
  // field file's companions FILE.z, ... have the key of FILE).
  struct OutputPath {
    std::string key, path;
    bool companion = false;
    bool in_place = false;    // the log, written as the run goes
    // How messages name it.
    std::string label() const { return companion ? key + " (its companion " + path + ")" : key; }
  };

  std::vector<OutputPath> output_paths(const Scene &scene)
  {
    const OutputSettings &o = scene.output;
    std::vector<OutputPath> out;
    if (!o.log.empty()) out.push_back({"output.log", o.log, false, true});
    if (!o.fields.empty() && scene.run.averaging > 0.0)
      for (const std::string &path : field_file_paths(o.fields, scene.binning.sectors > 1))
        out.push_back({"output.fields", path, path != o.fields});
    if (!o.snapshot.empty()) out.push_back({"output.snapshot", o.snapshot});
    if (!o.data_file.empty()) out.push_back({"output.data_file", o.data_file});
    if (!o.equilibrated_data_file.empty())
      out.push_back({"output.equilibrated_data_file", o.equilibrated_data_file});
    if (!o.tracers.empty()) out.push_back({"output.tracers", o.tracers, false, true});
    return out;
  }

  // The file a path names, for comparing paths: absolute, with symlinks of
  // its existing part resolved.
  std::string resolved(const std::string &path)
  {
    std::error_code error;
    const fs::path absolute = fs::absolute(path, error);
    if (error) return path;
    const fs::path canonical = fs::weakly_canonical(absolute, error);
    return error ? absolute.lexically_normal().string() : canonical.string();
  }

  // Why `path` could not be written, or "". Directories still to be made
  // (they are made just before the run) are judged by the nearest existing
  // one above them. The log is written in place: an existing one must be
  // writable itself.
  std::string path_problem(const OutputPath &output)
  {
    const fs::path parent = fs::path(output.path).parent_path();
    std::error_code error;
    if (!parent.empty() && !fs::exists(parent, error)) {
      fs::path up = parent;
      while (!up.empty() && !fs::exists(up, error)) up = up.parent_path();
      const std::string existing = up.empty() ? "." : up.string();
      if (!fs::is_directory(existing, error))
        return "cannot make the directory " + parent.string() + ": " + existing +
               " is not a directory";
      if (access(existing.c_str(), W_OK | X_OK) != 0)
        return "cannot make the directory " + parent.string() + " in " + existing + ": " +
               std::strerror(errno);
      return "";
    }
    std::string problem = output_problem(output.path);
    struct stat st;
    if (problem.empty() && output.in_place && stat(output.path.c_str(), &st) == 0 &&
        access(output.path.c_str(), W_OK) != 0)
      problem = "cannot write " + output.path + ": " + std::strerror(errno);
    return problem;
  }

  // Every output is checked before anything is written (issue 15, items 1
  // to 5): each must be writable (with the system's reason when not), and
  // none may name another output or an input (the scene, its data file, the
  // snapshot restarted from), compared as resolved paths and, for existing
  // files, as files (hard links). A device or a FIFO is written in place
  // and replaces nothing: any number of outputs may name one. With
  // make_directories the missing directories are made first.
  void check_outputs(const Scene &scene, const RunOptions &options, bool make_directories)
  {
    const std::vector<OutputPath> outputs = output_paths(scene);
    struct Input {
      std::string name, path;
    };
    std::vector<Input> inputs{{"the scene file", scene.path}};
    if (!scene.initial.data_file.empty())
      inputs.push_back({"initial.data_file", scene.initial.data_file});
    if (!options.restart.empty()) inputs.push_back({"the snapshot of --restart", options.restart});
    auto is_default = [&](const std::string &key) {
      const auto origin = scene.origins.find(key);
      const std::string mark = ", the default";
      return origin == scene.origins.end() ||
             (origin->second.got.size() >= mark.size() &&
              origin->second.got.compare(origin->second.got.size() - mark.size(), mark.size(),
                                         mark) == 0);
    };
    for (std::size_t i = 0; i < outputs.size(); i++) {
      const OutputPath &o = outputs[i];
      if (make_directories) {
        const fs::path parent = fs::path(o.path).parent_path();
        std::error_code error;
        if (!parent.empty()) fs::create_directories(parent, error);
        if (error)
          throw InputError(
              scene.key_message(o.key, "cannot be written: cannot make the directory " +
                                           parent.string() + " (" + error.message() + ")"));
      }
      const std::string problem = path_problem(o);
      const std::string companion = o.companion ? "(its companion " + o.path + ") " : "";
      if (!problem.empty())
        throw InputError(scene.key_message(o.key, companion + "cannot be written: " + problem));
      if (is_special_file(o.path)) continue;
      for (const Input &input : inputs)
        if (same_file(o.path, input.path))
          throw InputError(scene.key_message(o.key, companion + "names " + input.name + " (" +
                                                        resolved(input.path) +
                                                        "): an output must not replace an input"));
      for (std::size_t j = 0; j < i; j++)
        if (!is_special_file(outputs[j].path) && same_file(o.path, outputs[j].path)) {
          // Named: the one the user gave rather than a default.
          const OutputPath *named = &o, *other = &outputs[j];
          if (is_default(o.key) && !is_default(other->key)) std::swap(named, other);
          throw InputError(scene.key_message(
              named->key, (named->companion ? "(its companion " + named->path + ") " : "") +
                              "names the same file as " + other->label() + " (" + resolved(o.path) +
                              "): each output needs a file of its own"));
        }
    }
  }

  // Runs a writer of the output `key`; a failure is reported with the key.
  template <class Write> void write_output(const Scene &scene, const std::string &key, Write write)
  {
    try {
      write();
    } catch (const InputError &) {
      throw;
    } catch (const std::runtime_error &e) {
      throw std::runtime_error(
          scene.key_message(key, std::string("could not be written: ") + e.what()));
    }
  }

  // ------------------------------------------------------------- memory --

  // The memory this machine (or this process's cgroup) has, in bytes.
  double available_memory()
  {
    const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
    double bytes = pages > 0 && page > 0 ? static_cast<double>(pages) * page : INFINITY;
    std::ifstream limit("/sys/fs/cgroup/memory.max");
    std::string word;
    if (limit >> word && word != "max") {
      char *end = nullptr;
      const double cgroup = std::strtod(word.c_str(), &end);
      if (*end == '\0' && cgroup > 0.0) bytes = std::min(bytes, cgroup);
    }
    return bytes;
  }

  std::string gigabytes(double bytes)
  {
    char text[40];
    std::snprintf(text, sizeof text, "%.3g GB", bytes / 1e9);
    return text;
  }

  // Refuses a run that would need more memory than the machine has, before
  // anything large is allocated (issue 15, item 13: a huge grain count or
  // domain gave std::bad_alloc after trying to allocate gigabytes). The
  // grains come from `source`: the scene's grains.count (empty), or the
  // file named.
  void check_memory(const Scene &scene, std::size_t grains, double highest_z,
                    const std::string &source)
  {
    const double engine = Engine::memory_needed(scene.engine, grains, highest_z);
    const double grid = Engine::memory_needed(scene.engine, 0, highest_z);    // the cells alone
    // The front end's copies: the initial state, the grains at a stop and
    // those of a field sample.
    const double front =
        static_cast<double>(grains) * (2.0 * sizeof(ParticleState) + sizeof(Grain));
    double fields = 0.0;
    if (!scene.output.fields.empty() && scene.run.averaging > 0.0) {
      const GridSpec g = field_grid(scene);
      const double values = static_cast<double>(g.nr) * g.nz * SampleSums::kPerBin;
      const double blocks =
          std::floor(scene.run.averaging / scene.run.sample_interval) / scene.binning.block;
      // The blocks, twice while a snapshot is written.
      fields =
          (blocks * (scene.output.snapshot.empty() ? 1.0 : 2.0) + 4.0) * values * sizeof(double);
    }
    const double total = engine + front + fields, available = available_memory();
    if (!(total > kMemoryShare * available)) return;
    const std::string what =
        "need about " + gigabytes(total) + " of memory (the engine's cell grid " + gigabytes(grid) +
        ", " + std::to_string(grains) + " grains " + gigabytes(engine - grid + front) +
        ", the fields' blocks " + gigabytes(fields) + "), more than " +
        format_number(100 * kMemoryShare) + "% of the " + gigabytes(available) +
        " this machine has";
    const bool box = scene.engine.domain == Domain::PeriodicBox;
    const std::string domain = box ? "domain.box" : "domain.outer_radius";
    if (fields >= grid && fields >= engine - grid + front)
      throw InputError(scene.key_message("run.sample_interval", "and binning.block would " + what +
                                                                    "; raise binning.block"));
    if (grid >= engine - grid + front)
      throw InputError(scene.key_message(domain, "(the domain's size) would " + what));
    if (!source.empty()) throw InputError(source + ": its grains would " + what);
    if (scene.origins.count("grains.count"))
      throw InputError(scene.key_message("grains.count", "would " + what));
    throw InputError(scene.key_message("grains.packing_fraction", "would " + what));
  }

  double highest(const std::vector<ParticleState> &states)
  {
    double z = -INFINITY;
    for (const auto &p : states) z = std::max(z, p.z);
    return z;
  }

  // ------------------------------------------------------------- engine --

  // The snapshot of a restart checked against the scene: the grains it
  // belongs to, the count, the time.
  void check_snapshot(const Scene &scene, const SnapshotFile &file, const std::string &path)
  {
    const EngineConfig &c = scene.engine;
    const Snapshot &snapshot = file.state;
    if (file.has_grains) {
      // Line 2, the grains line of format 2 (issue 15, item 13).
      auto refuse = [&](const std::string &what, const std::string &key, const std::string &got) {
        const auto origin = scene.origins.find(key);
        throw InputError(path + ":2: " + what + ", the scene's " + key +
                         (origin != scene.origins.end() ? " (" + origin->second.where + ")" : "") +
                         " differs: a snapshot continues the scene that wrote it (got '" + got +
                         "')");
      };
      if (file.domain != c.domain)
        refuse(std::string("the snapshot is of ") +
                   (file.domain == Domain::PeriodicBox ? "a periodic box" : "the annulus"),
               "domain.type", file.domain == Domain::PeriodicBox ? "box" : "annulus");
      if (!same(file.diameter, c.diameter, 1e-12))
        refuse("the snapshot's grains have diameter " + format_number(file.diameter) + " m",
               "grains.diameter", hex(file.diameter));
      if (!same(file.mass, c.mass, 1e-9))
        refuse("the snapshot's grains have mass " + format_number(file.mass) + " kg",
               scene.origins.count("grains.mass") ? "grains.mass" : "grains.density",
               hex(file.mass));
    }
    if (scene.grains && snapshot.particles.size() != scene.grains)
      throw InputError(path + ": the snapshot holds " + std::to_string(snapshot.particles.size()) +
                       " grains, the scene " + std::to_string(scene.grains) + " (grains.count)");
    if (snapshot.time >= scene.run.end_time())
      throw InputError(path + ": the snapshot time " + format_number(snapshot.time) +
                       " s is not before the end of the run, " +
                       format_number(scene.run.end_time()) + " s");
  }

  std::unique_ptr<Engine> make_engine(const Scene &scene, const RunOptions &options,
                                      SnapshotFile &restart)
  {
    try {
      if (!options.restart.empty()) {
        restart = read_snapshot_file(options.restart);
        check_snapshot(scene, restart, options.restart);
        check_memory(scene, restart.state.particles.size(), highest(restart.state.particles),
                     options.restart);
        return std::make_unique<Engine>(scene.engine, restart.state);
      }
      if (scene.initial.data_file.empty()) {
        const double top = scene.engine.base_top() + scene.initial.height_to;
        check_memory(scene, scene.grains, top, "");
      }
      const std::vector<ParticleState> initial = initial_state(scene);
      if (!scene.initial.data_file.empty())
        check_memory(scene, initial.size(), highest(initial), scene.initial.data_file);
      return std::make_unique<Engine>(scene.engine, initial);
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
      log.comment("annulus R_i " + format_number(c.geometry.inner_radius()) + " m R_o " +
                  format_number(c.geometry.outer_radius()) + " m lid " +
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
    if (c.rotation()) {
      std::string line = "friction (mu, beta0)";
      for (const ContactKind &k : kContactKinds) {
        const Roughness &r = c.*k.roughness;
        if (r.rough())
          line += std::string(" ") + k.name + " " + format_number(r.friction) + " " +
                  format_number(r.tangential_restitution);
      }
      log.comment(line + ", smooth elsewhere; inertia " + format_number(c.inertia));
    }
    log.comment("tc " + format_number(c.tc) + " s; start " + format_number(engine.time()) +
                " s, equilibration until " + format_number(scene.run.equilibration) + " s, end " +
                format_number(scene.run.end_time()) + " s");
  }

  // The log's last lines: the collisions of each kind since t = 0
  // (docs/annulus_edmd.rst, "Per-boundary diagnostics"), then the events,
  // the largest overlap and the energy balance.
  void write_end_notes(RunLog &log, const Engine &engine)
  {
    const EngineConfig &config = engine.config();
    for (const ContactSummary &c : contact_summaries(engine.tallies(), config))
      log.comment(contact_line(c));
    // Rough kinds: the collisions given a tangential impulse, the share of
    // them that slid (at the Coulomb limit) and the energy they took.
    for (const ContactKind &k : kContactKinds) {
      const ContactTally &t = engine.tallies().*k.tally;
      if (!(config.*k.roughness).rough() || t.collisions == 0) continue;
      log.comment(std::string("friction ") + k.name + ": rough " + std::to_string(t.rough) +
                  " sliding " + format_number(t.sliding_share()) + " tangential_dissipated " +
                  format_number(t.tangential_dissipated) + " J");
    }
    log.comment("end: " + std::to_string(engine.tallies().events) +
                " events, largest overlap seen " + format_number(engine.max_overlap_seen()) +
                " sigma, energy balance residual " + format_number(engine.energy_residual()));
  }

}    // namespace

bool same_file(const std::string &a, const std::string &b)
{
  if (resolved(a) == resolved(b)) return true;
  std::error_code error;    // hard links
  return fs::exists(a, error) && fs::exists(b, error) && fs::equivalent(a, b, error) && !error;
}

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
      for (auto &p : data.particles) {
        double *coordinates[3] = {&p.x, &p.y, &p.z};
        *coordinates[k] -= data.box_lo[k];
      }
    }
  return data.particles;
}

namespace {

  // A scene without a speed scale of its own (a box, or an annulus without
  // gravity and drive, of grains from a file) takes the initial state's.
  void check_end_time_against_state(const Scene &scene, const Engine &engine)
  {
    if (scene_speed_scale(scene) > 0.0) return;
    double sum = 0.0;
    const auto now = engine.state_now();
    for (const auto &p : now) sum += p.vx * p.vx + p.vy * p.vy + p.vz * p.vz;
    const std::string problem = end_time_problem(
        scene, std::sqrt(sum / static_cast<double>(now.size())), "the initial grains' rms speed");
    if (!problem.empty()) throw InputError(problem);
  }

  // The log's notes on a restart; continues the snapshot's averaging window
  // in fields when it can, or starts a new one at the restart.
  std::vector<std::string> restart_notes(const Scene &scene, const RunOptions &options,
                                         const SnapshotFile &restart, const Engine &engine,
                                         std::optional<FieldSampler> &fields)
  {
    std::vector<std::string> notes;
    if (options.restart.empty()) return notes;
    const double t_start = engine.time();
    notes.push_back(
        "restart: from " + options.restart + " at t = " + format_number(t_start) + " s" +
        (restart.has_grains ? ""
                            : " (a snapshot of format 1: its grains are not checked against the "
                              "scene's, and it carries no fields)"));
    if (!fields) return notes;
    std::string why = "the snapshot carries no averaging window";
    if (restart.fields) why = fields->restore(*restart.fields, options.restart);
    if (!why.empty() && t_start > scene.run.equilibration) {
      fields->start_window(t_start, engine.tallies());
      notes.push_back("fields: a new averaging window starts at the restart, t = " +
                      format_number(t_start) + " s: " + why);
    } else if (why.empty()) {
      notes.push_back("fields: the averaging window continues, " +
                      std::to_string(fields->samples()) + " samples so far");
    }
    return notes;
  }

  // What a failed run leaves valid, for its error message.
  std::string kept_files(bool equilibrated_written, double snapshot_at)
  {
    std::vector<std::string> kept{"the log"};
    if (equilibrated_written) kept.push_back("the equilibrated data file");
    if (!std::isnan(snapshot_at))
      kept.push_back("the periodic snapshot of t = " + format_number(snapshot_at) + " s");
    std::string files = kept[0];
    for (std::size_t i = 1; i < kept.size(); i++)
      files += (i + 1 == kept.size() ? " and " : ", ") + kept[i];
    return files + " written so far " + (kept.size() > 1 ? "stay" : "stays") + " valid";
  }

  // The run from its start to its end: the engine advanced from one due
  // output to the next (samples, log rows, snapshots, the end of the
  // equilibration), each written when due.
  class ScheduledRun {
   public:
    ScheduledRun(const Scene &scene, const RunOptions &options, Engine &engine,
                 std::optional<FieldSampler> &fields, std::optional<TracerFile> &tracers,
                 RunLog &log, std::ostream &err) :
        scene_(scene),
        o_(scene.output), engine_(engine), fields_(fields), tracers_(tracers), log_(log),
        t_start_(engine.time()), t_end_(scene.run.end_time()), t_eq_(scene.run.equilibration),
        samples_(t_eq_, scene.run.sample_interval, fields ? fields->count() : 0, t_end_),
        tracer_samples_(
            t_eq_, o_.tracer_interval,
            tracers ? static_cast<long long>(std::floor(scene.run.averaging / o_.tracer_interval))
                    : 0,
            t_end_),
        logs_(0.0, o_.log_interval, static_cast<long long>(std::ceil(t_end_ / o_.log_interval)),
              t_end_),
        snapshots_(0.0, o_.snapshot_interval,
                   o_.snapshot_interval > 0.0
                       ? static_cast<long long>(std::ceil(t_end_ / o_.snapshot_interval))
                       : 0,
                   t_end_),
        equilibrated_pending_(!o_.equilibrated_data_file.empty() && t_eq_ >= t_start_),
        // The window's collision tallies start at the end of the
        // equilibration (a window continued from a snapshot carries its own).
        window_start_pending_(fields && fields->samples() == 0 && t_eq_ >= t_start_),
        logged_at_(t_start_), progress_(options.progress ? &err : nullptr, t_start_, t_end_),
        events_at_start_(engine.tallies().events)
    {
      if (fields_ && fields_->samples() > 0)
        samples_.start_at(fields_->samples() + 1);    // the continued window's next sample
      else
        samples_.skip_through(t_start_);
      logs_.skip_through(t_start_);
      snapshots_.skip_through(t_start_);
      tracer_samples_.skip_through(t_start_);
    }

    // A failed guard (RunFailure: collapse, a grain beyond a wall, a runaway
    // speed, ...) ends the run with a last log row and a note; the files
    // written until then stay valid, the final ones are not written.
    void run()
    {
      log_.columns();
      log_.row(engine_);
      try {
        for (double t = t_start_; t < t_end_ || equilibrated_pending_;) {
          if (signals_.received()) stop_on_signal();
          t = advance(t, next_stop());
          write_due(t);
          progress_.update(t);
        }
        engine_.check();
      } catch (const RunFailure &failure) {
        progress_.clear();
        log_.row(engine_);
        log_.comment(std::string("stopped: ") + failure.what());
        write_end_notes(log_, engine_);
        const bool equilibrated_written =
            !equilibrated_pending_ && !o_.equilibrated_data_file.empty();
        throw std::runtime_error(std::string(failure.what()) + "; the run stopped there: " +
                                 kept_files(equilibrated_written, snapshot_at_) +
                                 "; no field, data or snapshot file was written at the end");
      }
      progress_.clear();
      if (logged_at_ != t_end_) log_.row(engine_);
    }

    void write_state()
    {
      SnapshotFile file;
      file.state = engine_.snapshot();
      file.has_grains = true;
      file.domain = scene_.engine.domain;
      file.diameter = scene_.engine.diameter;
      file.mass = scene_.engine.mass;
      if (fields_) file.fields = fields_->state();
      write_output(scene_, "output.snapshot", [&] { write_snapshot(o_.snapshot, file); });
    }

   private:
    double next_stop() const
    {
      double stop = t_end_;
      if (samples_.pending()) stop = std::min(stop, samples_.time());
      if (tracer_samples_.pending()) stop = std::min(stop, tracer_samples_.time());
      if (logs_.pending()) stop = std::min(stop, logs_.time());
      if (snapshots_.pending()) stop = std::min(stop, snapshots_.time());
      if (equilibrated_pending_ || window_start_pending_) stop = std::min(stop, t_eq_);
      return stop;
    }

    // In chunks of events, to see a signal soon; the engine's trajectory
    // does not depend on where it pauses. Returns the time reached.
    double advance(double t, double stop)
    {
      while (stop > t) {
        std::uint64_t budget = UINT64_MAX;
        if (scene_.run.max_events) {
          const std::uint64_t used = engine_.tallies().events - events_at_start_;
          budget = used < scene_.run.max_events ? scene_.run.max_events - used : 0;
        }
        const std::uint64_t chunk = std::min(budget, kEventsPerChunk);
        if (engine_.run_until(stop, chunk)) return stop;
        if (chunk == budget) {
          progress_.clear();
          if (!o_.snapshot.empty()) write_state();
          throw std::runtime_error(
              "run.max_events (" + std::to_string(scene_.run.max_events) +
              ") reached at t = " + format_number(engine_.time()) + " s" +
              (o_.snapshot.empty() ? "" : "; snapshot written to " + o_.snapshot));
        }
        if (signals_.received()) stop_on_signal();
      }
      return t;
    }

    void write_due(double t)
    {
      if (window_start_pending_ && t == t_eq_) {
        fields_->start_window(t, engine_.tallies());
        window_start_pending_ = false;
      }
      if (samples_.pending() && samples_.time() == t) {
        fields_->sample(engine_);
        samples_.advance();
      }
      if (tracer_samples_.pending() && tracer_samples_.time() == t) {
        write_output(scene_, "output.tracers", [&] { tracers_->sample(engine_); });
        tracer_samples_.advance();
      }
      if (logs_.pending() && logs_.time() == t) {
        if (t != logged_at_) {
          progress_.clear();
          engine_.check();
          log_.row(engine_);
          if (tracers_) write_output(scene_, "output.tracers", [&] { tracers_->flush(); });
        }
        logged_at_ = t;
        logs_.advance();
      }
      if (equilibrated_pending_ && t == t_eq_) {
        write_output(scene_, "output.equilibrated_data_file", [&] {
          write_data_file(o_.equilibrated_data_file, scene_.engine, engine_.state_now(), t);
        });
        equilibrated_pending_ = false;
      }
      if (snapshots_.pending() && snapshots_.time() == t) {
        if (t < t_end_) {    // the end's snapshot is the final one
          write_state();
          snapshot_at_ = t;
        }
        snapshots_.advance();
      }
    }

    // SIGTERM or SIGINT: a last row, the snapshot, the notes, and the error
    // that says where to continue from (issue 15, item 6).
    [[noreturn]] void stop_on_signal()
    {
      const int signal = signals_.received();
      progress_.clear();
      log_.row(engine_);
      const std::string at = "at t = " + format_number(engine_.time()) + " s";
      std::string next = "; output.snapshot is none: no snapshot was written";
      if (!o_.snapshot.empty()) {
        write_state();
        next = "; the snapshot " + at + " was written to " + o_.snapshot +
               ": continue with --restart " + o_.snapshot + " and another --output-dir";
      }
      log_.comment(std::string("stopped: ") + signal_name(signal) + " " + at + next);
      write_end_notes(log_, engine_);
      throw Interrupted(std::string("stopped by ") + signal_name(signal) + " " + at + next, signal);
    }

    const Scene &scene_;
    const OutputSettings &o_;
    Engine &engine_;
    std::optional<FieldSampler> &fields_;
    std::optional<TracerFile> &tracers_;
    RunLog &log_;
    const StopSignals signals_;
    const double t_start_, t_end_, t_eq_;
    Series samples_, tracer_samples_, logs_, snapshots_;
    bool equilibrated_pending_, window_start_pending_;
    double logged_at_;
    double snapshot_at_ = NAN;    // time of the last periodic snapshot written
    Progress progress_;
    const std::uint64_t events_at_start_;
  };

}    // namespace

void run_scene(const Scene &scene, const RunOptions &options, std::ostream &out, std::ostream &err)
{
  const OutputSettings &o = scene.output;
  // Everything is checked before anything is written: the outputs (without
  // making their directories yet), the initial state, the run's end.
  check_outputs(scene, options, false);
  SnapshotFile restart;
  const std::unique_ptr<Engine> engine = make_engine(scene, options, restart);
  check_end_time_against_state(scene, *engine);
  for (std::size_t id : o.tracer_ids)
    if (id >= engine->size())
      throw InputError(scene.key_message(
          "output.tracer_ids", "names grain " + std::to_string(id) + ", but the run has " +
                                   std::to_string(engine->size()) + " grains, numbered from 0"));
  std::optional<FieldSampler> fields;
  if (!o.fields.empty() && scene.run.averaging > 0.0) fields.emplace(scene);
  const std::vector<std::string> notes = restart_notes(scene, options, restart, *engine, fields);
  if (options.check_only) {
    RunLog summary("", &out);
    describe_scene(summary, scene, *engine);
    for (const auto &note : notes) summary.comment(note);
    summary.comment("check: the scene and its initial state are valid, and its outputs can be "
                    "written");
    return;
  }
  check_outputs(scene, options, true);

  RunLog log(o.log, options.echo ? &out : nullptr, [&](const std::string &what) {
    return scene.key_message("output.log", "could not be written: " + what);
  });
  describe_scene(log, scene, *engine);
  for (const auto &note : notes) log.comment(note);
  if (fields) log.comment(fields->describe());
  std::optional<TracerFile> tracers;
  if (!o.tracers.empty())
    write_output(scene, "output.tracers",
                 [&] { tracers.emplace(o.tracers, scene, engine->size(), nullptr); });
  ScheduledRun run(scene, options, *engine, fields, tracers, log, err);
  run.run();
  if (tracers) write_output(scene, "output.tracers", [&] { tracers->flush(); });

  // The snapshot first: with it the rest can be made again.
  if (!o.snapshot.empty()) run.write_state();
  if (!o.data_file.empty())
    write_output(scene, "output.data_file", [&] {
      write_data_file(o.data_file, scene.engine, engine->state_now(), scene.run.end_time());
    });
  std::string fallback;
  if (fields) {
    FieldSampler::Written written;
    write_output(scene, "output.fields", [&] { written = fields->write(*engine); });
    log.comment(written.note);
    fallback = written.fallback;
  }
  write_end_notes(log, *engine);
  // The run is complete and its averages kept, but not where the scene
  // says: a script must not take the run for a success.
  if (!fallback.empty())
    throw std::runtime_error(
        scene.key_message("output.fields", "could not be written: " + fallback));
}

}    // namespace annulus::edmd::app
