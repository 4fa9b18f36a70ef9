// OutputFile: files written whole, through a unique temporary renamed over
// the target (issue 15, items 1-3 and the stale temporaries of item 4).
#include "annulus_output_file.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;
using annulus::OutputFile;
using annulus::output_problem;

namespace {

std::string scratch(const char *name)
{
  const fs::path dir = fs::temp_directory_path() /
                       ("annulus-output-" + std::string(name) + "-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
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
