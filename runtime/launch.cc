#include "runtime/launch.h"

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace roadrig::runtime {

namespace {

// The children the signal handler forwards to: a fixed table, each slot written before the
// count that publishes it, so that the handler never reads a container being appended to.
pid_t g_children[kMaxChildren];
std::atomic<int> g_child_count{0};

extern "C" void ForwardStop(int /*signal*/) {
  const int n = g_child_count.load();
  for (int i = 0; i < n; ++i) ::kill(g_children[i], SIGTERM);
}

// Starts `spec` with stdout and stderr into its log file.
pid_t Spawn(const ChildSpec& spec) {
  const pid_t parent = ::getpid();
  std::vector<char*> args;
  for (const std::string& s : spec.argv) args.push_back(const_cast<char*>(s.c_str()));
  args.push_back(nullptr);
  std::fflush(stdout);
  const pid_t pid = ::fork();
  if (pid != 0) return pid;
  // A launch that is itself SIGKILLed (a test's cleanup, a rig's watchdog) stops its processes
  // as an interrupt would (SIGTERM: the recordings are closed valid), rather than leaving them
  // to run on until their peer timeouts.
  ::prctl(PR_SET_PDEATHSIG, SIGTERM);
  if (::getppid() != parent) ::_exit(1);  // the launch died before the line above
  if (spec.share_stdout) ::dup2(STDOUT_FILENO, 3);
  const int fd = ::open(spec.log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd >= 0) {
    ::dup2(fd, STDOUT_FILENO);
    ::dup2(fd, STDERR_FILENO);
    ::close(fd);
  }
  ::execv(args[0], args.data());
  // Not the log: this is the child between fork and exec, where the log's writer thread does
  // not exist and its mutexes may have been held at the fork. Straight into the role's log file.
  char text[512];
  const int n = std::snprintf(text, sizeof text, "roadrig launch: cannot start %s: %s\n", args[0],
                              std::strerror(errno));
  if (n > 0) {
    [[maybe_unused]] const ssize_t written = ::write(
        STDERR_FILENO, text, std::min<std::size_t>(static_cast<std::size_t>(n), sizeof text - 1));
  }
  ::_exit(127);
}

}  // namespace

std::vector<ChildExit> Supervise(const std::vector<ChildSpec>& children) {
  if (children.size() > static_cast<std::size_t>(kMaxChildren)) {
    throw std::logic_error("a launch supervises at most 16 processes");
  }
  struct sigaction action {};
  action.sa_handler = &ForwardStop;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  std::vector<ChildExit> exits;
  std::vector<pid_t> pids;
  for (const ChildSpec& spec : children) {
    pids.push_back(Spawn(spec));
    const int i = g_child_count.load();
    g_children[i] = pids.back();
    g_child_count.store(i + 1);
    exits.push_back({spec.name, -1});
  }
  for (std::size_t done = 0; done < children.size();) {
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      break;
    }
    for (std::size_t i = 0; i < pids.size(); ++i) {
      if (pids[i] != pid) continue;
      exits[i].code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      ++done;
    }
  }
  g_child_count.store(0);
  return exits;
}

}  // namespace roadrig::runtime
