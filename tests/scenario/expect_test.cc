// The expect block of a scenario (scenario/expect.h): parsed with its errors named, kept out of
// the parameter hash, judged on a recording's facts, written as JUnit XML.

#include "scenario/expect.h"

#include <gtest/gtest.h>

#include <string>

#include "config/config_error.h"
#include "scenario/scenario.h"
#include "sim/run.h"
#include "tests/support/test_support.h"

namespace roadrig::scenario {
namespace {

using config::ConfigError;

const std::string kClosedLoop = testing::SourcePath("scenarios/dlc_closed_loop_60kph.yaml");
const std::string kStep = testing::SourcePath("scenarios/paper/step.yaml");

// The key and reason of the ConfigError that loading `file` with `overrides` throws.
std::string ErrorOf(const std::string& file, const std::vector<std::string>& overrides) {
  try {
    LoadScenario(file, overrides);
  } catch (const ConfigError& e) {
    return e.key() + ": " + e.reason();
  }
  return "(no error)";
}

TEST(Expect, IsNotPartOfTheResolvedScenarioNorOfItsHash) {
  const Scenario plain = LoadScenario(kClosedLoop);
  const Scenario expecting = LoadScenario(
      kClosedLoop, {"expect={max_ay_m_per_s2: {max: 6}, lane_kept: true, held_steps: {max: 0}}"});
  EXPECT_TRUE(plain.expect.empty());
  ASSERT_EQ(expecting.expect.items.size(), 3u);
  EXPECT_FALSE(expecting.resolved["expect"]);
  EXPECT_EQ(Sha256Hex(CanonicalJson(expecting.resolved)), Sha256Hex(CanonicalJson(plain.resolved)));
  // summary.json records the block beside the scenario, and is otherwise the same.
  const plant::Metrics m{};
  const std::string with = sim::SummaryJson(expecting, m, "");
  const std::string without = sim::SummaryJson(plain, m, "");
  EXPECT_NE(with.find("\"expect\": {"), std::string::npos) << with;
  auto a = nlohmann::json::parse(with);
  a.erase("expect");
  EXPECT_EQ(a.dump(), nlohmann::json::parse(without).dump());
}

TEST(Expect, RefusesWhatItCannotJudgeNamingTheKey) {
  EXPECT_EQ(
      ErrorOf(kClosedLoop, {"expect={max_ayy: {max: 6}}"}).rfind("expect.max_ayy: unknown", 0), 0u);
  EXPECT_EQ(ErrorOf(kClosedLoop, {"expect={max_ay_m_per_s2: {max: 6, maxx: 7}}"}),
            "expect.max_ay_m_per_s2.maxx: unknown key");
  EXPECT_EQ(ErrorOf(kClosedLoop, {"expect={max_ay_m_per_s2: {max: six}}"}),
            "expect.max_ay_m_per_s2.max: expected a number");
  EXPECT_EQ(ErrorOf(kClosedLoop, {"expect={max_ay_m_per_s2: 6}"}),
            "expect.max_ay_m_per_s2: expected {min: A}, {max: B} or both");
  EXPECT_EQ(ErrorOf(kClosedLoop, {"expect={min_fz_n: {min: 2, max: 1}}"}),
            "expect.min_fz_n: min 2.0 is above max 1.0");
  EXPECT_EQ(ErrorOf(kClosedLoop, {"expect={lane_kept: yes please}"}),
            "expect.lane_kept: expected true or false");
  EXPECT_EQ(ErrorOf(kStep, {"expect={lane_kept: true}"}).rfind("expect.lane_kept: needs the", 0),
            0u);
  EXPECT_EQ(ErrorOf(kStep, {"expect={}"}), "expect: no expectation in it");
  EXPECT_EQ(ErrorOf(kStep, {"expect=[1]"}), "expect: expected a mapping of expectations");
}

TEST(Expect, JudgesEachExpectationWithItsValue) {
  std::string key, reason;
  const auto e = ParseExpectations(
      nlohmann::ordered_json::parse(R"({"max_ay_m_per_s2": {"max": 6}, "min_fz_n": {"min": 2000},
        "lane_kept": true, "recording_complete": true, "deadline_misses": {"max": 0},
        "held_steps": {"max": 3}})"),
      true, &key, &reason);
  ASSERT_TRUE(e) << key << ": " << reason;
  RecordingFacts f;
  f.summary = nlohmann::json::parse(R"({"metrics": {"max_ay_m_per_s2": 5.5, "min_fz_n": 1521.5},
      "trace_csv_sha256": "abc", "recording": {"complete": true},
      "plant": {"deadline_misses": 2, "inputs": {"road": {"held": 1}, "driver": {"held": 2}}}})");
  f.trace_sha256 = "abc";
  f.worst_gate_m = -0.25;
  const std::vector<Outcome> o = Judge(*e, f);
  ASSERT_EQ(o.size(), 6u);
  EXPECT_EQ(o[0].name, "max_ay_m_per_s2");
  EXPECT_TRUE(o[0].passed);
  EXPECT_EQ(o[0].value, "5.5");
  EXPECT_EQ(o[0].expected, "at most 6.0");
  EXPECT_FALSE(o[1].passed);  // min_fz_n 1521.5 < 2000
  EXPECT_EQ(o[1].value, "1521.5");
  EXPECT_TRUE(o[2].passed);   // inside the gates by 0.25 m
  EXPECT_TRUE(o[3].passed);   // complete, and trace.csv is the recorded one
  EXPECT_FALSE(o[4].passed);  // 2 deadline misses
  EXPECT_EQ(o[4].value, "2");
  EXPECT_EQ(o[4].expected, "at most 0");
  EXPECT_TRUE(o[5].passed);  // 1 + 2 held steps <= 3
  EXPECT_EQ(o[5].value, "3");

