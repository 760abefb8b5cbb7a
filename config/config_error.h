#pragma once
// The one error type of configuration loading: names the file, the key and the reason.

#include <stdexcept>
#include <string>

namespace roadrig::config {

/// A configuration file (or override) that cannot be used. `what()` reads
/// "FILE: KEY: REASON" (or "FILE: REASON" when no key applies). The CLI maps it to exit code 2.
class ConfigError : public std::runtime_error {
 public:
  ConfigError(std::string file, std::string key, std::string reason)
      : std::runtime_error(Format(file, key, reason)),
        file_(std::move(file)),
        key_(std::move(key)),
        reason_(std::move(reason)) {}

  const std::string& file() const { return file_; }
  const std::string& key() const { return key_; }
  const std::string& reason() const { return reason_; }

 private:
  static std::string Format(const std::string& file, const std::string& key,
                            const std::string& reason) {
    return key.empty() ? file + ": " + reason : file + ": " + key + ": " + reason;
  }
  std::string file_;
  std::string key_;
  std::string reason_;
};

}  // namespace roadrig::config
