#pragma once
// Reading a YAML configuration file, with the errors of config::ConfigError.

#include <yaml-cpp/yaml.h>

#include <string>

namespace roadrig::config {

/// Parses the YAML file at `path`. Throws ConfigError naming the file when it is not a regular
/// file within kYamlFileLimit (config/text_file.h), is not valid YAML ("YAML syntax error:
/// ...", with line and column), or gives one key twice in a mapping ("KEY: given twice (lines A
/// and B)").
YAML::Node LoadYamlFile(const std::string& path);

/// Throws ConfigError(file, dotted key, "given twice (lines A and B)") for the first key that a
/// mapping of `node` (at any depth) repeats; `prefix`: the dotted key of `node` itself.
void RefuseDuplicateKeys(const YAML::Node& node, const std::string& file,
                         const std::string& prefix);

}  // namespace roadrig::config
