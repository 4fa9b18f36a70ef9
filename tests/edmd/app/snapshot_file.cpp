#include "snapshot_file.h"

#include "annulus_output_file.h"
#include "scene.h"

#include <algorithm>
#include <cerrno>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

namespace annulus::edmd::app {

namespace {

  constexpr const char *kMagic1 = "annulus-edmd snapshot 1";
  constexpr const char *kMagic2 = "annulus-edmd snapshot 2";
  constexpr const char *kMagic3 = "annulus-edmd snapshot 3";
  constexpr const char *kMagic4 = "annulus-edmd snapshot 4";
  // No sane grid has more (the scene allows 10^7 bins of 13 values).
  constexpr std::uint64_t kMaxWindowValues = 1000000000;

  // The tallies in file order: the counts, then the energies. Formats 1 and
  // 2 hold the collisions and the dissipation of each kind and one total of
  // TC-elastic collisions (not read back: the impact statistics, TC counts
  // included, start at a restart from such a file); format 3 each kind's
  // whole ContactTally but its rough-contact counts, which format 4 adds
  // (with the grains' spins).
  template <class Tallies_, class Count, class Energy>
  void for_each_tally(int format, Tallies_ &t, Count count, Energy energy)
  {
    count(t.events);
    if (format < 3) {
      for (const ContactKind &k : kContactKinds) count((t.*k.tally).collisions);
      count(t.cell_crossings);
      std::uint64_t tc_total = 0;
      count(tc_total);
      energy(t.work_base);
      for (const ContactKind &k : kContactKinds) energy((t.*k.tally).dissipated);
      energy(t.grain_virial);
      return;
    }
    count(t.cell_crossings);
    for (const ContactKind &k : kContactKinds) {
      auto &c = t.*k.tally;
      for (auto *n : {&c.collisions, &c.impacts, &c.grazes, &c.tc_elastic}) count(*n);
    }
    energy(t.work_base);
    energy(t.grain_virial);
    for (const ContactKind &k : kContactKinds) {
      auto &c = t.*k.tally;
      for (auto *e : {&c.dissipated, &c.impact_energy, &c.rebound_energy, &c.restitution_excess})
        energy(*e);
    }
    if (format < 4) return;
    for (const ContactKind &k : kContactKinds) {
      auto &c = t.*k.tally;
      count(c.rough);
      count(c.sliding);
      energy(c.tangential_dissipated);
    }
  }

  // The words of one line, read in place (block lines hold ~10^4 values).
  class Fields {
   public:
    Fields(const std::string &path, int line, const std::string &text) :
        path_(path), line_(line), text_(text)
    {}
    int line() const { return line_; }
    [[noreturn]] void fail(const std::string &what) const
    {
      throw InputError(path_ + ":" + std::to_string(line_) + ": " + what);
    }
    std::string word()
    {
      const std::string w = peek();
      at_ = text_.find_first_not_of(" \t", at_);
      at_ = at_ == std::string::npos ? text_.size() : at_ + w.size();
      return w;
    }
    void expect(const std::string &expected)
    {
      const std::string w = word();
      if (w != expected) fail("expected '" + expected + "' (got '" + w + "')");
    }
    double real()
    {
      const std::string w = word();
      char *end = nullptr;
      const double x = std::strtod(w.c_str(), &end);
      if (w.empty() || *end != '\0') fail("expected a number (got '" + w + "')");
      return x;
    }
    // A number that must be finite; what names it in the message.
    double finite(const char *what)
    {
      const std::string w = peek();
      const double x = real();
      if (!std::isfinite(x)) fail(std::string(what) + " must be finite (got '" + w + "')");
      return x;
    }
    std::uint64_t count(std::uint64_t limit = UINT64_MAX)
    {
      const std::string w = word();
      char *end = nullptr;
      errno = 0;
      const unsigned long long x = std::strtoull(w.c_str(), &end, 10);
      if (w.empty() || *end != '\0' || w[0] == '-' || errno == ERANGE)
        fail("expected a count (got '" + w + "')");
      if (x > limit)
        fail("the count must be at most " + std::to_string(limit) + " (got '" + w + "')");
      return x;
    }
    std::string peek() const
    {
      const std::size_t start = text_.find_first_not_of(" \t", at_);
      if (start == std::string::npos) return "";
      const std::size_t stop = text_.find_first_of(" \t", start);
      return text_.substr(start, stop == std::string::npos ? std::string::npos : stop - start);
    }
    void end()
    {
      const std::string w = word();
      if (!w.empty()) fail("unexpected '" + w + "' at the end of the line");
    }
    std::string rest()
    {
      const std::size_t start = text_.find_first_not_of(" \t", at_);
      at_ = text_.size();
      return start == std::string::npos ? "" : text_.substr(start);
    }

   private:
    std::string path_;
    int line_;
    std::string text_;
    std::size_t at_ = 0;    // the next character to read
  };

