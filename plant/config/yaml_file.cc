#include "plant/config/yaml_file.h"

#include <fstream>
#include <sstream>

#include "plant/config/config_error.h"

namespace roadrig::config {

YAML::Node LoadYamlFile(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw ConfigError(path, "", "cannot open the file");
  std::stringstream text;
  text << file.rdbuf();
  try {
    return YAML::Load(text.str());
  } catch (const YAML::Exception& e) {
    throw ConfigError(path, "", std::string("YAML syntax error: ") + e.what());
  }
}

}  // namespace roadrig::config
