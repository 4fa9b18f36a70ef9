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
// FIFO) is written in place: it cannot be replaced by renaming. So is an
// open file named through /proc (/dev/stdout, /dev/fd/N), appended to: its
// link's target may be the file the output is redirected to, a log that
// renaming would replace. A FIFO must have a reader when it is opened (else
// an error, not a wait), and a reader that goes away makes the writing fail
// with "Broken pipe" instead of killing the process with SIGPIPE.
// Temporaries that killed writers left (their process is gone) are removed
// by the next writer of the same FILE; a FILE.part (the fixed temporary name
// of earlier versions) is never opened, followed or removed: it may be
// another file of the user's.
//
// A set of files that belong together is written consistently by finishing
// every member (finish(): all data on disk in the temporaries) before
// renaming any (commit()): a failure while writing leaves the whole old set.
#ifndef ANNULUS_OUTPUT_FILE_H
#define ANNULUS_OUTPUT_FILE_H

#include <csignal>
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
  // Writes everything out and closes the file: flushed and synced to disk in
  // its temporary (a special file: flushed and closed). Throws
  // std::runtime_error naming FILE and the reason on any failure (a full
  // disk included); FILE is then as it was. No writing after it.
  void finish();
  // Finishes the file (if not yet done) and renames it over FILE. Throws
  // std::runtime_error naming FILE and the reason on any failure, FILE then
  // being as it was.
  void commit();
  // Whether FILE is written in place (a device or a FIFO).
  bool in_place() const { return temporary_.empty(); }

 private:
  std::string path_;         // what the user named
  std::string target_;       // what is replaced: FILE, or a symlink's target
  std::string temporary_;    // empty when written in place
  std::FILE *fp_ = nullptr;
  int error_ = 0;    // errno of a failed finish()
  bool finished_ = false;
  bool pipe_ = false;    // a FIFO: SIGPIPE blocked while it is open
  sigset_t old_mask_;

  void close_pipe();
};

// Whether FILE is (or links to) an existing file that is not a regular one
// (a device, a FIFO), or names an open file through /proc (/dev/stdout):
// such a file is written in place.
bool is_special_file(const std::string &path);

// Why FILE could not be written, or an empty string: an empty name, a
// directory, a missing or unwritable directory (with the system's reason).
// For checking output paths before a long run, not a guarantee (the disk
// may fill).
std::string output_problem(const std::string &path);

}    // namespace annulus

#endif
