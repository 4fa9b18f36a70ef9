// Output files written whole: the one way the package (fix annulus/ave, the
// reference engine) writes a file that a reader may read while it is being
// replaced (docs/output_files.rst). LAMMPS-free.
//
// A regular FILE (or a new one) is written to a unique temporary in its own
// directory, FILE.part.<pid>.<random>, created exclusively (never through an
// existing name or symlink), and renamed over FILE when complete: a reader
// sees the old file or the new one, never half of one; a failed write leaves
// the old file as it was; two writers of one FILE do not clash (each rename
// is whole, the last one stays). A symlinked FILE is written through to its
// target (the link stays). A special FILE (a device such as /dev/null, a
// FIFO) is written in place: it cannot be replaced by renaming. Temporaries
// that killed writers left (their process is gone) are removed by the next
// writer of the same FILE.
#ifndef ANNULUS_OUTPUT_FILE_H
#define ANNULUS_OUTPUT_FILE_H

#include <cstdio>
#include <string>

namespace annulus {

class OutputFile {
 public:
  // Opens FILE for writing as above; throws std::runtime_error naming FILE
  // and the system's reason when it cannot.
  explicit OutputFile(const std::string &path);
  ~OutputFile();    // an uncommitted file is dropped: FILE stays as it was
  OutputFile(const OutputFile &) = delete;
  OutputFile &operator=(const OutputFile &) = delete;

  std::FILE *get() { return fp_; }
  // Finishes the file: flushes, closes and renames it over FILE. Throws
  // std::runtime_error naming FILE and the reason on any failure (a full
  // disk included), FILE then being as it was.
  void commit();

 private:
  std::string path_;         // what the user named
  std::string target_;       // what is replaced: FILE, or a symlink's target
  std::string temporary_;    // empty when written in place
  std::FILE *fp_ = nullptr;
};

// Whether FILE is (or links to) an existing file that is not a regular one
// (a device, a FIFO): such a file is written in place.
bool is_special_file(const std::string &path);

// Why FILE could not be written, or an empty string: an empty name, a
// directory, a missing or unwritable directory (with the system's reason).
// For checking output paths before a long run, not a guarantee (the disk
// may fill).
std::string output_problem(const std::string &path);

}    // namespace annulus

#endif
