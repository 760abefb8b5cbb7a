#include "config/folder_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "config/config_error.h"

namespace roadrig::config {

namespace {

// The pid that holds a flock on the file of `st`, from /proc/locks ("1: FLOCK  ADVISORY  WRITE
// 4321 08:01:1234567 0 EOF"); 0 when none is listed.
long LockHolder(const struct stat& st) {
  std::ifstream locks("/proc/locks");
  std::string line;
  char device[64];
  std::snprintf(device, sizeof device, "%02x:%02x:%lu", major(st.st_dev), minor(st.st_dev),
                static_cast<unsigned long>(st.st_ino));
  while (std::getline(locks, line)) {
    std::istringstream fields(line);
    std::string number, kind, advisory, mode, file;
    long pid = 0;
    if (!(fields >> number >> kind >> advisory >> mode >> pid >> file)) continue;
    if (kind == "FLOCK" && file == device) return pid;
  }
  return 0;
}

// "pid 4321, roadrig launch scenarios/paper/step.yaml" (the first words of its command line).
std::string Describe(long pid) {
  std::ifstream cmdline("/proc/" + std::to_string(pid) + "/cmdline", std::ios::binary);
  std::string text;
  std::string word;
  int words = 0;
  while (words < 4 && std::getline(cmdline, word, '\0')) {
    if (words == 0) word = word.substr(word.rfind('/') + 1);  // the program's name
    if (word == "--log-level") {  // a launch's child: the level and its value say nothing
      std::getline(cmdline, word, '\0');
      continue;
    }
    text += (text.empty() ? "" : " ") + word;
    ++words;
  }
  return "pid " + std::to_string(pid) + (text.empty() ? "" : ", " + text);
}

// A descriptor handed down by a launch that holds `dir` already (kFolderLockFd), or -1.
int Inherited(const struct stat& dir) {
  const char* value = std::getenv(kFolderLockFd);
  if (value == nullptr) return -1;
  char* end = nullptr;
  const long fd = std::strtol(value, &end, 10);
  if (end == value || *end != '\0' || fd < 0 || fd > 1 << 20) return -1;
  struct stat st {};
  if (::fstat(static_cast<int>(fd), &st) != 0 || st.st_dev != dir.st_dev ||
      st.st_ino != dir.st_ino) {
    return -1;
  }
  // The same open file: the lock is this process's already, and taking it again succeeds. A
  // descriptor of its own (the same open file, so the same lock) that this lock may close; the
  // one handed down is closed, and not handed on further.
  if (::flock(static_cast<int>(fd), LOCK_EX | LOCK_NB) != 0) return -1;
  const int own = ::fcntl(static_cast<int>(fd), F_DUPFD_CLOEXEC, 0);
  if (own >= 0) {
    ::close(static_cast<int>(fd));
    ::unsetenv(kFolderLockFd);
  }
  return own;
}

}  // namespace

FolderLock FolderLock::Take(const std::string& dir) {
  struct stat st {};
  if (::stat(dir.c_str(), &st) != 0) throw ConfigError("--out " + dir, "", std::strerror(errno));
  if (const int fd = Inherited(st); fd >= 0) return FolderLock(fd);
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0)
    throw ConfigError("--out " + dir, "", std::string("cannot be opened: ") + std::strerror(errno));
  if (::flock(fd, LOCK_EX | LOCK_NB) == 0) return FolderLock(fd);
  const int e = errno;
  ::close(fd);
  if (e != EWOULDBLOCK) {
    throw ConfigError("--out " + dir, "", std::string("cannot be locked: ") + std::strerror(e));
  }
  const long holder = LockHolder(st);
  throw ConfigError("--out " + dir, "",
                    "is in use by another run" +
                        (holder > 0 ? ": " + Describe(holder) : std::string()) +
                        "; give this run its own --out (one run per results folder)");
}

void RemoveEarlierVerdicts(const std::string& dir) {
  for (const char* name : {"summary.json", "status.json", "failure.json"}) {
    ::unlink((dir + "/" + name).c_str());  // none there: nothing to remove
  }
}

FolderLock::~FolderLock() {
  if (fd_ >= 0) ::close(fd_);
}

void FolderLock::HandToChildren() {
  // Above the descriptors a child's set-up rearranges (its log on 1 and 2, the live view on 3).
  const int high = ::fcntl(fd_, F_DUPFD, 100);
  if (high < 0) return;  // then the child locks for itself, and is refused: said there
  ::close(fd_);
  fd_ = high;
  ::setenv(kFolderLockFd, std::to_string(fd_).c_str(), 1);
}

}  // namespace roadrig::config
