#include "program.h"

#include "annulus_output_file.h"
#include "lammps_input.h"
#include "run.h"
#include "scene.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <new>
#include <string>
#include <vector>

namespace annulus::edmd::app {

namespace {

  // The values of the command line, as the parse fills them.
  struct CommandLine {
    std::string scene_path, seed, output_dir;
    std::vector<std::string> assignments;
    RunOptions options;
    bool quiet = false;
    std::string lammps_input, law = "hooke";
    SoftSphereModel soft;
  };

  void add_options(CLI::App &app, CommandLine &cl)
  {
    app.add_option("scene", cl.scene_path, "scene file (YAML, docs/annulus_edmd.rst)")->required();
    app.add_option("-s,--set", cl.assignments,
                   "override a scene key, KEY=VALUE with a dotted KEY and a YAML VALUE, "
                   "e.g. --set restitution.outer=0.6 --set 'domain.inner_radius={sigma: 3.5}'")
        ->type_name("KEY=VALUE")
        ->allow_extra_args(false);    // one KEY=VALUE per --set: a scene after it stays the scene
    app.add_option("--seed", cl.seed, "random seed (same as --set seed=N)")->type_name("N");
    app.add_option("-o,--output-dir", cl.output_dir,
                   "directory of the output files (same as --set output.directory=DIR)")
        ->type_name("DIR");
    app.add_option("--restart", cl.options.restart,
                   "continue from a snapshot file written by an earlier run of the scene")
        ->type_name("SNAPSHOT");
    app.add_flag("-q,--quiet", cl.quiet, "no log lines on stdout and no progress line");
    app.add_flag("--check", cl.options.check_only,
                 "check the scene and build its initial state, then stop without running");
    app.add_option("--lammps-input", cl.lammps_input,
                   "write the soft-sphere LAMMPS input of the scene to FILE and stop: it starts "
                   "from the scene's equilibrated data file at the end of equilibration and "
                   "writes its fields to fields.txt beside FILE")
        ->type_name("FILE");
    app.add_option("--law", cl.law, "contact law of the LAMMPS input: hooke or hertz")
        ->check(CLI::IsMember({"hooke", "hertz"}));
    app.add_option("--contact-time", cl.soft.contact_time,
                   "grain-grain contact time of the LAMMPS input (s)")
        ->check(CLI::PositiveNumber);
    app.add_option("--steps-per-contact", cl.soft.steps_per_contact,
                   "timesteps per contact of the LAMMPS input")
        ->check(CLI::PositiveNumber);
    app.add_option("--impact-speed", cl.soft.impact_speed,
                   "hertz: impact speed at which the contact time holds (m/s)")
        ->check(CLI::PositiveNumber);
  }

  std::vector<Override> overrides_of(const CLI::App &app, const CommandLine &cl)
  {
    std::vector<Override> overrides;
    for (const auto &a : cl.assignments) overrides.push_back(parse_override(a));
    // The dedicated options win over --set.
    if (app.count("--seed")) overrides.push_back({"seed", cl.seed, "--seed " + cl.seed});
    if (app.count("--output-dir"))
      overrides.push_back({"output.directory", cl.output_dir, "--output-dir " + cl.output_dir});
    return overrides;
  }

  // --lammps-input: the soft-sphere LAMMPS input of the scene instead of a run.
  void write_lammps_input(const Scene &scene, const CommandLine &cl)
  {
    const std::string &lammps_input = cl.lammps_input;
    if (scene.output.equilibrated_data_file.empty())
      throw InputError(scene.path +
                       ": --lammps-input needs output.equilibrated_data_file, the state the "
                       "LAMMPS run starts from");
    SoftSphereModel soft = cl.soft;
    soft.law = cl.law == "hertz" ? NormalLaw::Hertz : NormalLaw::Hooke;
    const std::filesystem::path input(lammps_input);
    const std::string fields = (input.parent_path() / "fields.txt").string();
    const std::string text = soft_sphere_input(
        scene, soft, std::filesystem::absolute(scene.output.equilibrated_data_file).string(),
        scene.run.equilibration, fields);
    // Written whole, like every output, and never over an input.
    const std::string option = "--lammps-input " + lammps_input;
    for (const std::string &input : {scene.path, scene.output.equilibrated_data_file})
      if (same_file(lammps_input, input))
        throw InputError(option + ": names the input " + input + " (got '" + lammps_input + "')");
    const std::string problem = output_problem(lammps_input);
    if (!problem.empty())
      throw InputError(option + ": cannot be written: " + problem + " (got '" + lammps_input +
                       "')");
    OutputFile file(lammps_input);
    std::fputs(text.c_str(), file.get());
    file.commit();
  }

  // Does what the parsed command line asks; the exit status.
  int dispatch(const CLI::App &app, const CommandLine &cl, std::ostream &out, std::ostream &err,
               bool terminal)
  {
    try {
      const Scene scene = load_scene(cl.scene_path, overrides_of(app, cl));
      if (!cl.lammps_input.empty()) {
        write_lammps_input(scene, cl);
        return 0;
      }
      RunOptions options = cl.options;
      options.echo = !cl.quiet;
      options.progress = !cl.quiet && terminal;
      run_scene(scene, options, out, err);
      return 0;
    } catch (const Interrupted &e) {
      // The shell's status of a run ended by that signal.
      err << "annulus-edmd: error: " << e.what() << '\n';
      return 128 + e.signal();
    } catch (const std::bad_alloc &) {
      // The scene's sizes are checked against the memory first: this is a
      // backstop.
      err << "annulus-edmd: error: out of memory (std::bad_alloc): the run needs more memory "
             "than the machine gives it\n";
    } catch (const std::exception &e) {
      err << "annulus-edmd: error: " << e.what() << '\n';
    } catch (...) {
      err << "annulus-edmd: error: unknown exception\n";
    }
    return 1;
  }

}    // namespace

int run_program(int argc, const char *const argv[], std::ostream &out, std::ostream &err,
                bool terminal)
{
  CLI::App app{"annulus-edmd: event-driven hard spheres in a vibrated annulus (reference engine)",
               "annulus-edmd"};
  CommandLine cl;
  add_options(app, cl);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp &) {
    out << app.help();
    return 0;
  } catch (const CLI::ParseError &e) {
    err << "annulus-edmd: error: " << e.what() << " (see annulus-edmd --help)\n";
    return 2;
  }
  return dispatch(app, cl, out, err, terminal);
}

}    // namespace annulus::edmd::app