  f.worst_gate_m = 0.01;   // a corner 1 cm outside a gate
  f.trace_sha256 = "abd";  // trace.csv changed after the run
  f.summary["metrics"]["max_ay_m_per_s2"] = 6.000000000000001;
  const std::vector<Outcome> p = Judge(*e, f);
  EXPECT_FALSE(p[0].passed);
  EXPECT_EQ(p[0].value, "6.000000000000001");
  EXPECT_FALSE(p[2].passed);
  EXPECT_FALSE(p[3].passed);
  f.trace_sha256 = "abc";
  f.summary["recording"]["complete"] = false;  // steps missing
  EXPECT_FALSE(Judge(*e, f)[3].passed);
  f.summary["metrics"]["max_ay_m_per_s2"] = nullptr;  // not finite: never within a bound
  EXPECT_FALSE(Judge(*e, f)[0].passed);
}

TEST(Expect, InProcessRunsHaveNoMissesNorHeldSteps) {
  std::string key, reason;
  const auto e = ParseExpectations(
      nlohmann::ordered_json::parse(R"({"deadline_misses": {"max": 0}, "held_steps": {"max": 0},
        "recording_complete": true})"),
      false, &key, &reason);
  ASSERT_TRUE(e);
  RecordingFacts f;
  f.summary = nlohmann::json::parse(R"({"metrics": {}, "trace_csv_sha256": "abc"})");
  f.trace_sha256 = "abc";
  for (const Outcome& o : Judge(*e, f)) EXPECT_TRUE(o.passed) << o.name << " " << o.value;
}

TEST(Expect, TheMetricsAreTheSummarysOwn) {
  std::vector<std::string> names;
  for (const auto& [name, value] : sim::MetricRows(plant::Metrics{})) names.push_back(name);
  EXPECT_EQ(ExpectableMetrics(), names);
}

TEST(Expect, JunitHasOneTestCasePerExpectationAndEscapes) {
  const std::vector<Outcome> o = {{"max_ay_m_per_s2", true, "5.5", "at most 6.0"},
                                  {"lane_kept", false, "false (a <corner> & more)", "true"}};
  const std::string xml = JunitXml("roadrig.dlc", o);
  EXPECT_NE(xml.find("<testsuite name=\"roadrig.dlc\" tests=\"2\" failures=\"1\""),
            std::string::npos)
      << xml;
  EXPECT_NE(xml.find("<testcase classname=\"roadrig.dlc\" name=\"max_ay_m_per_s2\"/>"),
            std::string::npos);
  EXPECT_NE(xml.find("<failure message=\"lane_kept = false (a &lt;corner&gt; &amp; more), "
                     "expected true\">"),
            std::string::npos)
      << xml;
}

}  // namespace
}  // namespace roadrig::scenario
