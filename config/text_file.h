#pragma once
// Reading a whole configuration or data file, bounded: only a regular file is read (a device such
// as /dev/zero, a FIFO or a folder never is), and one larger than its limit is refused before
// its contents are (docs/cli.md, "Files and their limits").

#include <cstdint>
#include <string>

namespace roadrig::config {

/// The limits, by kind of file.
inline constexpr std::uintmax_t kYamlFileLimit = std::uintmax_t{4} << 20;   ///< 4 MiB
inline constexpr std::uintmax_t kCsvFileLimit = std::uintmax_t{1} << 30;    ///< 1 GiB
inline constexpr std::uintmax_t kJsonFileLimit = std::uintmax_t{64} << 20;  ///< 64 MiB
/// A recording replayed (trace.csv, inputs.csv: about 0.9 GB per hour at 1 kHz).
inline constexpr std::uintmax_t kRecordingFileLimit = std::uintmax_t{16} << 30;  ///< 16 GiB

/// Throws ConfigError naming `path` unless it is a regular file of at most `limit` bytes
/// ("no such file", "not a regular file (a device, FIFO or folder)", "N bytes, more than the
/// limit of L for WHAT"). `what`: "a scenario or vehicle file", "a CSV file", ...
void CheckReadableFile(const std::string& path, std::uintmax_t limit, const char* what);

/// CheckReadableFile, then the whole file (read up to the limit: a file that grows meanwhile is
/// refused the same way).
std::string ReadTextFile(const std::string& path, std::uintmax_t limit, const char* what);

}  // namespace roadrig::config
