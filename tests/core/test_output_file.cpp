// OutputFile: files written whole, through a unique temporary renamed over
// the target (issue 15, items 1-3 and the stale temporaries of item 4).
#include "annulus_output_file.h"

#include <gtest/gtest.h>

#include <memory>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/stat.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <vector>

namespace fs = std::filesystem;
using annulus::output_problem;
using annulus::OutputFile;

namespace {

// Scratch directories, removed when the tests end (by the process that
// made them, not by a forked child).
struct Scratch {
  pid_t owner = getpid();
  std::vector<fs::path> made;
  ~Scratch()
  {
    std::error_code ignored;
    if (getpid() == owner)
      for (const auto &dir : made) fs::remove_all(dir, ignored);
  }
} scratch_made;

std::string scratch(const char *name)
{
  const fs::path dir = fs::temp_directory_path() /
                       ("annulus-output-" + std::string(name) + "-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  scratch_made.made.push_back(dir);
  return dir.string();
}

std::string text_of(const std::string &path)
{
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void write(const std::string &path, const std::string &text)
{
  OutputFile file(path);
  std::fputs(text.c_str(), file.get());
  file.commit();
}

int entries(const std::string &dir)
{
  int n = 0;
  for ([[maybe_unused]] const auto &e : fs::directory_iterator(dir)) ++n;
  return n;
}

}    // namespace

TEST(OutputFile, WritesWholeAndReplaces)
{
  const std::string dir = scratch("replace"), path = dir + "/out.txt";
  write(path, "first\n");
  EXPECT_EQ(text_of(path), "first\n");
  chmod(path.c_str(), 0640);
  write(path, "second\n");
  EXPECT_EQ(text_of(path), "second\n");
  struct stat st;
  ASSERT_EQ(stat(path.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0640u);    // the old file's mode is kept
  EXPECT_EQ(entries(dir), 1);             // no temporary left
}

TEST(OutputFile, UncommittedLeavesTheOldFile)
{
  const std::string dir = scratch("uncommitted"), path = dir + "/out.txt";
  write(path, "kept\n");
  {
    OutputFile file(path);
    std::fputs("lost\n", file.get());
    // Readers see the old file while the new one is written.
    EXPECT_EQ(text_of(path), "kept\n");
  }
  EXPECT_EQ(text_of(path), "kept\n");
  EXPECT_EQ(entries(dir), 1);
}

TEST(OutputFile, DevicesAreWrittenInPlace)
{
  // Item 1: /dev/null stays a device (a rename would have replaced it by a
  // regular file when run as root).
  write("/dev/null", "nothing\n");
  struct stat st;
  ASSERT_EQ(stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
  EXPECT_TRUE(annulus::is_special_file("/dev/null"));
  // A full disk is an error naming the file and the reason.
  OutputFile full("/dev/full");
  std::fputs(std::string(100000, 'x').c_str(), full.get());
  try {
    full.commit();
    FAIL() << "writing /dev/full succeeded";
  } catch (const std::runtime_error &e) {
    EXPECT_NE(std::string(e.what()).find("cannot write /dev/full: No space left on device"),
              std::string::npos)
        << e.what();
  }
}

TEST(OutputFile, SymlinksAreWrittenThrough)
{
  // Item 1: a symlinked FILE writes its target; the link stays a link.
  const std::string dir = scratch("symlink");
  fs::create_directories(dir + "/real");
  fs::create_symlink(dir + "/real/out.txt", dir + "/link.txt");
  write(dir + "/link.txt", "through\n");
  EXPECT_TRUE(fs::is_symlink(dir + "/link.txt"));
  EXPECT_EQ(text_of(dir + "/real/out.txt"), "through\n");
  EXPECT_EQ(entries(dir + "/real"), 1);
}

TEST(OutputFile, PlantedTemporaryNamesAreNotFollowed)
{
  // Item 2: a FILE.part symlink (the fixed temporary of earlier versions)
  // must not be written through.
  const std::string dir = scratch("planted"), path = dir + "/out.txt";
  write(dir + "/victim.txt", "untouched\n");
  fs::create_symlink(dir + "/victim.txt", path + ".part");
  write(path, "new\n");
  EXPECT_EQ(text_of(dir + "/victim.txt"), "untouched\n");
  EXPECT_EQ(text_of(path), "new\n");
}

TEST(OutputFile, TwoWritersOfOneFileDoNotClash)
{
  // Item 2: two runs writing the same FILE at once both succeed; the file
  // is one of them, whole.
  const std::string dir = scratch("two"), path = dir + "/out.txt";
  OutputFile a(path), b(path);
  std::fputs("from a\n", a.get());
  std::fputs("from b\n", b.get());
  EXPECT_NO_THROW(a.commit());
  EXPECT_NO_THROW(b.commit());
  EXPECT_EQ(text_of(path), "from b\n");
  EXPECT_EQ(entries(dir), 1);
}

TEST(OutputFile, StaleTemporariesOfDeadWritersAreRemoved)
{
  // Item 4: a temporary left by a killed writer (its pid gone) is removed
  // by the next writer; one of a live process is not.
  const std::string dir = scratch("stale"), path = dir + "/out.txt";
  pid_t child = fork();
  if (child == 0) _exit(0);
  ASSERT_GT(child, 0);
  waitpid(child, nullptr, 0);    // a pid that no longer runs
  const std::string dead = path + ".part." + std::to_string(child) + ".abcdef";
  const std::string live = path + ".part." + std::to_string(getpid()) + ".ghijkl";
  std::ofstream(dead) << "torn";
  std::ofstream(live) << "being written";
  write(path, "done\n");
  EXPECT_FALSE(fs::exists(dead));
  EXPECT_TRUE(fs::exists(live));
}

TEST(OutputFile, UnwritablePathsAreFoundBeforeWriting)
{
  // Item 3: what makes a path unwritable, named with the system's reason.
  const std::string dir = scratch("unwritable");
  EXPECT_EQ(output_problem(dir + "/out.txt"), "");
  EXPECT_EQ(output_problem(""), "an empty file name");
  EXPECT_EQ(output_problem(dir), dir + " is a directory");
  EXPECT_EQ(output_problem(dir + "/missing/out.txt"),
            "cannot write in " + dir + "/missing: No such file or directory");
  std::ofstream(dir + "/plain") << "x";
  EXPECT_EQ(output_problem(dir + "/plain/out.txt"), dir + "/plain is not a directory");
  EXPECT_EQ(output_problem("/dev/null"), "");
  if (geteuid() != 0) {    // root writes anywhere
    fs::create_directories(dir + "/locked");
    chmod((dir + "/locked").c_str(), 0500);
    EXPECT_EQ(output_problem(dir + "/locked/out.txt"),
              "cannot write in " + dir + "/locked: Permission denied");
  }
  EXPECT_THROW(OutputFile(dir + "/missing/out.txt"), std::runtime_error);
  try {
    OutputFile bad(dir);
    FAIL() << "a directory was opened for writing";
  } catch (const std::runtime_error &e) {
    EXPECT_EQ(std::string(e.what()), "cannot write " + dir + ": " + dir + " is a directory");
  }
}

TEST(OutputFile, FinishedFilesReplaceTheOldOnesOnlyWhenCommitted)
{
  // issue 15, item 4: the members of a set are all finished (on disk in
  // their temporaries) before any is renamed, so that a failure while
  // writing leaves the whole old set.
  const std::string dir = scratch("finish"), a = dir + "/a.txt", b = dir + "/b.txt";
  write(a, "old a\n");
  write(b, "old b\n");
  OutputFile new_a(a), new_b(b);
  std::fputs("new a\n", new_a.get());
  std::fputs("new b\n", new_b.get());
  new_a.finish();
  new_b.finish();
  EXPECT_EQ(text_of(a), "old a\n");
  EXPECT_EQ(text_of(b), "old b\n");
  new_a.commit();
  new_b.commit();
  EXPECT_EQ(text_of(a), "new a\n");
  EXPECT_EQ(text_of(b), "new b\n");
  EXPECT_EQ(entries(dir), 2);
  // A failed finish stays failed: commit() says so again.
  OutputFile full("/dev/full");
  std::fputs(std::string(100000, 'x').c_str(), full.get());
  EXPECT_THROW(full.finish(), std::runtime_error);
  EXPECT_THROW(full.commit(), std::runtime_error);
}

namespace {

// Opens a FIFO's writing end, waiting (a little) for the reader of another
// thread to open its end.
std::unique_ptr<OutputFile> open_fifo(const std::string &fifo)
{
  for (int tries = 0; tries < 500; ++tries) {
    try {
      return std::make_unique<OutputFile>(fifo);
    } catch (const std::runtime_error &) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }
  return nullptr;
}

bool sigpipe_blocked()
{
  sigset_t mask;
  pthread_sigmask(SIG_BLOCK, nullptr, &mask);
  return sigismember(&mask, SIGPIPE);
}

}    // namespace

TEST(OutputFile, FifosAreWrittenInPlaceWithAReader)
{
  // issue 15, item 3: a FIFO is written in place, to its reader.
  const std::string dir = scratch("fifo"), fifo = dir + "/fields.fifo";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_TRUE(annulus::is_special_file(fifo));
  EXPECT_EQ(output_problem(fifo), "");
  std::string received;
  std::thread reader([&] {
    std::ifstream in(fifo);
    received.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  });
  auto file = open_fifo(fifo);
  ASSERT_TRUE(file);
  EXPECT_TRUE(file->in_place());
  std::fputs("through the pipe\n", file->get());
  EXPECT_NO_THROW(file->commit());
  reader.join();
  EXPECT_EQ(received, "through the pipe\n");
  struct stat st;
  ASSERT_EQ(stat(fifo.c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));    // still a FIFO
  EXPECT_EQ(entries(dir), 1);
  EXPECT_FALSE(sigpipe_blocked());
}

TEST(OutputFile, FifoWithoutAReaderIsAnErrorNotAWait)
{
  // issue 15, item 3: a blocking open would wait for a reader for ever.
  const std::string dir = scratch("fifo-alone"), fifo = dir + "/fields.fifo";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  const auto start = std::chrono::steady_clock::now();
  try {
    OutputFile file(fifo);
    FAIL() << "a FIFO without a reader was opened";
  } catch (const std::runtime_error &e) {
    EXPECT_EQ(std::string(e.what()),
              "cannot write " + fifo + ": a FIFO that no process is reading");
  }
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
  EXPECT_FALSE(sigpipe_blocked());
}

TEST(OutputFile, FifoReaderThatLeavesIsAnErrorNotASignal)
{
  // issue 15, item 3: a reader that closes its end makes the writing fail
  // with EPIPE; the process is not killed by SIGPIPE, and no SIGPIPE is
  // left pending.
  const std::string dir = scratch("fifo-leaves"), fifo = dir + "/fields.fifo";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  std::thread reader([&] {
    const int fd = open(fifo.c_str(), O_RDONLY);
    char start[16];
    if (fd >= 0) {
      [[maybe_unused]] const ssize_t n = read(fd, start, sizeof(start));
      close(fd);
    }
  });
  auto file = open_fifo(fifo);
  ASSERT_TRUE(file);
  const std::string chunk(1 << 16, 'x');
  for (int k = 0; k < 32; ++k) std::fputs(chunk.c_str(), file->get());    // 2 MB
  try {
    file->commit();
    FAIL() << "writing to a FIFO whose reader left succeeded";
  } catch (const std::runtime_error &e) {
    EXPECT_EQ(std::string(e.what()), "cannot write " + fifo + ": Broken pipe");
  }
  reader.join();
  sigset_t pending;
  sigpending(&pending);
  EXPECT_FALSE(sigismember(&pending, SIGPIPE));
  EXPECT_FALSE(sigpipe_blocked());
}

TEST(OutputFile, OldFixedTemporaryNameIsLeftAlone)
{
  // issue 15, item 4: earlier versions wrote FILE.part and renamed it; one
  // left by a killed writer is never read, followed or written, and is not
  // removed either: the name may be another file of the user's (e.g. the
  // FILE of another fix).
  const std::string dir = scratch("old-part"), path = dir + "/out.txt";
  std::ofstream(path + ".part") << "# USER-ANNULUS fields, format 2: (r, z) bins\ntorn";
  write(path, "new\n");
  write(path, "newer\n");
  EXPECT_EQ(text_of(path), "newer\n");
  EXPECT_EQ(text_of(path + ".part"), "# USER-ANNULUS fields, format 2: (r, z) bins\ntorn");
  EXPECT_EQ(entries(dir), 2);
}

TEST(OutputFile, ReadOnlyDirectoryIsFoundAlsoWhenRunAsRoot)
{
  // issue 15, item 3: root writes anywhere, so the read-only directory is
  // checked by a child that runs as nobody.
  const std::string dir = scratch("read-only");
  fs::create_directories(dir + "/locked");
  chmod((dir + "/locked").c_str(), 0555);
  const std::string expected = "cannot write in " + dir + "/locked: Permission denied";
  if (geteuid() != 0) {
    EXPECT_EQ(output_problem(dir + "/locked/out.txt"), expected);
    return;
  }
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    if (setgid(65534) != 0 || setuid(65534) != 0) _exit(2);
    _exit(output_problem(dir + "/locked/out.txt") == expected ? 0 : 1);
  }
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "as nobody: 1 = another message, 2 = no setuid";
}

TEST(OutputFile, StandardOutputRedirectedToAFileIsAppendedToNotReplaced)
{
  // issue 15, item 3: /dev/stdout is a link through /proc to whatever the
  // output goes to; when that is a file (`lmp -in in > log`), following the
  // link and renaming over its target would replace the log. It is written
  // into as it is, appended to, and is one of the special files that take
  // a whole set.
  const std::string dir = scratch("stdout"), log = dir + "/log.txt";
  write(log, "log line\n");
  struct stat before;
  ASSERT_EQ(stat(log.c_str(), &before), 0);
  std::fflush(stdout);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const int fd = open(log.c_str(), O_WRONLY | O_APPEND);
    if (fd < 0 || dup2(fd, 1) < 0) _exit(2);
    if (!annulus::is_special_file("/dev/stdout") || output_problem("/dev/stdout") != "") _exit(3);
    try {
      write("/dev/stdout", "fields\n");
      write("/dev/fd/1", "more fields\n");
    } catch (const std::exception &) {
      _exit(4);
    }
    _exit(0);
  }
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  EXPECT_EQ(text_of(log), "log line\nfields\nmore fields\n");
  struct stat after;
  ASSERT_EQ(stat(log.c_str(), &after), 0);
  EXPECT_EQ(after.st_ino, before.st_ino);    // the same file, not a new one renamed over it
  EXPECT_EQ(entries(dir), 1);
}
