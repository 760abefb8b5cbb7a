// The monitor's JSON records (monitor/node/records.h): the plant's account, the statuses, the
// failure and the recording, with their keys and values, and text that is always valid JSON.

#include "monitor/node/records.h"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

namespace roadrig::monitor_node {
namespace {

using nlohmann::json;

msg::PlantReport SomeReport() {
  msg::PlantReport r;
  r.clock(msg::kClockRealtime);
  r.on_missing(msg::kOnMissingHold);
  r.max_held_steps(40);
  r.road().late(3);
  r.road().held(2);
  r.road().max_hold(2);
  r.road().late_arrivals(1);
  r.road().duplicates(4);
  r.road().first_held(101);  // step 100, plus one
  r.road().bad()[msg::kBadNan] = 7;
  r.deadline_misses(5);
  r.lateness_p50_us(2.0004);  // written to the nanosecond
  r.lateness_p99_us(7.5);
  r.lateness_max_us(120.25);
  r.lateness_bins()[0] = 10;
  r.lateness_bins()[15] = 1;
  r.compute_p50_us(1.0);
  r.compute_p99_us(2.0);
  r.compute_max_us(3.0);
  r.steps(6001);
  r.hold_starts(1);
  r.events(2);
  r.event()[0].step(10);
  r.event()[0].kind(msg::kEventPeerVanished);
  r.event()[0].role(msg::kRoleDriver);
  r.event()[0].wall_ns(1'000'000'000);
  r.event()[1].step(20);
  r.event()[1].kind(msg::kEventPolicyStop);
  r.event()[1].role(msg::kRoleNone);
  r.event()[1].wall_ns(1'250'000'000);
  return r;
}

TEST(Records, PlantAccountHasTheReportsValues) {
  const json p = json::parse(JsonText(PlantAccountJson(SomeReport())));
  EXPECT_EQ(p["clock"], "realtime");
  EXPECT_EQ(p["input_policy"], json({{"on_missing", "hold"}, {"max_held_steps", 40}}));
  const json& road = p["inputs"]["road"];
  EXPECT_EQ(road["late"], 3);
  EXPECT_EQ(road["held"], 2);
  EXPECT_EQ(road["max_hold_steps"], 2);
  EXPECT_EQ(road["late_arrivals"], 1);
  EXPECT_EQ(road["duplicates"], 4);
  EXPECT_EQ(road["first_held_step"], 100);
  EXPECT_EQ(road["refused"], json({{"nan", 7},
                                   {"inf", 0},
                                   {"range", 0},
                                   {"past", 0},
                                   {"future", 0},
                                   {"run_id", 0},
                                   {"foreign", 0}}));
  EXPECT_TRUE(p["inputs"]["driver"]["first_held_step"].is_null());  // none held
  EXPECT_EQ(p["steps"], 6001);
  EXPECT_EQ(p["deadline_misses"], 5);
  EXPECT_EQ(p["lateness_us"]["p50"].get<double>(), 2.0);  // %.3f of 2.0004
  EXPECT_EQ(p["lateness_us"]["p99"].get<double>(), 7.5);
  EXPECT_EQ(p["lateness_us"]["max"].get<double>(), 120.25);
  EXPECT_EQ(p["lateness_us"]["histogram"]["<1"], 10);
  EXPECT_EQ(p["lateness_us"]["histogram"][">=1000000"], 1);
  EXPECT_EQ(p["lateness_us"]["histogram"].size(), 16u);
  EXPECT_EQ(p["step_compute_us"]["max"].get<double>(), 3.0);
  EXPECT_EQ(p["hold_starts"], 1);
  EXPECT_EQ(p["events_total"], 2);
  ASSERT_EQ(p["events"].size(), 2u);
  EXPECT_EQ(p["events"][0],
            json({{"step", 10}, {"kind", "peer_vanished"}, {"peer", "driver"}, {"after_s", 0.0}}));
  EXPECT_EQ(p["events"][1]["kind"], "policy_stop");
  EXPECT_EQ(p["events"][1]["peer"], "");
  EXPECT_EQ(p["events"][1]["after_s"].get<double>(), 0.25);
  // The keys in the order they are written, the same in every summary.json.
  const nlohmann::ordered_json ordered = PlantAccountJson(SomeReport());
  std::vector<std::string> keys;
  for (const auto& [key, value] : ordered.items()) keys.push_back(key);
  EXPECT_EQ(keys, (std::vector<std::string>{"clock", "input_policy", "inputs", "steps",
                                            "deadline_misses", "lateness_us", "step_compute_us",
                                            "hold_starts", "events_total", "events"}));
  // The histogram's keys (node::ReportBinLabel of the report's bin edges), in their order.
  std::vector<std::string> bins;
  for (const auto& [key, value] : ordered["lateness_us"]["histogram"].items()) bins.push_back(key);
  EXPECT_EQ(bins, (std::vector<std::string>{"<1", "<2", "<5", "<10", "<20", "<50", "<100", "<200",
                                            "<500", "<1000", "<2000", "<5000", "<10000", "<100000",
                                            "<1000000", ">=1000000"}));
  // The refused kinds' keys (node::BadKindName), in the order of msg::kBad*.
  std::vector<std::string> kinds;
  for (const auto& [key, value] : ordered["inputs"]["road"]["refused"].items()) {
    kinds.push_back(key);
  }
  EXPECT_EQ(kinds, (std::vector<std::string>{"nan", "inf", "range", "past", "future", "run_id",
                                             "foreign"}));
}

// The road and driver topics complete: every step integrated its own sample of each, from the
// plant's account. A hold or a refusal of either makes them incomplete; duplicates and late
// arrivals after a hold do not count on their own (a hand-over of drivers sends both).
TEST(Records, AReportFieldBeyondItsEnumIsNamedNotWritten) {
  // The plant may be another program's: an enum field holds whatever 32 bits it sent.
  EXPECT_EQ(InvalidReport(SomeReport()), "");
  msg::PlantReport r = SomeReport();
  r.clock(static_cast<msg::Clock>(7));
  EXPECT_EQ(InvalidReport(r), "PlantReport.clock 7 is not a clock");
  r = SomeReport();
  r.on_missing(msg::kOnMissingUnset);
  EXPECT_EQ(InvalidReport(r), "PlantReport.on_missing 0 is not an input policy");
  r = SomeReport();
  r.event()[1].role(static_cast<msg::Role>(9));
  EXPECT_EQ(InvalidReport(r), "PlantReport.event[1].role 9 is not a role");
  r.events(1);  // only the events the report holds are read
  EXPECT_EQ(InvalidReport(r), "");
  r = SomeReport();
  r.event()[0].kind(msg::kEventNone);
  EXPECT_EQ(InvalidReport(r), "PlantReport.event[0].kind 0 is not a run event");
  r = SomeReport();
  r.source_count(1);
  r.sources()[0].role(msg::kRoleRoad);
  r.sources()[0].inputs_source(static_cast<msg::SourceKind>(3));
  EXPECT_EQ(InvalidReport(r), "PlantReport.sources[0].inputs_source 3 is not a source");
  r.sources()[0].role(msg::kRoleNone);
  EXPECT_EQ(InvalidReport(r), "PlantReport.sources[0].role 0 is not a role");
}

TEST(Records, AStatusOfNoRoleIsNamed) {
  msg::ProcessStatus s;
  s.header().source_id(msg::kRoleMonitor);
  EXPECT_EQ(InvalidStatus(s), "");
  s.header().source_id(static_cast<msg::Role>(5));
  EXPECT_EQ(InvalidStatus(s), "ProcessStatus.header.source_id 5 is not a role");
}

TEST(Records, InputTopicsCompleteFromThePlantsAccount) {
  msg::PlantReport clean;
  clean.road().duplicates(3);
  clean.driver().late_arrivals(0);
  EXPECT_TRUE(InputTopicsComplete(clean));
  msg::PlantReport held = clean;
  held.driver().held(1);
  EXPECT_FALSE(InputTopicsComplete(held));
  msg::PlantReport refused = clean;
  refused.road().bad()[msg::kBadNan] = 1;
  EXPECT_FALSE(InputTopicsComplete(refused));
  EXPECT_FALSE(InputTopicsComplete(SomeReport()));
}

TEST(Records, RoundedMicrosecondsReadsAsPercent3f) {
  for (const double us : {0.0, 1.0005, 2.0004, 123.4567, 1e-4, 99999.9995, -0.0}) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3f", us);
    EXPECT_EQ(RoundedMicroseconds(us), std::strtod(text, nullptr)) << us;
    EXPECT_EQ(json::parse(json(RoundedMicroseconds(us)).dump()).get<double>(),
              std::strtod(text, nullptr));
  }
  EXPECT_TRUE(json::parse(json(RoundedMicroseconds(std::numeric_limits<double>::infinity())).dump())
                  .is_null());
}

TEST(Records, StatusesByRoleName) {
  std::map<msg::Role, msg::ProcessStatus> heard;
  heard[msg::kRolePlant].state(4);
  heard[msg::kRolePlant].steps_done(6001);
  heard[msg::kRolePlant].step_compute_p99_us(7.0);
  heard[msg::kRolePlant].bad_samples(2);
  heard[msg::kRoleMonitor].state(5);
  const nlohmann::ordered_json s = StatusesJson(heard);
  const json back = json::parse(JsonText(s));
  EXPECT_EQ(back["processes"]["plant"]["state"], "done");
  EXPECT_EQ(back["processes"]["plant"]["steps_done"], 6001);
  EXPECT_EQ(back["processes"]["plant"]["step_compute_us"]["p99"].get<double>(), 7.0);
  EXPECT_EQ(back["processes"]["plant"]["refused_samples"], 2);
  EXPECT_EQ(back["processes"]["monitor"]["state"], "failed");
  EXPECT_EQ(s["processes"].begin().key(), "plant");  // in the order of the roles
}

// A quote, a backslash, a control character and invalid UTF-8: valid JSON that reads back as
// the same text (the invalid bytes as U+FFFD).
TEST(Records, AnyErrorTextIsValidJson) {
  const std::string error = std::string("a \"quoted\" C:\\path\x01\n\t and \xff\xfe") + "end";
  const std::string text = JsonText(FailureJson(error, nullptr, "trace.csv"));
  const json back = json::parse(text);
  EXPECT_EQ(back["error"],
            std::string("a \"quoted\" C:\\path\x01\n\t and \xef\xbf\xbd\xef\xbf\xbd") + "end");
  EXPECT_TRUE(back["plant"].is_null());
  EXPECT_EQ(back["trace_file"], "trace.csv");
  EXPECT_EQ(text.back(), '\n');
  const std::string valid = "a \"quoted\" C:\\path\x01\n\t";
  EXPECT_EQ(json::parse(JsonText(FailureJson(valid, nullptr, "")))["error"], valid);

  const msg::PlantReport report = SomeReport();
  const json with_plant = json::parse(JsonText(FailureJson("stopped", &report, "")));
  EXPECT_EQ(with_plant["plant"]["clock"], "realtime");
}

TEST(Records, RecordingOfTheTopics) {
  monitor::StepStream state;
  for (std::uint64_t k = 0; k <= 10; ++k) {
    if (k != 4) state.Feed(k);
  }
  state.Finish(10);
  monitor::StepStream road;
  for (std::uint64_t k = 0; k <= 10; ++k) road.Feed(k);
  road.Finish(10);
  node::DurationHistogram latency;
  latency.Add(std::chrono::microseconds(3));
  RecordingInfo r;
  r.complete = state.complete();
  r.input_topics_complete = false;
  r.joined_at_step = 0;
  r.trace_file = "trace.csv";
  r.inputs_file = "inputs.csv";
  r.topics = {{"state", &state, &latency, 0}, {"road", &road, &latency, 2}};
  r.driver_owners = {{0, 10, 0}, {50, 20, 1}};
  r.sources = {{"roadrig driver", "roadrig", "0.1.0+abc", msg::kRoleDriver, true},
               {"my controller", "ACME", "2.1", msg::kRoleDriver, false},
               {"roadrig road", "roadrig", "0.1.0+abc", msg::kRoleRoad, true}};
  r.last_step = 100;
  const json back = json::parse(JsonText(RecordingJson(r)));
  EXPECT_EQ(back["complete"], false);
  EXPECT_EQ(back["input_topics_complete"], false);
  EXPECT_EQ(back["joined_at_step"], 0);
  EXPECT_EQ(back["trace_file"], "trace.csv");
  EXPECT_EQ(back["inputs_file"], "inputs.csv");
  EXPECT_EQ(back["topics"]["state"]["samples"], 10);
  EXPECT_EQ(back["topics"]["state"]["missing_steps"], 1);
  EXPECT_EQ(back["topics"]["state"]["gaps"], 1);
  ASSERT_EQ(back["topics"]["state"]["problems"].size(), 1u);
  EXPECT_EQ(back["topics"]["state"]["latency_us"]["max"].get<double>(), 3.0);
  EXPECT_EQ(back["topics"]["road"]["problems"],
            json::array({"2 samples of steps after the run's last"}));
  // Who steered each stretch, from and to which step, and where the inputs came from.
  const json scripted = {{"name", "roadrig driver"},
                         {"vendor", "roadrig"},
                         {"version", "0.1.0+abc"},
                         {"source", "scenario"}};
  const json theirs = {
      {"name", "my controller"}, {"vendor", "ACME"}, {"version", "2.1"}, {"source", "external"}};
  EXPECT_EQ(
      back["driver_owners"],
      json::array({{{"from_step", 0}, {"to_step", 49}, {"strength", 10}, {"driver", scripted}},
                   {{"from_step", 50}, {"to_step", 100}, {"strength", 20}, {"driver", theirs}}}));
  EXPECT_EQ(back["steering_source"], "mixed");
  EXPECT_EQ(back["road_source"], "scenario");
  EXPECT_EQ(back["road"], json::array({{{"name", "roadrig road"},
                                        {"vendor", "roadrig"},
                                        {"version", "0.1.0+abc"},
                                        {"source", "scenario"}}}));
  r.driver_owners = {{0, 20, 1}};
  EXPECT_EQ(json::parse(JsonText(RecordingJson(r)))["steering_source"], "external");
  EXPECT_FALSE(back.contains("driver_owner_changes"));  // only when the list is cut short
}

TEST(Records, TheDriversOwnersAreThePlantsAndSayWhenCutShort) {
  msg::PlantReport report;
  std::array<msg::DriverOwner, 32> owners{};
  for (std::size_t i = 0; i < owners.size(); ++i) {
    owners[i].from_step(i * 100);
    owners[i].strength(i % 2 == 0 ? 10 : 20);
  }
  report.driver_owners(owners);
  report.driver_owner_changes(2);
  ASSERT_EQ(DriverOwnersOf(report).size(), 2u);
  EXPECT_EQ(DriverOwnersOf(report)[1].step, 100u);
  EXPECT_EQ(DriverOwnersOf(report)[1].strength, 20u);
  report.driver_owner_changes(40);  // more than the report holds
  RecordingInfo r;
  r.driver_owners = DriverOwnersOf(report);
  r.driver_owner_changes = report.driver_owner_changes();
  ASSERT_EQ(r.driver_owners.size(), 32u);
  const json back = json::parse(JsonText(RecordingJson(r)));
  EXPECT_EQ(back["driver_owners"].size(), 32u);
  EXPECT_EQ(back["driver_owner_changes"], 40);
  EXPECT_TRUE(back["driver_owners"][31]["to_step"].is_null());  // the next stretch is unknown
  EXPECT_TRUE(back["driver_owners"][0]["driver"].is_null());    // no source in the report
}

TEST(Records, WriteJsonFile) {
  const std::string path =
      (std::filesystem::temp_directory_path() / "roadrig_records_test.json").string();
  std::string error;
  ASSERT_TRUE(WriteJsonFile(path, {{"a", 1}}, &error)) << error;
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), "{\n  \"a\": 1\n}\n");
  std::filesystem::remove(path);
  EXPECT_FALSE(WriteJsonFile("/nonexistent-dir/x.json", {{"a", 1}}, &error));
  EXPECT_EQ(error, "cannot write /nonexistent-dir/x.json: No such file or directory");
}

}  // namespace
}  // namespace roadrig::monitor_node
