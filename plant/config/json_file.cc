#include "plant/config/json_file.h"

#include <filesystem>
#include <fstream>

#include "plant/config/config_error.h"

namespace roadrig::config {

nlohmann::json LoadJsonFile(const std::string& path) {
  if (!std::filesystem::exists(path)) throw ConfigError(path, "", "no such file");
  std::ifstream file(path, std::ios::binary);
  if (!file) throw ConfigError(path, "", "cannot open the file");
  try {
    return nlohmann::json::parse(file);
  } catch (const nlohmann::json::parse_error& e) {
    throw ConfigError(path, "", std::string("JSON syntax error: ") + e.what());
  }
}

}  // namespace roadrig::config
