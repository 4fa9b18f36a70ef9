// A LAMMPS instance with the USER-ANNULUS plugin loaded, driven through the
// LAMMPS C library API, for the style tests.
#ifndef ANNULUS_TESTS_LAMMPS_SESSION_H
#define ANNULUS_TESTS_LAMMPS_SESSION_H

#include <string>
#include <vector>

namespace annulus_test {

class LammpsSession {
 public:
  // Opens LAMMPS with no screen or log output and loads the plugin built
  // with the tests: on all ranks of MPI_COMM_WORLD, or on this rank alone.
  enum class Ranks { World, ThisRankOnly };
  explicit LammpsSession(Ranks ranks = Ranks::World);
  ~LammpsSession();
  LammpsSession(const LammpsSession &) = delete;
  LammpsSession &operator=(const LammpsSession &) = delete;

  // Runs one or more input lines; throws std::runtime_error with LAMMPS's
  // error message when a command fails.
  void run(const std::string &lines);
  // Runs the lines and returns LAMMPS's error message, or "" when they pass.
  std::string error_of(const std::string &lines);

  // Element `index` (0-based) of a fix's global vector.
  double fix_vector(const std::string &fix_id, int index);
  // An equal-style variable or thermo keyword.
  double equal(const std::string &expression);

  // Per-atom data of all atoms, ordered by atom ID: count values per atom.
  std::vector<double> gather(const std::string &name, int count);
  int natoms();

  void *handle() const { return lmp_; }

 private:
  void *lmp_ = nullptr;
  int equal_counter_ = 0;
};

// The WARNING lines LAMMPS logs while a new session runs `lines`.
std::string warnings_of(const std::string &lines);

// Input lines of an SI-unit box with granular spheres ready for the fixes:
// atom style sphere, pair granular hooke with the grain restitution, gravity,
// nve/sphere. The box is empty, or read from a LAMMPS data file.
std::string granular_box(double half_width, double z_lo, double z_hi, double stiffness,
                         double grain_restitution, double timestep, bool gravity = true,
                         const std::string &data_file = "");

}    // namespace annulus_test

#endif
