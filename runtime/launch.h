#pragma once
// The launch supervisor of `roadrig launch`: starts the processes of a run as children, each
// with its log file, forwards SIGINT/SIGTERM to them, and collects their exit codes. A launch
// that is itself killed stops its children (PR_SET_PDEATHSIG: SIGTERM, so that the recordings
// are closed valid).

#include <string>
#include <vector>

namespace roadrig::runtime {

/// One child: its name, its command line (argv[0] the executable), its log file (stdout and
/// stderr), and whether it also gets this process's stdout as its fd 3 (the monitor's live view
/// on the terminal of `roadrig launch`).
struct ChildSpec {
  std::string name;
  std::vector<std::string> argv;
  std::string log_path;
  bool share_stdout = false;
};

/// A child's end: its exit code, or 128 + the signal that ended it.
struct ChildExit {
  std::string name;
  int code = -1;
};

/// At most this many children per launch.
inline constexpr int kMaxChildren = 16;

/// Starts every child (in order), forwards SIGINT and SIGTERM to all of them until they ended,
/// and returns their exit codes in the order of `children`. Throws std::logic_error (a defect of
/// the caller: no command starts more) for more than kMaxChildren.
std::vector<ChildExit> Supervise(const std::vector<ChildSpec>& children);

}  // namespace roadrig::runtime
