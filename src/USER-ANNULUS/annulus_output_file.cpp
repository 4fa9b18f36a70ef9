#include "annulus_output_file.h"

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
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
  struct stat st;
  return !path.empty() && stat(target_of(path).c_str(), &st) == 0 && !S_ISREG(st.st_mode) &&
         !S_ISDIR(st.st_mode);
}

std::string output_problem(const std::string &path)
{
  if (path.empty()) return "an empty file name";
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
  struct stat st;
  const bool exists = stat(target_.c_str(), &st) == 0;
  if (exists && !S_ISREG(st.st_mode)) {
    // A device or a FIFO: written in place.
    fp_ = std::fopen(target_.c_str(), "w");
    if (!fp_) throw std::runtime_error("cannot write " + path + ": " + reason(errno));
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
  if (!temporary_.empty()) std::remove(temporary_.c_str());
}

void OutputFile::commit()
{
  int error = 0;
  if (std::fflush(fp_) != 0 || std::ferror(fp_)) error = errno ? errno : EIO;
  // On disk before it replaces the old file, so that a crash cannot leave
  // an empty FILE.
  if (!error && !temporary_.empty() && fsync(fileno(fp_)) != 0) error = errno;
  if (std::fclose(fp_) != 0 && !error) error = errno ? errno : EIO;
  fp_ = nullptr;
  if (!error && !temporary_.empty() && std::rename(temporary_.c_str(), target_.c_str()) != 0)
    error = errno;
  if (!temporary_.empty()) {
    if (error) std::remove(temporary_.c_str());
    temporary_.clear();
  }
  if (error) throw std::runtime_error("cannot write " + path_ + ": " + reason(error));
}

}    // namespace annulus
