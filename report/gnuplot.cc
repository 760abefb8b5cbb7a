#include "report/gnuplot.h"

#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

extern char** environ;

namespace roadrig::report {

bool RunGnuplot(const std::string& script_path, std::string* error) {
  const std::string command = std::string(kGnuplotCommand) + " " + script_path;
  std::string program = kGnuplotCommand;
  std::string script = script_path;
  char* argv[] = {program.data(), script.data(), nullptr};
  pid_t pid = 0;
  // posix_spawnp searches PATH as a shell would, and reports a missing program as its result.
  const int spawned = ::posix_spawnp(&pid, kGnuplotCommand, nullptr, nullptr, argv, environ);
  if (spawned != 0) {
    *error = "cannot run '" + command + "': " + std::strerror(spawned) +
             (spawned == ENOENT ? " (is gnuplot installed? Debian: gnuplot-nox)" : "");
    return false;
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) {
      *error = "'" + command + "': waitpid: " + std::strerror(errno);
      return false;
    }
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return true;
  *error = "'" + command + "' " +
           (WIFEXITED(status) ? "exited with " + std::to_string(WEXITSTATUS(status))
                              : "was killed by signal " + std::to_string(WTERMSIG(status)));
  return false;
}

bool CheckFilesWritten(const std::vector<std::string>& files, std::string* error) {
  for (const std::string& f : files) {
    std::error_code ec;
    const auto size = std::filesystem::file_size(f, ec);
    if (ec || size == 0) {
      *error = f + ": not written";
      return false;
    }
  }
  return true;
}

}  // namespace roadrig::report
