#pragma once
// The one error type of configuration loading: names the file, the key and the reason.

#include <stdexcept>
#include <string>

namespace roadrig::config {

/// A configuration file (or override) that cannot be used. `what()` reads
/// "FILE: KEY: REASON" (or "FILE: REASON" when no key applies), with " (line N)" after the
/// reason when the error has the line of the file that holds the key. The CLI maps it to exit
/// code 2.
class ConfigError : public std::runtime_error {
 public:
  /// `line`: 1-based, the line in `file` the key is written on; 0 when there is none (a value
  /// given by an override, a file that is not YAML).
  ConfigError(std::string file, std::string key, std::string reason, int line = 0)
      : std::runtime_error(Format(file, key, reason, line)),
        file_(std::move(file)),
        key_(std::move(key)),
        reason_(std::move(reason)),
        line_(line) {}

  const std::string& file() const { return file_; }
  const std::string& key() const { return key_; }
  /// The reason, without the line.
  const std::string& reason() const { return reason_; }
  /// The line of the key in file(), 1-based; 0 when the error has none.
  int line() const { return line_; }

 private:
  static std::string Format(const std::string& file, const std::string& key,
                            const std::string& reason, int line) {
    const std::string said = line > 0 ? reason + " (line " + std::to_string(line) + ")" : reason;
    return key.empty() ? file + ": " + said : file + ": " + key + ": " + said;
  }
  std::string file_;
  std::string key_;
  std::string reason_;
  int line_ = 0;
};

}  // namespace roadrig::config
