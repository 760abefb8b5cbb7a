#include "config/json_file.h"

#include <set>
#include <vector>

#include "config/config_error.h"
#include "config/text_file.h"

namespace roadrig::config {

nlohmann::json LoadJsonFile(const std::string& path) {
  const std::string text = ReadTextFile(path, kJsonFileLimit, "a JSON file");
  // The keys of every object open, to refuse one given twice (nlohmann keeps the last silently).
  std::vector<std::set<std::string>> keys;
  const nlohmann::json::parser_callback_t strict =
      [&](int /*depth*/, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
        using Event = nlohmann::json::parse_event_t;
        if (event == Event::object_start) keys.emplace_back();
        if (event == Event::object_end && !keys.empty()) keys.pop_back();
        if (event == Event::key && !keys.empty() &&
            !keys.back().insert(parsed.get<std::string>()).second) {
          throw ConfigError(path, parsed.get<std::string>(), "given twice in one object");
        }
        return true;
      };
  try {
    return nlohmann::json::parse(text, strict);
  } catch (const nlohmann::json::parse_error& e) {
    throw ConfigError(path, "", std::string("JSON syntax error: ") + e.what());
  } catch (const nlohmann::json::exception& e) {  // a number out of range (1e999), ...
    throw ConfigError(path, "", std::string("JSON value refused: ") + e.what());
  }
}

}  // namespace roadrig::config
