// The scenario parser against mutated files, none of which may crash it: every paper scenario
// mutated a fixed number of times with a fixed seed (line deleted, doubled or cut, a number
// replaced by an edge case, a byte changed, a YAML token put in), each loaded as `roadrig run`
// loads it. A file is read or refused with config::ConfigError (exit 2, named); any other
// exception is a failure, and its input is kept under the build tree to be added to
// tests/scenario/fuzz_regressions/, whose files are loaded the same way.
// ROADRIG_FUZZ_CASES=N runs N mutations per scenario instead of the CI budget.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "config/config_error.h"
#include "scenario/scenario.h"
#include "tests/support/test_support.h"

namespace roadrig::scenario {
namespace {

namespace fs = std::filesystem;

std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Loads `file` as roadrig run does: empty when it was read or refused with a named error, else
// what went wrong.
std::string Outcome(const std::string& file) {
  try {
    LoadScenario(file);
  } catch (const config::ConfigError&) {
  } catch (const std::exception& e) {
    return std::string("an exception that is not a named refusal: ") + e.what();
  } catch (...) {
    return "an exception of unknown type";
  }
  return "";
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string Join(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& l : lines) text += l + "\n";
  return text;
}

// One mutation of `text`.
std::string Mutate(const std::string& text, std::mt19937_64* random) {
  static const std::vector<std::string> kNumbers = {"-1",
                                                    "0",
                                                    "-0",
                                                    "1e308",
                                                    "1e999",
                                                    "nan",
                                                    ".nan",
                                                    "inf",
                                                    "-.inf",
                                                    "1e-320",
                                                    "0x10",
                                                    ".5e",
                                                    "99999999999999999999",
                                                    "",
                                                    "1e7",
                                                    "1e-9",
                                                    "true",
                                                    "[1, 2]",
                                                    "{a: 1}",
                                                    "~"};
  static const std::vector<std::string> kTokens = {
      "{", "}",         "[",   "]",   "- ",     ": ", "\t", "&a ", "*a", "!!binary ", "\"",
      "'", "%YAML 1.2", "---", "...", "<<: *a", "? ", "|",  ">",   "#",  "\\x00",     "\xff\xfe"};
  const auto pick = [&](std::size_t n) {
    return static_cast<std::size_t>((*random)() % std::max<std::size_t>(n, 1));
  };
  std::vector<std::string> lines = Lines(text);
  if (lines.empty()) return text;
  const std::size_t at = pick(lines.size());
  switch (pick(6)) {
    case 0:  // a line deleted
      lines.erase(lines.begin() + static_cast<std::ptrdiff_t>(at));
      return Join(lines);
    case 1:  // a line doubled (a key given twice, most often)
      lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(at), lines[at]);
      return Join(lines);
    case 2: {  // the value of a line replaced by an edge case
      const std::size_t colon = lines[at].find(": ");
      if (colon == std::string::npos) return Join(lines);
      lines[at] = lines[at].substr(0, colon + 2) + kNumbers[pick(kNumbers.size())];
      return Join(lines);
    }
    case 3: {  // a byte changed to any byte
      std::string t = text;
      t[pick(t.size())] = static_cast<char>(pick(256));
      return t;
    }
    case 4: {  // a YAML token put in
      std::string t = text;
      t.insert(pick(t.size() + 1), kTokens[pick(kTokens.size())]);
      return t;
    }
    default:  // cut short
      return text.substr(0, pick(text.size()));
  }
}

TEST(ScenarioFuzz, MutatedPaperScenariosAreReadOrRefusedNamed) {
  const char* env = std::getenv("ROADRIG_FUZZ_CASES");
  const int per_scenario = env != nullptr ? std::atoi(env) : 1000;
  const std::string dir =
      testing::SourcePath("build-test-scenarios/fuzz_" + std::to_string(::getpid()));
  const std::string failures = fs::current_path().string() + "/fuzz_failures";
  fs::create_directories(dir);
  std::mt19937_64 random(20261220);
  int failed = 0;
  int cases = 0;
  for (const std::string name : {"step", "lc", "dlc", "pit", "random_B", "random_C", "none"}) {
    std::string text = Slurp(testing::SourcePath("scenarios/paper/" + name + ".yaml"));
    // The vehicle by absolute path: the mutated file lives elsewhere.
    const std::string rel = "vehicle: ../vehicles/";
    const std::size_t v = text.find(rel);
    ASSERT_NE(v, std::string::npos) << name;
    text.replace(v, rel.size(), "vehicle: " + testing::SourcePath("scenarios/vehicles") + "/");
    for (int i = 0; i < per_scenario; ++i, ++cases) {
      std::string mutated = Mutate(text, &random);
      if (random() % 3 == 0) mutated = Mutate(mutated, &random);  // sometimes two at once
      const std::string file = dir + "/" + name + "_" + std::to_string(i) + ".yaml";
      std::ofstream(file, std::ios::binary) << mutated;
      const std::string what = Outcome(file);
      if (!what.empty()) {
        ++failed;
        fs::create_directories(failures);
        fs::copy_file(file, failures + "/" + fs::path(file).filename().string(),
                      fs::copy_options::overwrite_existing);
        ADD_FAILURE() << file << ": " << what << " (kept in " << failures << ")";
      }
      fs::remove(file);
    }
  }
  fs::remove_all(dir);
  EXPECT_EQ(failed, 0) << "of " << cases << " mutated scenarios";
  EXPECT_EQ(cases, 7 * per_scenario);
}

TEST(ScenarioFuzz, TheKeptRegressionCasesAreReadOrRefusedNamed) {
  int files = 0;
  for (const auto& e :
       fs::directory_iterator(testing::SourcePath("tests/scenario/fuzz_regressions"))) {
    if (e.path().extension() != ".yaml") continue;
    ++files;
    EXPECT_EQ(Outcome(e.path().string()), "") << e.path();
  }
  EXPECT_GE(files, 4);
}

}  // namespace
}  // namespace roadrig::scenario
