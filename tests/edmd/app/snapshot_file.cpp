#include "snapshot_file.h"

#include "scene.h"

#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace annulus::edmd::app {

namespace {

  constexpr const char *kMagic = "annulus-edmd snapshot 1";

  // The tallies in file order: the counts, then the energies.
  template <class Tallies_, class Count, class Energy>
  void for_each_tally(Tallies_ &t, Count count, Energy energy)
  {
    for (auto *c : {&t.events, &t.grain_collisions, &t.base_collisions, &t.inner_collisions,
                    &t.outer_collisions, &t.lid_collisions, &t.cell_crossings, &t.tc_elastic})
      count(*c);
    for (auto *e : {&t.work_base, &t.dissipated_grain, &t.dissipated_base, &t.dissipated_inner,
                    &t.dissipated_outer, &t.dissipated_lid, &t.grain_virial})
      energy(*e);
  }

  class Fields {
   public:
    Fields(const std::string &path, int line, const std::string &text) :
        path_(path), line_(line), words_(text)
    {}
    [[noreturn]] void fail(const std::string &what) const
    {
      throw InputError(path_ + ":" + std::to_string(line_) + ": " + what);
    }
    void expect(const std::string &word)
    {
      std::string w;
      if (!(words_ >> w) || w != word) fail("expected '" + word + "' (got '" + w + "')");
    }
    double real()
    {
      std::string w;
      words_ >> w;
      char *end = nullptr;
      const double x = std::strtod(w.c_str(), &end);
      if (w.empty() || *end != '\0') fail("expected a number (got '" + w + "')");
      return x;
    }
    std::uint64_t count()
    {
      std::string w;
      words_ >> w;
      char *end = nullptr;
      const unsigned long long x = std::strtoull(w.c_str(), &end, 10);
      if (w.empty() || *end != '\0' || w[0] == '-') fail("expected a count (got '" + w + "')");
      return x;
    }
    void end()
    {
      std::string w;
      if (words_ >> w) fail("unexpected '" + w + "' at the end of the line");
    }

   private:
    std::string path_;
    int line_;
    std::istringstream words_;
  };

}    // namespace

void write_snapshot(const std::string &path, const Snapshot &s)
{
  const std::string part = path + ".part";
  std::FILE *f = std::fopen(part.c_str(), "w");
  if (!f) throw std::runtime_error(path + ": cannot write the snapshot");
  std::fprintf(f, "%s\ntime %a\ntallies", kMagic, s.time);
  Tallies t = s.tallies;
  for_each_tally(
      t, [&](std::uint64_t c) { std::fprintf(f, " %" PRIu64, c); },
      [&](double e) { std::fprintf(f, " %a", e); });
  std::fprintf(f, "\nmax_overlap %a\nparticles %zu\n", s.max_overlap_seen, s.particles.size());
  for (const auto &p : s.particles)
    std::fprintf(f, "%a %a %a %a %a %a %a %a %" PRIu64 "\n", p.x, p.y, p.z, p.vx, p.vy, p.vz,
                 p.t_local, p.t_last_collision, p.collisions);
  const bool ok = std::fflush(f) == 0 && !std::ferror(f);
  if (std::fclose(f) != 0 || !ok || std::rename(part.c_str(), path.c_str()) != 0)
    throw std::runtime_error(path + ": cannot write the snapshot");
}

Snapshot read_snapshot(const std::string &path)
{
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open the snapshot file");
  int line_number = 0;
  std::string text;
  auto next = [&]() {
    if (!std::getline(in, text))
      throw InputError(path + ":" + std::to_string(line_number + 1) +
                       ": the snapshot is truncated");
    return Fields(path, ++line_number, text);
  };
  if (!std::getline(in, text) || text != kMagic)
    throw InputError(path + ":1: not an annulus-edmd snapshot of format 1 (got '" + text + "')");
  line_number = 1;
  Snapshot s;
  {
    Fields f = next();
    f.expect("time");
    s.time = f.real();
    f.end();
  }
  {
    Fields f = next();
    f.expect("tallies");
    for_each_tally(
        s.tallies, [&](std::uint64_t &c) { c = f.count(); }, [&](double &e) { e = f.real(); });
    f.end();
  }
  {
    Fields f = next();
    f.expect("max_overlap");
    s.max_overlap_seen = f.real();
    f.end();
  }
  Fields header = next();
  header.expect("particles");
  s.particles.resize(header.count());
  header.end();
  for (auto &p : s.particles) {
    Fields f = next();
    for (double *x : {&p.x, &p.y, &p.z, &p.vx, &p.vy, &p.vz, &p.t_local, &p.t_last_collision})
      *x = f.real();
    p.collisions = f.count();
    f.end();
  }
  if (std::getline(in, text) && !text.empty())
    throw InputError(path + ":" + std::to_string(line_number + 1) +
                     ": unexpected text after the last particle");
  return s;
}

}    // namespace annulus::edmd::app
