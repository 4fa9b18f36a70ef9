#include "data_file.h"

#include "annulus_output_file.h"
#include "scene.h"
#include "snapshot_file.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace annulus::edmd::app {

namespace {

  constexpr double kLidMarginSigma = 50.0;    // headroom above the bed in the box

  std::vector<std::string> split(const std::string &line)
  {
    std::istringstream words(line);
    std::vector<std::string> out;
    for (std::string w; words >> w;) out.push_back(w);
    return out;
  }

  class LineReader {
   public:
    explicit LineReader(const std::string &path) : path_(path), in_(path)
    {
      if (!in_) throw InputError(path + ": cannot open the data file");
    }
    // The next line without its comment, or false at the end; blank lines
    // are returned too (sections are separated by them).
    bool next(std::string &line, std::string &comment)
    {
      if (!std::getline(in_, line)) return false;
      line_number_++;
      const auto hash = line.find('#');
      comment = hash == std::string::npos ? "" : line.substr(hash + 1);
      if (hash != std::string::npos) line.erase(hash);
      return true;
    }
    [[noreturn]] void fail(const std::string &what, const std::string &got) const
    {
      throw InputError(path_ + ":" + std::to_string(line_number_) + ": " + what + " (got '" + got +
                       "')");
    }
    double number(const std::string &word) const
    {
      char *end = nullptr;
      const double x = std::strtod(word.c_str(), &end);
      if (word.empty() || *end != '\0' || !std::isfinite(x)) fail("not a finite number", word);
      return x;
    }
    long long whole(const std::string &word) const
    {
      char *end = nullptr;
      const long long x = std::strtoll(word.c_str(), &end, 10);
      if (word.empty() || *end != '\0') fail("not a whole number", word);
      return x;
    }

   private:
    std::string path_;
    std::ifstream in_;
    int line_number_ = 0;
  };

}    // namespace

void write_data_file(const std::string &path, const EngineConfig &config,
                     const std::vector<ParticleState> &particles, double time)
{
  const double sigma = config.diameter;
  const double density = config.mass / (M_PI * sigma * sigma * sigma / 6.0);
  double lo[3], hi[3];
  if (config.domain == Domain::Annulus) {
    double top = config.base_top();
    for (const auto &p : particles) top = std::max(top, p.z);
    if (std::isfinite(config.lid_height)) top = std::max(top, config.lid_height);
    lo[0] = lo[1] = -(config.geometry.outer_radius() + sigma);
    hi[0] = hi[1] = config.geometry.outer_radius() + sigma;
    lo[2] = config.base_bottom() - sigma;
    hi[2] = top + kLidMarginSigma * sigma;
  } else {
    for (int k = 0; k < 3; k++) {
      lo[k] = 0.0;
      hi[k] = config.box[k];
    }
  }
  OutputFile out(path);
  std::FILE *f = out.get();
  std::fprintf(
      f, "LAMMPS data file (atom_style sphere, SI units) by annulus-edmd at time %.17g\n\n", time);
  std::fprintf(f, "%zu atoms\n1 atom types\n\n", particles.size());
  const char *axes[3] = {"x", "y", "z"};
  for (int k = 0; k < 3; k++)
    std::fprintf(f, "%.17g %.17g %slo %shi\n", lo[k], hi[k], axes[k], axes[k]);
  std::fprintf(f, "\nAtoms # sphere\n\n");
  for (size_t i = 0; i < particles.size(); i++) {
    const auto &p = particles[i];
    double x[3] = {p.x, p.y, p.z};
    // LAMMPS wants periodic coordinates inside [lo, hi).
    if (config.domain == Domain::PeriodicBox)
      for (int k = 0; k < 3; k++) x[k] -= config.box[k] * std::floor(x[k] / config.box[k]);
    std::fprintf(f, "%zu 1 %.17g %.17g %.17g %.17g %.17g\n", i + 1, sigma, density, x[0], x[1],
                 x[2]);
  }
  std::fprintf(f, "\nVelocities\n\n");
  for (size_t i = 0; i < particles.size(); i++)
    std::fprintf(f, "%zu %.17g %.17g %.17g %.17g %.17g %.17g\n", i + 1, particles[i].vx,
                 particles[i].vy, particles[i].vz, particles[i].wx, particles[i].wy,
                 particles[i].wz);
  out.commit();
}

