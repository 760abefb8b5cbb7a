#include "config/yaml_file.h"

#include <map>

#include "config/config_error.h"
#include "config/text_file.h"

namespace roadrig::config {

void RefuseDuplicateKeys(const YAML::Node& node, const std::string& file,
                         const std::string& prefix) {
  if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) {
      RefuseDuplicateKeys(node[i], file, prefix + "[" + std::to_string(i) + "]");
    }
    return;
  }
  if (!node.IsMap()) return;
  std::map<std::string, int> lines;  // key -> its first line (1-based)
  for (auto it = node.begin(); it != node.end(); ++it) {
    const int line = it->first.Mark().line + 1;
    if (!it->first.IsScalar()) {
      // "? a: b" makes a mapping the key: every reader of the project takes keys as text.
      throw ConfigError(file, prefix,
                        "line " + std::to_string(line) +
                            ": a key that is not plain text (a '?' "
                            "complex key)");
    }
    const std::string key = it->first.Scalar();
    const std::string dotted = prefix.empty() ? key : prefix + "." + key;
    const auto [first, fresh] = lines.emplace(key, line);
    if (!fresh) {
      // yaml-cpp would keep the first value silently: a second one is a mistake either way.
      throw ConfigError(file, dotted,
                        "given twice (lines " + std::to_string(first->second) + " and " +
                            std::to_string(line) + ")");
    }
    RefuseDuplicateKeys(it->second, file, dotted);
  }
}

YAML::Node LoadYamlFile(const std::string& path) {
  const std::string text = ReadTextFile(path, kYamlFileLimit, "a scenario or vehicle file");
  YAML::Node node;
  try {
    node = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(path, "", std::string("YAML syntax error: ") + e.what());
  }
  RefuseDuplicateKeys(node, path, "");
  return node;
}

}  // namespace roadrig::config
