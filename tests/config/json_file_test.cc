// config/json_file.h: a summary.json or sweep.json is read as strictly as a scenario: a key given
// twice and a number out of range are refused, naming the file (and the key).

#include "config/json_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "config/config_error.h"

namespace roadrig::config {
namespace {

std::string Write(const std::string& name, const std::string& text) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("roadrig_json_" + name + "_" + std::to_string(::getpid()) + ".json"))
                               .string();
  std::ofstream(path) << text;
  return path;
}

std::string Refusal(const std::string& path) {
  try {
    LoadJsonFile(path);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(JsonFile, AKeyGivenTwiceInOneObjectIsRefusedNamingIt) {
  const std::string path = Write("twice", R"({"a": {"max_roll_deg": 1, "max_roll_deg": 2}})");
  EXPECT_EQ(Refusal(path), path + ": max_roll_deg: given twice in one object");
  std::filesystem::remove(path);
  // The same key in two objects is two keys.
  const std::string ok =
      Write("apart", R"({"a": {"x": 1}, "b": {"x": 2}, "c": [{"x": 3}, {"x": 4}]})");
  EXPECT_EQ(LoadJsonFile(ok)["c"][1]["x"], 4);
  std::filesystem::remove(ok);
}

TEST(JsonFile, ANumberOutOfRangeIsRefusedNamingTheFile) {
  const std::string path = Write("huge", R"({"max_roll_deg": 1e999})");
  const std::string why = Refusal(path);
  EXPECT_EQ(why.rfind(path + ": JSON value refused: ", 0), 0u) << why;
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace roadrig::config