  void print_values(std::FILE *f, const char *name, const std::vector<double> &values)
  {
    std::fputs(name, f);
    for (double v : values) {
      if (v == 0.0 && !std::signbit(v))
        std::fputs(" 0", f);    // most sums of a sparse grid
      else
        std::fprintf(f, " %a", v);
    }
    std::fputc('\n', f);
  }
  void print_tallies(std::FILE *f, const char *name, Tallies t)
  {
    std::fputs(name, f);
    for_each_tally(
        4, t, [&](std::uint64_t c) { std::fprintf(f, " %" PRIu64, c); },
        [&](double e) { std::fprintf(f, " %a", e); });
    std::fputs("\n", f);
  }
  void read_tallies(Fields &f, int format, Tallies &t)
  {
    for_each_tally(
        format, t, [&](std::uint64_t &c) { c = f.count(); },
        [&](double &e) { e = f.finite("an energy tally"); });
    f.end();
  }

}    // namespace

void write_snapshot(const std::string &path, const SnapshotFile &file)
{
  const Snapshot &s = file.state;
  OutputFile out(path);
  std::FILE *f = out.get();
  std::fprintf(f, "%s\ngrains %s %a %a\ntime %a\n", kMagic4,
               file.domain == Domain::PeriodicBox ? "box" : "annulus", file.diameter, file.mass,
               s.time);
  print_tallies(f, "tallies", s.tallies);
  std::fprintf(f, "max_overlap %a\nparticles %zu\n", s.max_overlap_seen, s.particles.size());
  for (const auto &p : s.particles)
    std::fprintf(f, "%a %a %a %a %a %a %a %a %" PRIu64 " %a %a %a\n", p.x, p.y, p.z, p.vx, p.vy,
                 p.vz, p.t_local, p.t_last_collision, p.collisions, p.wx, p.wy, p.wz);
  if (file.fields) {
    const FieldWindowState &w = *file.fields;
    std::fprintf(f, "fields %s\nwindow %lld %d %zu %zu %zu\n", w.signature.c_str(), w.samples,
                 w.samples_in_block, w.current_block.size(), w.blocks.size(),
                 w.sector_counts.size());
    print_tallies(f, "window_tallies", w.start_tallies);
    print_values(f, "current", w.current_block);
    for (const auto &block : w.blocks) print_values(f, "block", block);
    if (!w.sector_counts.empty()) print_values(f, "sectors", w.sector_counts);
  }
  std::fprintf(f, "end\n");
  out.commit();
}

namespace {

  // The snapshot's lines in order, each as Fields, with the line number.
  class SnapshotLines {
   public:
    explicit SnapshotLines(const std::string &path) : path_(path), in_(path)
    {
      if (!in_) throw InputError(path + ": cannot open the snapshot file");
    }
    const std::string &path() const { return path_; }
    const std::string &text() const { return text_; }
    int number() const { return number_; }
    // False at the end of the file.
    bool read()
    {
      if (!std::getline(in_, text_)) return false;
      ++number_;
      return true;
    }
    Fields next()
    {
      if (!read())
        throw InputError(path_ + ":" + std::to_string(number_ + 1) + ": the snapshot is truncated");
      return Fields(path_, number_, text_);
    }
    // Nothing but an empty line may follow what was read last.
    void expect_end(const char *after)
    {
      if (read() && !text_.empty())
        throw InputError(path_ + ":" + std::to_string(number_) + ": unexpected text after " +
                         after);
    }

   private:
    std::string path_;
    std::ifstream in_;
    std::string text_;
    int number_ = 0;
  };

  // Line 2 of formats 2 and 3: the grains the snapshot belongs to.
  void read_grains_line(SnapshotLines &lines, SnapshotFile &file)
  {
    Fields f = lines.next();
    f.expect("grains");
    const std::string domain = f.word();
    if (domain != "annulus" && domain != "box")
      f.fail("the domain must be annulus or box (got '" + domain + "')");
    file.domain = domain == "box" ? Domain::PeriodicBox : Domain::Annulus;
    file.diameter = f.finite("the diameter");
    file.mass = f.finite("the mass");
    if (!(file.diameter > 0.0 && file.mass > 0.0))
      f.fail("the diameter and the mass must be > 0 (got '" + lines.text() + "')");
    f.end();
    file.has_grains = true;
  }

  // The time, tallies and largest-overlap lines.
  void read_engine_lines(SnapshotLines &lines, int format, Snapshot &s)
  {
    Fields time = lines.next();
    time.expect("time");
    s.time = time.finite("the time");
    time.end();
    Fields tallies = lines.next();
    tallies.expect("tallies");
    read_tallies(tallies, format, s.tallies);
    Fields overlap = lines.next();
    overlap.expect("max_overlap");
    s.max_overlap_seen = overlap.finite("the largest overlap");
    if (s.max_overlap_seen < 0.0)
      overlap.fail("the largest overlap must be >= 0 (got '" + lines.text().substr(12) + "')");
    overlap.end();
  }

