/* -*- c++ -*- ----------------------------------------------------------
   USER-ANNULUS: fix annulus/ave, time averages of the fields of a compute
   annulus/bin with block-averaging errors, the stream function and the roll
   classification, written to text files and given as a global vector.
   Implemented in fix_annulus_ave.cpp (keywords, sampling, the vector) and
   fix_annulus_ave_files.cpp (the field files and their fallbacks).
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(annulus/ave,FixAnnulusAve);
// clang-format on
#else

#ifndef LMP_FIX_ANNULUS_AVE_H
#define LMP_FIX_ANNULUS_AVE_H

#include "fix.h"

#include "annulus_field_file.h"

#include <memory>
#include <string>
#include <vector>

namespace LAMMPS_NS {

class FixAnnulusAve : public Fix {
 public:
  FixAnnulusAve(class LAMMPS *, int, char **);
  int setmask() override;
  void init() override;
  void end_of_step() override;
  void post_run() override;
  double compute_vector(int) override;

 private:
  std::string compute_id, path;
  std::string base_id;    // keyword base: the fix annulus/base whose stroke is left out
  // Where the set is written: FILE, then the fallbacks (the working
  // directory, the system's temporary directory); `destination` is the one
  // in use, never going back.
  std::vector<std::string> destinations;
  int destination;
  class ComputeAnnulusBin *bins;
  int bins_group;    // the compute's group when the fix was defined
  std::unique_ptr<annulus::FieldAccumulator> accumulator;
  std::vector<double> sector_counts;    // summed over samples and ranks
  annulus::FieldFileSettings settings;
  bool gravity_given, band_given;
  bigint write_every;
  annulus::FieldAnalysis analysis;
  long analysed_samples;    // samples the cached analysis covers, -1 for none

  struct Keywords {
    int samples_per_block = 10;
    bool wall_band = false;    // given explicitly: a band that does not fit is an error
  };
  Keywords parse_keywords(int narg, char **arg);
  void settle_units();
  void configure_analysis(const Keywords &given);
  void sample();
  const annulus::FieldAnalysis &current_analysis();
  bool modes() const { return !sector_counts.empty(); }
  // fix_annulus_ave_files.cpp: the field files and their fallbacks.
  void settle_destinations();
  void recheck_destination();
  std::string on_first_rank(const std::string &text) const;
  void write_files(const std::string &current_unwritable = "");
};

}    // namespace LAMMPS_NS

#endif
#endif
