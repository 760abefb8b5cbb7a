// config/folder_lock.h: one run per results folder. A folder held by one lock is refused to a
// second, naming the process that holds it; it is free again once the first is gone; a
// descriptor handed down for the same folder (a launch's, to its monitor) is taken over.

#include "config/folder_lock.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "config/config_error.h"

namespace roadrig::config {
namespace {

namespace fs = std::filesystem;

fs::path Folder(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() /
                       ("roadrig_folder_lock_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// The message of a Take of `dir` refused, or "" when it was not.
std::string Refusal(const fs::path& dir) {
  try {
    FolderLock again = FolderLock::Take(dir.string());
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(FolderLock, AHeldFolderIsRefusedNamingItsHolderAndFreeOnceItIsGone) {
  const fs::path dir = Folder("held");
  {
    const FolderLock held = FolderLock::Take(dir.string());
    const std::string why = Refusal(dir);
    EXPECT_NE(why.find("--out " + dir.string() + ": is in use by another run: pid " +
                       std::to_string(::getpid()) + ", config_folder_lock_test"),
              std::string::npos)
        << why;
  }
  EXPECT_EQ(Refusal(dir), "");  // the first lock gone with its holder
  fs::remove_all(dir);
}

TEST(FolderLock, ALockHandedDownForTheSameFolderIsTakenOver) {
  const fs::path dir = Folder("handed");
  const fs::path other = Folder("other");
  FolderLock launch = FolderLock::Take(dir.string());
  launch.HandToChildren();
  // What a launch's monitor does, in a child: the same lock, taken over; for another folder the
  // descriptor handed down is no lock, and that one is taken anew.
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const bool same = Refusal(dir).empty();
    const bool elsewhere = Refusal(other).empty();
    ::_exit(same && elsewhere ? 0 : 1);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  ::unsetenv(kFolderLockFd);
  EXPECT_NE(Refusal(dir), "");  // the launch holds it still; without the hand-down, refused
  fs::remove_all(dir);
  fs::remove_all(other);
}

TEST(FolderLock, AFolderThatIsNotThereIsNamed) {
  EXPECT_THROW(FolderLock::Take("/nonexistent-roadrig-folder"), ConfigError);
}

}  // namespace
}  // namespace roadrig::config