  void read_particles(SnapshotLines &lines, int format, Snapshot &s)
  {
    Fields header = lines.next();
    header.expect("particles");
    // Reserved with a cap: a corrupt count must not allocate gigabytes
    // before the file runs out.
    const std::uint64_t n = header.count(kMaxSnapshotParticles);
    header.end();
    s.particles.reserve(static_cast<std::size_t>(std::min<std::uint64_t>(n, 1u << 20)));
    for (std::uint64_t i = 0; i < n; i++) {
      Fields f = lines.next();
      ParticleState p{};
      for (double *x : {&p.x, &p.y, &p.z, &p.vx, &p.vy, &p.vz, &p.t_local})
        *x = f.finite("a position, velocity or local clock");
      const std::string last = f.peek();
      p.t_last_collision = f.real();
      p.collisions = f.count();
      if (format >= 4)
        for (double *w : {&p.wx, &p.wy, &p.wz}) *w = f.finite("a spin");
      f.end();
      const std::string particle = "particle " + std::to_string(i) + ": ";
      if (p.t_local > s.time)
        f.fail(particle + "its local clock " + format_number(p.t_local) +
               " s is after the snapshot time " + format_number(s.time) + " s");
      // -inf: it has not collided yet.
      if (std::isnan(p.t_last_collision) || p.t_last_collision == INFINITY ||
          p.t_last_collision > s.time)
        f.fail(particle + "its last collision, at " + format_number(p.t_last_collision) +
               " s, is after the snapshot time " + format_number(s.time) + " s (got '" + last +
               "')");
      s.particles.push_back(p);
    }
  }

  // The averaging window after its 'fields SIGNATURE' line; snapshot_tallies
  // are where the window's tallies start in formats without their own.
  FieldWindowState read_field_window(SnapshotLines &lines, int format, std::string signature,
                                     const Tallies &snapshot_tallies)
  {
    FieldWindowState w;
    w.signature = std::move(signature);
    Fields window = lines.next();
    window.expect("window");
    w.samples = static_cast<long long>(window.count(INT64_MAX));
    w.samples_in_block = static_cast<int>(window.count(INT32_MAX));
    const std::uint64_t values = window.count(kMaxWindowValues);
    const std::uint64_t blocks = window.count(kMaxWindowValues);
    const std::uint64_t sectors = window.count(100000);
    window.end();
    if (values * (blocks + 1) > kMaxWindowValues)
      window.fail("the window's blocks hold more than " + std::to_string(kMaxWindowValues) +
                  " values (got '" + lines.text() + "')");
    auto read_values = [&](const char *name, std::uint64_t count) {
      Fields v = lines.next();
      v.expect(name);
      std::vector<double> out(static_cast<std::size_t>(count));
      for (double &x : out) x = v.finite("a sum of the fields");
      v.end();
      return out;
    };
    if (format >= 3) {
      Fields t = lines.next();
      t.expect("window_tallies");
      read_tallies(t, format, w.start_tallies);
    } else {
      w.start_tallies = snapshot_tallies;    // the impact statistics start here
    }
    w.current_block = read_values("current", values);
    for (std::uint64_t b = 0; b < blocks; b++) w.blocks.push_back(read_values("block", values));
    if (sectors) w.sector_counts = read_values("sectors", sectors);
    return w;
  }

}    // namespace

SnapshotFile read_snapshot_file(const std::string &path)
{
  SnapshotLines lines(path);
  const bool empty = !lines.read();
  const std::string &magic = lines.text();
  const int format = magic == kMagic1   ? 1
                     : magic == kMagic2 ? 2
                     : magic == kMagic3 ? 3
                     : magic == kMagic4 ? 4
                                        : 0;
  if (empty || format == 0)
    throw InputError(path + ":1: not an annulus-edmd snapshot of format 1 to 4 (got '" +
                     (empty ? std::string() : magic) + "')");
  SnapshotFile file;
  Snapshot &s = file.state;
  if (format >= 2) read_grains_line(lines, file);
  read_engine_lines(lines, format, s);
  read_particles(lines, format, s);
  if (format == 1) {
    lines.expect_end("the last particle");
    return file;
  }
  Fields f = lines.next();
  const std::string key = f.word();
  if (key == "fields") {
    file.fields = read_field_window(lines, format, f.rest(), s.tallies);
    f = lines.next();
    f.expect("end");
  } else if (key != "end") {
    f.fail("expected 'fields' or 'end' (got '" + key + "')");
  }
  f.end();
  lines.expect_end("the end line");
  return file;
}

Snapshot read_snapshot(const std::string &path)
{
  return read_snapshot_file(path).state;
}

}    // namespace annulus::edmd::app
