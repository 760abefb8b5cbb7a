// config/whole_file.h: a results file is whole or absent; a write that fails says why, leaves
// no temporary file and keeps what the file had. The full disk is a tmpfs of 64 KiB, mounted
// in a mount namespace of the test's own (root only; skipped otherwise).

#include "config/whole_file.h"

#include <gtest/gtest.h>
#include <sched.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace roadrig::config {
namespace {

namespace fs = std::filesystem;

std::string Read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// A fresh folder of this test's own.
fs::path Folder(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("roadrig_whole_file_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// Nothing but `expected` in `dir`: no temporary file left.
void ExpectOnly(const fs::path& dir, const std::string& expected) {
  for (const auto& entry : fs::directory_iterator(dir)) {
    EXPECT_EQ(entry.path().filename().string(), expected) << "left in " << dir;
  }
}

TEST(WholeFile, WritesTheTextAndReplacesWhatWasThere) {
  const fs::path dir = Folder("writes");
  const std::string path = (dir / "summary.json").string();
  std::string error;
  ASSERT_TRUE(WriteWholeFile(path, "{\"a\": 1}\n", &error)) << error;
  ASSERT_TRUE(WriteWholeFile(path, "{\"b\": 2}\n", &error)) << error;
  EXPECT_EQ(Read(path), "{\"b\": 2}\n");
  ExpectOnly(dir, "summary.json");
  fs::remove_all(dir);
}

TEST(WholeFile, AWriteThatCannotBeDoneSaysWhyAndLeavesNoTemporaryFile) {
  const fs::path dir = Folder("refused");
  fs::create_directories(dir / "summary.json");  // a folder where the file should go
  std::string error;
  EXPECT_FALSE(WriteWholeFile((dir / "summary.json").string(), "{}\n", &error));
  EXPECT_EQ(error, "cannot write " + (dir / "summary.json").string() + ": Is a directory");
  ExpectOnly(dir, "summary.json");
  EXPECT_FALSE(WriteWholeFile((dir / "none" / "x.json").string(), "{}\n", &error));
  EXPECT_EQ(error,
            "cannot write " + (dir / "none" / "x.json").string() + ": No such file or directory");
  fs::remove_all(dir);
}

TEST(WholeFile, ADiskFullKeepsTheOldFileWholeAndNamesTheReason) {
  if (::geteuid() != 0) GTEST_SKIP() << "mounting a small tmpfs needs root";
  const fs::path dir = Folder("full");
  // A child in a mount namespace of its own: the tmpfs is gone with it, whatever happens.
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    if (::unshare(CLONE_NEWNS) != 0 ||
        ::mount("none", "/", nullptr, MS_REC | MS_PRIVATE, nullptr) != 0 ||
        ::mount("tmpfs", dir.c_str(), "tmpfs", 0, "size=64k") != 0) {
      ::_exit(77);
    }
    const std::string path = (dir / "summary.json").string();
    std::string error;
    if (!WriteWholeFile(path, "{\"old\": true}\n", &error)) ::_exit(10);
    const std::string big(1 << 20, 'x');  // 1 MiB: more than the disk
    if (WriteWholeFile(path, big, &error)) ::_exit(11);
    if (error != "cannot write " + path + ": No space left on device") ::_exit(12);
    if (Read(path) != "{\"old\": true}\n") ::_exit(13);
    for (const auto& entry : fs::directory_iterator(dir)) {
      if (entry.path().filename() != "summary.json") ::_exit(14);
    }
    ::_exit(0);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  if (WEXITSTATUS(status) == 77) GTEST_SKIP() << "no mount namespace here";
  // 10: the first write failed; 11: the big one did not; 12: its reason; 13: the old file
  // changed; 14: a temporary file was left.
  EXPECT_EQ(WEXITSTATUS(status), 0);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace roadrig::config