DataFileGrains read_data_file(const std::string &path)
{
  LineReader in(path);
  std::string line, comment;
  in.next(line, comment);    // the title line
  long long atoms = -1;
  DataFileGrains out;
  bool box[3] = {false, false, false};
  std::map<long long, size_t> index_of_id;
  std::vector<long long> ids;
  std::string section;    // empty in the header; without Velocities the grains start at rest
  const char *axes[3] = {"x", "y", "z"};
  while (in.next(line, comment)) {
    const auto words = split(line);
    if (words.empty()) continue;
    if (words[0] == "Atoms" || words[0] == "Velocities") {
      if (words.size() != 1) in.fail("unexpected words after the section name", line);
      section = words[0];
      if (atoms < 0) in.fail("a section before the 'N atoms' header line", line);
      if (section == "Atoms") {
        const auto style = split(comment);
        if (!style.empty() && style[0] != "sphere")
          in.fail("the Atoms section must be atom_style sphere", comment);
        if (!ids.empty()) in.fail("a second Atoms section", line);
      } else {
        if (ids.empty()) in.fail("Velocities before Atoms", line);
      }
      continue;
    }
    if (section.empty()) {    // header
      if (words.size() == 2 && words[1] == "atoms") {
        atoms = in.whole(words[0]);
        // The engine's limit (grains.count), before a vector of that size is made.
        if (atoms < 1 || static_cast<unsigned long long>(atoms) > kMaxSnapshotParticles)
          in.fail("the number of atoms must be from 1 to " + std::to_string(kMaxSnapshotParticles),
                  words[0]);
      } else if (words.size() == 3 && words[1] == "atom" && words[2] == "types") {
        in.whole(words[0]);
      } else if (words.size() == 4 && words[2].size() == 3 && words[2].substr(1) == "lo" &&
                 words[3].size() == 3 && words[3].substr(1) == "hi" && words[2][0] == words[3][0] &&
                 words[2][0] >= 'x' && words[2][0] <= 'z') {
        const int k = words[2][0] - 'x';
        out.box_lo[k] = in.number(words[0]);
        out.box_hi[k] = in.number(words[1]);
        if (out.box_hi[k] <= out.box_lo[k]) in.fail("box hi must exceed lo", line);
        box[k] = true;
      } else {
        in.fail("unsupported header line (only atoms, atom types and the box bounds)", line);
      }
    } else if (section == "Atoms") {
      if (words.size() != 7 && words.size() != 10)
        in.fail("an atom_style sphere line is 'id type diameter density x y z [ix iy iz]'", line);
      const long long id = in.whole(words[0]);
      if (id < 1 || index_of_id.count(id)) in.fail("atom IDs must be >= 1 and unique", words[0]);
      in.whole(words[1]);
      index_of_id[id] = ids.size();
      ids.push_back(id);
      ParticleState p{};
      p.x = in.number(words[4]);
      p.y = in.number(words[5]);
      p.z = in.number(words[6]);
      out.particles.push_back(p);
      out.diameters.push_back(in.number(words[2]));
      out.densities.push_back(in.number(words[3]));
      if (out.diameters.back() <= 0.0 || out.densities.back() <= 0.0)
        in.fail("diameter and density must be > 0", line);
    } else {
      if (words.size() != 4 && words.size() != 7)
        in.fail("a Velocities line is 'id vx vy vz [wx wy wz]'", line);
      const auto it = index_of_id.find(in.whole(words[0]));
      if (it == index_of_id.end()) in.fail("a velocity for an unknown atom ID", words[0]);
      auto &p = out.particles[it->second];
      p.vx = in.number(words[1]);
      p.vy = in.number(words[2]);
      p.vz = in.number(words[3]);
      if (words.size() == 7) {
        p.wx = in.number(words[4]);
        p.wy = in.number(words[5]);
        p.wz = in.number(words[6]);
      }
    }
  }
  if (atoms < 0) throw InputError(path + ": no 'N atoms' header line");
  for (int k = 0; k < 3; k++)
    if (!box[k]) throw InputError(path + ": no '" + axes[k] + "lo " + axes[k] + "hi' header line");
  if (static_cast<long long>(ids.size()) != atoms)
    throw InputError(path + ": the header announces " + std::to_string(atoms) +
                     " atoms, the Atoms section has " + std::to_string(ids.size()));
  // In order of atom ID.
  std::vector<size_t> order(ids.size());
  for (size_t i = 0; i < order.size(); i++) order[i] = i;
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return ids[a] < ids[b]; });
  DataFileGrains sorted = out;
  for (size_t i = 0; i < order.size(); i++) {
    sorted.particles[i] = out.particles[order[i]];
    sorted.diameters[i] = out.diameters[order[i]];
    sorted.densities[i] = out.densities[order[i]];
  }
  return sorted;
}

}    // namespace annulus::edmd::app
