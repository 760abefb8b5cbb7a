#pragma once
// The log of every roadrig process: one line per event on stderr, through spdlog, written by a
// background thread so that a log call never waits for the terminal, a pipe or a file.
//
//   2026-12-18 01:02:03.456 roadrig plant [run lab1] warning: text
//   2026-12-18 01:02:03.456 roadrig plant [run lab1] text            (info: no level word)
//
// Before Init a process still logs, synchronously, as `roadrig: error: text`, so that an error
// met while parsing the options or loading a file is never lost.
//
// Real time: no call here is real-time safe. spdlog formats the arguments into the message on
// the caller's thread (fmt, with a heap allocation when the text is long) and takes the queue's
// mutex to hand it to the writer thread; only the time stamp, role and level are added by that
// thread. A line below the level costs a comparison only, but the real-time loop of the plant
// must not log at all. Cores (plant/core, road/core, driver/core, monitor/core) never log.

#include <fmt/format.h>
#include <spdlog/common.h>
#include <spdlog/logger.h>

#include <string>
#include <utility>

namespace roadrig::log {

/// How much a process says: every line of its level and above is written.
enum class Level { kTrace, kDebug, kInfo, kWarn, kError, kOff };

/// `level` from one of "trace", "debug", "info", "warn", "error", "off" (the --log-level
/// option). False, with `level` untouched, for any other text.
bool ParseLevel(const std::string& text, Level* level);

/// The name ParseLevel reads back: "trace" ... "off".
const char* LevelName(Level level);

/// The level of the process's log (kInfo before Init).
Level GetLevel();

/// Sets up the process's log: `role` ("plant", "road", "run", ...) names it in every line,
/// lines below `level` are not written, and lines go to stderr through a queue of 8192 lines
/// that a writer thread empties; when the queue is full the oldest line is dropped, so a log
/// call never blocks. Also installs it as spdlog's default logger and makes sure that the
/// lines queued are written when the process returns from main or calls exit() (not on a
/// crash or _exit). Meant to be called once per process, early, before other threads log;
/// calling it again replaces the log (tests do).
void Init(const std::string& role, Level level);

/// Init writing to `sink` instead of stderr (tests install an ostream sink).
void Init(const std::string& role, Level level, spdlog::sink_ptr sink);

/// The run id every line names from now on, as `[run ID]` after the role; empty: none.
/// Lines still queued when it is called may already show it.
void SetRunId(const std::string& run_id);

/// Waits until every line logged before the call is written and the sink flushed (at most 5 s:
/// a stderr that does not drain does not hang the process). Call it before exit; Init also
/// calls it at exit.
void Flush();

namespace internal {
/// The logger the functions below write to (the synchronous one before Init).
spdlog::logger* Current();
}  // namespace internal

/// A line of level trace, debug, info, warn or error: `format` with `args` (fmt syntax, checked
/// at compile time). Formats on the caller's thread: not real-time safe.
template <class... Args>
void Trace(fmt::format_string<Args...> format, Args&&... args) {
  internal::Current()->trace(format, std::forward<Args>(args)...);
}

/// See Trace.
template <class... Args>
void Debug(fmt::format_string<Args...> format, Args&&... args) {
  internal::Current()->debug(format, std::forward<Args>(args)...);
}

/// See Trace.
template <class... Args>
void Info(fmt::format_string<Args...> format, Args&&... args) {
  internal::Current()->info(format, std::forward<Args>(args)...);
}

/// See Trace.
template <class... Args>
void Warn(fmt::format_string<Args...> format, Args&&... args) {
  internal::Current()->warn(format, std::forward<Args>(args)...);
}

/// See Trace.
template <class... Args>
void Error(fmt::format_string<Args...> format, Args&&... args) {
  internal::Current()->error(format, std::forward<Args>(args)...);
}

}  // namespace roadrig::log
