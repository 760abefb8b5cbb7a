#pragma once
// Reading a JSON file the project wrote (summary.json, sweep.json), with the errors of
// config::ConfigError.

#include <nlohmann/json.hpp>
#include <string>

namespace roadrig::config {

/// Parses the JSON file at `path`, as strictly as a scenario is read. Throws ConfigError naming
/// the file when it does not exist ("no such file"), cannot be read ("cannot open the file"), is
/// not valid JSON ("JSON syntax error: ...", with the byte, line and column), gives a key twice
/// in one object (naming the key) or a number out of range ("1e999").
nlohmann::json LoadJsonFile(const std::string& path);

}  // namespace roadrig::config
