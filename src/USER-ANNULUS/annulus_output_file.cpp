#include "annulus_output_file.h"

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <pthread.h>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>

namespace annulus {

namespace {

  namespace fs = std::filesystem;

  std::string reason(int error)
  {
    return std::strerror(error);
  }

  // What writing `path` replaces: the path itself, or a symlink's target
  // (followed to the end, the target need not exist yet).
  std::string target_of(const std::string &path)
  {
    fs::path p = path;
    std::error_code error;
    for (int hops = 0; hops < 40 && fs::is_symlink(fs::symlink_status(p, error)); ++hops) {
      const fs::path link = fs::read_symlink(p, error);
      if (error) break;
      p = link.is_absolute() ? link : p.parent_path() / link;
    }
    return p.string();
  }

  // Whether `path`, or a link on the way to its target, lies in /proc: the
  // links of /dev/stdout, /dev/fd/N and /proc/self/fd/N name open files (a
  // terminal, a pipe, the file the output was redirected to), to be written
  // into as they are, never replaced.
  bool names_an_open_file(const std::string &path)
  {
    fs::path p = path;
    std::error_code error;
    for (int hops = 0; hops < 40; ++hops) {
      const fs::path parent = fs::weakly_canonical(fs::absolute(p, error).parent_path(), error);
      const std::string where = parent.string();
      if (where == "/proc" || where.rfind("/proc/", 0) == 0) return true;
      if (!fs::is_symlink(fs::symlink_status(p, error))) return false;
      const fs::path link = fs::read_symlink(p, error);
      if (error) return false;
      p = link.is_absolute() ? link : p.parent_path() / link;
    }
    return false;
  }

  std::string directory_of(const std::string &path)
  {
    const fs::path parent = fs::path(path).parent_path();
    return parent.empty() ? std::string(".") : parent.string();
  }

  // Removes the temporaries of `name` in `directory` whose writer is gone
  // (name.part.<pid>.<random>, <pid> no longer a process).
  void remove_stale_temporaries(const std::string &directory, const std::string &name)
  {
    const std::string prefix = name + ".part.";
    std::error_code error;
    for (const auto &entry : fs::directory_iterator(directory, error)) {
      const std::string file = entry.path().filename().string();
      if (file.compare(0, prefix.size(), prefix) != 0) continue;
      char *end = nullptr;
      const long pid = std::strtol(file.c_str() + prefix.size(), &end, 10);
      if (pid <= 0 || *end != '.') continue;
      if (kill(static_cast<pid_t>(pid), 0) == -1 && errno == ESRCH) {
        std::error_code ignored;
        fs::remove(entry.path(), ignored);
      }
    }
  }

  mode_t new_file_mode()
  {
    const mode_t mask = umask(0);
    umask(mask);
    return 0666 & ~mask;
  }

}    // namespace

bool is_special_file(const std::string &path)
{
  if (path.empty()) return false;
  if (names_an_open_file(path)) return true;
  struct stat st;
  return stat(target_of(path).c_str(), &st) == 0 && !S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode);
}

std::string output_problem(const std::string &path)
{
  if (path.empty()) return "an empty file name";
  if (names_an_open_file(path))
    return access(path.c_str(), W_OK) == 0 ? "" : "cannot write " + path + ": " + reason(errno);
  const std::string target = target_of(path);
  struct stat st;
  if (stat(target.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) return target + " is a directory";
    if (!S_ISREG(st.st_mode)) {
      if (access(target.c_str(), W_OK) != 0) return "cannot write " + target + ": " + reason(errno);
      return "";
    }
  }
  const std::string directory = directory_of(target);
  if (stat(directory.c_str(), &st) != 0)
    return "cannot write in " + directory + ": " + reason(errno);
  if (!S_ISDIR(st.st_mode)) return directory + " is not a directory";
  if (access(directory.c_str(), W_OK | X_OK) != 0)
    return "cannot write in " + directory + ": " + reason(errno);
  return "";
}

