#pragma once
// One run per results folder (docs/cli.md, "One run per results folder"): `roadrig run`,
// `roadrig launch` and a monitor hold their --out folder under an exclusive lock of the OS
// (flock on the folder itself) for their whole life, which the OS ends with the process however
// it ends. A second run into a held folder is refused at once, naming the process that holds it,
// rather than mixing its rows into the first one's files. A launch hands its lock to its monitor
// (kFolderLockFd).

#include <string>

namespace roadrig::config {

/// The environment variable through which a launch hands the descriptor of its lock to the
/// processes it starts (each inherits it; the monitor it starts into the folder takes it as its
/// own, so the folder is held until the last of them has gone).
inline constexpr const char* kFolderLockFd = "ROADRIG_OUT_LOCK_FD";

/// This process's hold on a results folder.
class FolderLock {
 public:
  /// Takes `dir` (it exists) for this process. Throws ConfigError naming the folder and the
  /// process that holds it ("--out results/step: is in use by another run: pid 4321, roadrig
  /// launch scenarios/paper/step.yaml; give this run its own --out ..."), or why it cannot be
  /// locked.
  /// A descriptor named by kFolderLockFd that holds this same folder is taken over as it is.
  static FolderLock Take(const std::string& dir);
  FolderLock(FolderLock&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }
  FolderLock& operator=(FolderLock&&) = delete;
  FolderLock(const FolderLock&) = delete;
  ~FolderLock();
  /// Hands the lock to the processes this one starts from now on: its descriptor (moved above the
  /// descriptors a child's set-up rearranges, and kept open across exec) in kFolderLockFd.
  void HandToChildren();

 private:
  explicit FolderLock(int fd) : fd_(fd) {}
  int fd_ = -1;
};

/// Removes the summary.json, status.json and failure.json of an earlier run from `dir`, which
/// this process holds: a run's files are its own, and a rerun that fails or is stopped must not
/// leave the last run's verdict beside its own trace.
void RemoveEarlierVerdicts(const std::string& dir);

}  // namespace roadrig::config
