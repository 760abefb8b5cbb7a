#pragma once
// Runs gnuplot as a child process on a script file: the process edge of `roadrig plot` and
// `roadrig report` (their scripts are written by report/trace_plot.cc and report/paper_report.cc).

#include <string>
#include <vector>

namespace roadrig::report {

/// The command run: `gnuplot SCRIPT`, found on PATH.
inline constexpr const char* kGnuplotCommand = "gnuplot";

/// Runs `gnuplot script_path` and waits for it; gnuplot's own messages go to our standard error.
/// False with `error` naming the command when gnuplot cannot be started (not installed) or exits
/// with a failure or a signal.
bool RunGnuplot(const std::string& script_path, std::string* error);

/// True when every file exists and is not empty; else false with `error` naming the first one
/// that is missing.
bool CheckFilesWritten(const std::vector<std::string>& files, std::string* error);

}  // namespace roadrig::report