OutputFile::OutputFile(const std::string &path) : path_(path), target_(target_of(path))
{
  const std::string problem = output_problem(path);
  if (!problem.empty()) throw std::runtime_error("cannot write " + path + ": " + problem);
  // An open file named through /proc (/dev/stdout) is written into where
  // it is, appended to (the output redirected to a file goes on); a device
  // or a FIFO is written in place.
  const bool open_file = names_an_open_file(path);
  if (open_file) target_ = path;
  struct stat st;
  const bool exists = stat(target_.c_str(), &st) == 0;
  if (exists && (open_file || !S_ISREG(st.st_mode))) {
    int flags = O_WRONLY | (open_file ? O_APPEND : 0);
    if (S_ISFIFO(st.st_mode)) {
      // Without a reader a blocking open would wait for one for ever:
      // opened without blocking (ENXIO: no reader), then written blocking.
      // A reader that goes away gives EPIPE with SIGPIPE blocked (and its
      // pending signal taken back in close_pipe()), not the end of the
      // process.
      sigset_t pipe_signal;
      sigemptyset(&pipe_signal);
      sigaddset(&pipe_signal, SIGPIPE);
      pthread_sigmask(SIG_BLOCK, &pipe_signal, &old_mask_);
      pipe_ = true;
      flags |= O_NONBLOCK;
    }
    const int fd = open(target_.c_str(), flags);
    if (fd < 0) {
      const int error = errno;
      close_pipe();
      throw std::runtime_error("cannot write " + path + ": " +
                               (error == ENXIO && S_ISFIFO(st.st_mode)
                                    ? std::string("a FIFO that no process is reading")
                                    : reason(error)));
    }
    if (flags & O_NONBLOCK) fcntl(fd, F_SETFL, fcntl(fd, F_GETFL) & ~O_NONBLOCK);
    fp_ = fdopen(fd, open_file ? "a" : "w");
    if (!fp_) {
      const int error = errno;
      close(fd);
      close_pipe();
      throw std::runtime_error("cannot write " + path + ": " + reason(error));
    }
    return;
  }
  const std::string directory = directory_of(target_);
  const std::string name = fs::path(target_).filename().string();
  remove_stale_temporaries(directory, name);
  std::string pattern = directory + "/" + name + ".part." + std::to_string(getpid()) + ".XXXXXX";
  const int fd = mkstemp(pattern.data());
  if (fd < 0) throw std::runtime_error("cannot write " + path + ": " + reason(errno));
  temporary_ = pattern;
  // mkstemp makes the file private; the result gets the old file's mode, or
  // that of a new file.
  fchmod(fd, exists ? (st.st_mode & 07777) : new_file_mode());
  fp_ = fdopen(fd, "w");
  if (!fp_) {
    const int error = errno;
    close(fd);
    std::remove(temporary_.c_str());
    throw std::runtime_error("cannot write " + path + ": " + reason(error));
  }
}

OutputFile::~OutputFile()
{
  if (fp_) std::fclose(fp_);
  close_pipe();
  if (!temporary_.empty()) std::remove(temporary_.c_str());
}

void OutputFile::close_pipe()
{
  if (!pipe_) return;
  pipe_ = false;
  // Takes back a SIGPIPE raised by this file's writes, unless one was
  // pending before (then it was blocked already and stays pending).
  if (!sigismember(&old_mask_, SIGPIPE)) {
    sigset_t pending, pipe_signal;
    sigemptyset(&pipe_signal);
    sigaddset(&pipe_signal, SIGPIPE);
    const timespec now = {0, 0};
    while (sigpending(&pending) == 0 && sigismember(&pending, SIGPIPE))
      if (sigtimedwait(&pipe_signal, nullptr, &now) < 0) break;
  }
  pthread_sigmask(SIG_SETMASK, &old_mask_, nullptr);
}

void OutputFile::finish()
{
  if (finished_) {
    if (error_) throw std::runtime_error("cannot write " + path_ + ": " + reason(error_));
    return;
  }
  finished_ = true;
  int error = 0;
  if (std::fflush(fp_) != 0 || std::ferror(fp_)) error = errno ? errno : EIO;
  // On disk before it replaces the old file, so that a crash cannot leave
  // an empty FILE.
  if (!error && !temporary_.empty() && fsync(fileno(fp_)) != 0) error = errno;
  if (std::fclose(fp_) != 0 && !error) error = errno ? errno : EIO;
  fp_ = nullptr;
  close_pipe();
  if (error) {
    error_ = error;
    if (!temporary_.empty()) std::remove(temporary_.c_str());
    temporary_.clear();
    throw std::runtime_error("cannot write " + path_ + ": " + reason(error));
  }
}

void OutputFile::commit()
{
  finish();
  if (temporary_.empty()) return;
  const std::string temporary = temporary_;
  temporary_.clear();
  if (std::rename(temporary.c_str(), target_.c_str()) != 0) {
    const int error = errno;
    std::remove(temporary.c_str());
    error_ = error;
    throw std::runtime_error("cannot write " + path_ + ": " + reason(error));
  }
}

}    // namespace annulus
