#include "config/json_file.h"

#include "config/config_error.h"
#include "config/text_file.h"

namespace roadrig::config {

nlohmann::json LoadJsonFile(const std::string& path) {
  const std::string text = ReadTextFile(path, kJsonFileLimit, "a JSON file");
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw ConfigError(path, "", std::string("JSON syntax error: ") + e.what());
  }
}

}  // namespace roadrig::config
