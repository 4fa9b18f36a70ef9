#include "tracer_file.h"

#include "annulus_output_file.h"
#include "scene.h"

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <utility>

namespace annulus::edmd::app {

TracerFile::TracerFile(const std::string &path, const Scene &scene, std::size_t grains,
                       std::function<std::string(const std::string &)> describe) :
    path_(path),
    describe_(std::move(describe)), ids_(scene.output.tracer_ids)
{
  // An open file named through /proc (/dev/stdout) is appended to, as the
  // log does, so that other outputs sent there stay.
  file_ = std::fopen(path.c_str(), annulus::is_special_file(path) ? "a" : "w");
  if (!file_) fail(errno);
  const EngineConfig &c = scene.engine;
  const bool annulus = c.domain == Domain::Annulus;
  std::fprintf(file_, "# annulus tracer trajectory 1\n# source: annulus-edmd, scene %s\n",
               scene.path.c_str());
  std::fprintf(file_, "# units: time s, length m\n");
  if (annulus)
    std::fprintf(file_,
                 "# frame: lab Cartesian; annulus axis x0 %.17g y0 %.17g; base mean height "
                 "%.17g; R_i %.17g R_o %.17g\n",
                 c.geometry.x0(), c.geometry.y0(), c.drive.mean_height(), c.geometry.inner_radius(),
                 c.geometry.outer_radius());
  else
    std::fprintf(file_, "# frame: periodic box %.17g %.17g %.17g from the origin\n", c.box[0],
                 c.box[1], c.box[2]);
  std::fprintf(file_, "# grains: count %zu diameter %.17g\n# tracers: %zu interval %.17g\n", grains,
               c.diameter, ids_.size(), scene.output.tracer_interval);
  std::fprintf(file_, "# columns: time id x y z\n");
  flush();
}

TracerFile::~TracerFile()
{
  if (file_) std::fclose(file_);
}

void TracerFile::sample(const Engine &engine)
{
  const double t = engine.time();
  for (std::size_t id : ids_) {
    const ParticleState p = engine.state_of(id);
    if (std::fprintf(file_, "%.17g %zu %.17g %.17g %.17g\n", t, id, p.x, p.y, p.z) < 0) fail(errno);
  }
}

void TracerFile::flush()
{
  if (std::fflush(file_) != 0) fail(errno);
}

void TracerFile::fail(int error)
{
  if (file_) std::fclose(file_);
  file_ = nullptr;
  const std::string what = "cannot write " + path_ + ": " + std::strerror(error);
  throw std::runtime_error(describe_ ? describe_(what) : what);
}

}    // namespace annulus::edmd::app
