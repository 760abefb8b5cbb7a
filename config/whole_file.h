#pragma once
// Writing a file of a run's results whole or not at all (summary.json, status.json,
// failure.json, the results tables, JUnit files; docs/cli.md, "Files and their limits"): the
// text goes to a temporary file beside it, which is renamed over the file only once every byte
// is written, so that a full disk or a process that dies mid-write never leaves a part of a file
// where a reader expects a whole one.

#include <string>
#include <string_view>

namespace roadrig::config {

/// Writes `text` to `path` whole: to `path` + ".tmp-PID", then renamed over `path` (same folder,
/// same file system: atomic). False with `error` naming the file and why ("cannot write
/// out/summary.json: No space left on device"); the temporary file is removed and `path` keeps
/// what it had.
bool WriteWholeFile(const std::string& path, std::string_view text, std::string* error);

}  // namespace roadrig::config
