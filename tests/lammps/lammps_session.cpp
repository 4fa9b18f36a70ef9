#include "lammps_session.h"

#include <mpi.h>

#define LAMMPS_LIB_MPI
#include "library.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <unistd.h>

namespace annulus_test {

namespace {
  std::string last_error(void *lmp)
  {
    char buffer[2048];
    if (lammps_get_last_error_message(lmp, buffer, sizeof(buffer)) == 0) return "";
    return buffer;
  }
}    // namespace

LammpsSession::LammpsSession(Ranks ranks)
{
  // ANNULUS_TEST_SCREEN=1 shows LAMMPS's screen output, for debugging.
  const bool screen = std::getenv("ANNULUS_TEST_SCREEN") != nullptr;
  const char *args[] = {"annulus-test", "-log",    "none",    "-echo",
                        "none",         "-nocite", "-screen", "none"};
  const int nargs = sizeof(args) / sizeof(args[0]) - (screen ? 2 : 0);
  if (ranks == Ranks::World)
    lmp_ = lammps_open_no_mpi(nargs, const_cast<char **>(args), nullptr);
  else
    lmp_ = lammps_open(nargs, const_cast<char **>(args), MPI_COMM_SELF, nullptr);
  if (!lmp_) throw std::runtime_error("cannot open LAMMPS");
  run(std::string("plugin load ") + ANNULUS_PLUGIN_FILE);
}

LammpsSession::~LammpsSession()
{
  if (lmp_) lammps_close(lmp_);
}

void LammpsSession::run(const std::string &lines)
{
  const std::string message = error_of(lines);
  if (!message.empty()) throw std::runtime_error(message);
}

std::string LammpsSession::error_of(const std::string &lines)
{
  lammps_commands_string(lmp_, lines.c_str());
  if (!lammps_has_error(lmp_)) return "";
  const std::string message = last_error(lmp_);
  return message.empty() ? "unknown LAMMPS error" : message;
}

double LammpsSession::fix_vector(const std::string &fix_id, int index)
{
  auto *value = static_cast<double *>(
      lammps_extract_fix(lmp_, fix_id.c_str(), LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR, index, 0));
  if (!value)
    throw std::runtime_error("no vector element " + std::to_string(index) + " of fix " + fix_id);
  const double result = *value;
  lammps_free(value);
  return result;
}

double LammpsSession::equal(const std::string &expression)
{
  const std::string name = "annulus_test_equal_" + std::to_string(equal_counter_++);
  run("variable " + name + " equal " + expression);
  auto *value = static_cast<double *>(lammps_extract_variable(lmp_, name.c_str(), nullptr));
  if (!value) throw std::runtime_error("cannot evaluate " + expression + ": " + last_error(lmp_));
  const double result = *value;
  lammps_free(value);
  run("variable " + name + " delete");
  return result;
}

std::vector<double> LammpsSession::gather(const std::string &name, int count)
{
  std::vector<double> data(static_cast<size_t>(natoms()) * count);
  lammps_gather_atoms(lmp_, name.c_str(), 1, count, data.data());
  return data;
}

int LammpsSession::natoms()
{
  return static_cast<int>(lammps_get_natoms(lmp_));
}

std::string granular_box(double half_width, double z_lo, double z_hi, double stiffness,
                         double grain_restitution, double timestep, bool gravity,
                         const std::string &data_file)
{
  char buffer[2048];
  std::string lines = "units si\n"
                      "atom_style sphere\n"
                      "atom_modify map array\n"
                      "boundary f f f\n"
                      "comm_modify vel yes\n";
  if (data_file.empty()) {
    std::snprintf(buffer, sizeof(buffer),
                  "region box block %.17g %.17g %.17g %.17g %.17g %.17g\n"
                  "create_box 1 box\n",
                  -half_width, half_width, -half_width, half_width, z_lo, z_hi);
    lines += buffer;
  } else {
    lines += "read_data " + data_file + "\n";
  }
  std::snprintf(buffer, sizeof(buffer),
                "pair_style granular\n"
                "pair_coeff * * hooke %.17g %.17g damping coeff_restitution tangential "
                "linear_nohistory 0 0\n"
                "neighbor 0.001 bin\n"
                "timestep %.17g\n"
                "fix integrate all nve/sphere\n",
                stiffness, grain_restitution, timestep);
  lines += buffer;
  if (gravity) lines += "fix gravity all gravity 9.81 vector 0 0 -1\n";
  return lines;
}

std::string warnings_of(const std::string &lines)
{
  const std::string log = (std::filesystem::temp_directory_path() /
                           ("annulus-warnings-" + std::to_string(getpid()) + ".log"))
                              .string();
  {
    LammpsSession lmp;
    lmp.run("log " + log);
    lmp.run(lines);
    lmp.run("log none");
  }
  std::ifstream in(log);
  std::string line, warnings;
  while (std::getline(in, line))
    if (line.find("WARNING") != std::string::npos) warnings += line + "\n";
  std::filesystem::remove(log);
  return warnings;
}

}    // namespace annulus_test
