#pragma once
// Reading a YAML configuration file, with the errors of config::ConfigError.

#include <yaml-cpp/yaml.h>

#include <string>

namespace roadrig::config {

/// Parses the YAML file at `path`. Throws ConfigError naming the file when it cannot be opened
/// ("cannot open the file") or is not valid YAML ("YAML syntax error: ...", with line and column).
YAML::Node LoadYamlFile(const std::string& path);

}  // namespace roadrig::config
