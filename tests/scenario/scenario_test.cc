// Scenario files: the paper's scenarios of docs/model.md 12.1 against 12.3 (class A with analytic
// inputs, class C with the exchange contract), overrides, and bad files refused with their key.

#include "scenario/scenario.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <numbers>
#include <sstream>

#include "config/config_error.h"
#include "monitor/core/csv_format.h"
#include "road/core/pit.h"
#include "sim/run.h"
#include "tests/support/reference_values.h"
#include "tests/support/test_support.h"

namespace roadrig::scenario {
namespace {

using config::ConfigError;

std::string Paper(const std::string& name) {
  return testing::SourcePath("scenarios/paper/" + name + ".yaml");
}

plant::SimulationResult RunFile(const std::string& file,
                                const std::vector<std::string>& overrides = {}) {
  const Scenario s = LoadScenario(file, overrides);
  const plant::Model m = MakeModel(s);
  plant::SimulationResult r = sim::RunScenario(s, m, nullptr, /*keep_trace=*/true);
  EXPECT_TRUE(r.ok) << r.error;
  return r;
}

void CheckSampleStates(InputMode mode) {
  std::map<std::string, plant::SimulationResult> runs;
  for (const plant::SampleRow& row : plant::kSamples) {
    if (runs.count(row.scenario) == 0) {
      runs[row.scenario] = RunFile(
          Paper(row.scenario),
          {std::string("inputs=") + (mode == InputMode::kAnalytic ? "analytic" : "sampled")});
    }
    const plant::SimulationResult& run = runs[row.scenario];
    const auto index = static_cast<std::size_t>(std::lround(row.t / 0.01));
    ASSERT_LT(index, run.trace.size());
    for (int col = 0; col < 10; ++col) {
      double scale = 0.0;
      for (const plant::TraceRow& r : run.trace)
        scale = std::max(scale, std::abs(plant::Signal(r, col)));
      const testing::Printed want = testing::ParsePrinted(row.values[col]);
      // Class A (docs/model.md 10): 1e-9 of scale. Class C: 1e-4 of scale on positions, angles and
      // body rates (columns 0-6), 1e-3 on what depends directly on the inputs (a_y, Fz, Fy).
      const double cls = mode == InputMode::kAnalytic ? 1e-9 : (col < 7 ? 1e-4 : 1e-3);
      EXPECT_NEAR(plant::Signal(run.trace[index], col), want.value, cls * scale + want.rounding)
          << row.scenario << " t = " << row.t << " column " << col;
    }
  }
}

TEST(PaperScenarios, SampleStatesClassAWithAnalyticInputs) {
  CheckSampleStates(InputMode::kAnalytic);
}
TEST(PaperScenarios, SampleStatesClassCWithTheExchangeContract) {
  CheckSampleStates(InputMode::kSampled);
}

TEST(PaperScenarios, MetricsToTheirPrintedDigits) {
  // Analytic inputs (class A): to the printed digits. The exchange contract (class C) moves the
  // metrics of lc and pit by 2e-6 to 8e-5 relative (docs/model.md 10), more than the last printed
  // digit of some: there its tolerance, 5e-4 relative, applies on top of the rounding.
  for (const plant::MetricsRow& row : plant::kMetrics) {
    for (const bool analytic : {true, false}) {
      const std::vector<double> got = plant::MetricValues(
          RunFile(Paper(row.scenario), {analytic ? "inputs=analytic" : "inputs=sampled"}).metrics);
      for (int i = 0; i < 11; ++i) {
        const testing::Printed want = testing::ParsePrinted(row.values[i]);
        const double cls = analytic ? 0.0 : 5e-4 * std::abs(want.value);
        EXPECT_NEAR(got[static_cast<std::size_t>(i)], want.value, want.rounding * 1.0000001 + cls)
            << row.scenario << (analytic ? " analytic" : " sampled") << " metric " << i;
      }
    }
  }
}

TEST(PaperScenarios, RandomRoadsAsModel12_3) {
  // Informative values of docs/model.md 12.3: class B max roll 0.769 deg, max a_z 1.495 m/s^2,
  // min Fz 1047 N; class C lifts a wheel, max roll 1.537 deg, max a_z 2.990 m/s^2.
  const plant::Metrics b = RunFile(Paper("random_B"), {"inputs=analytic"}).metrics;
  EXPECT_NEAR(b.max_roll_deg, 0.769, 0.0005);
  EXPECT_NEAR(b.max_az_m_per_s2, 1.495, 0.0005);
  EXPECT_NEAR(b.min_fz_n, 1047, 0.5);
  const plant::Metrics c = RunFile(Paper("random_C"), {"inputs=analytic"}).metrics;
  EXPECT_NEAR(c.max_roll_deg, 1.537, 0.0005);
  EXPECT_NEAR(c.max_az_m_per_s2, 2.990, 0.0005);
  EXPECT_EQ(c.min_fz_n, 0.0);
  // The exchange contract stays within class C of the metrics (5e-4 relative) on class B.
  const plant::Metrics bs = RunFile(Paper("random_B")).metrics;
  EXPECT_NEAR(bs.max_roll_deg / b.max_roll_deg, 1.0, 5e-4);
}

TEST(PaperScenarios, NoneStaysAtRest) {
  const plant::SimulationResult r = RunFile(Paper("none"));
  EXPECT_LT(r.final_state.head<plant::kNumDynamicStates>().cwiseAbs().maxCoeff(), 1e-12);
}

TEST(Overrides, ReachTheVehicleNamedByFile) {
  const Scenario base = LoadScenario(Paper("step"));
  const Scenario stiff = LoadScenario(Paper("step"), {"vehicle.kf_n_per_m=30000"});
  EXPECT_EQ(base.vehicle.kf_n_per_m, 20000.0);
  EXPECT_EQ(stiff.vehicle.kf_n_per_m, 30000.0);
  // The parameter hash follows the resolved scenario, and only it.
  EXPECT_NE(Sha256Hex(CanonicalJson(base.resolved)), Sha256Hex(CanonicalJson(stiff.resolved)));
  EXPECT_EQ(Sha256Hex(CanonicalJson(base.resolved)),
            Sha256Hex(CanonicalJson(LoadScenario(Paper("step")).resolved)));
  const Scenario steer = LoadScenario(Paper("step"), {"steering.delta0_deg=2", "duration_s=3"});
  EXPECT_DOUBLE_EQ(std::get<driver::StepSteer>(steer.steering).delta0_rad, 2.0 * M_PI / 180.0);
  EXPECT_EQ(steer.duration_s, 3.0);
  EXPECT_EQ(steer.resolved["duration_s"].as<double>(), 3.0);
}

TEST(Overrides, DefaultsAreFilledIntoTheResolvedScenario) {
  YAML::Node root = YAML::LoadFile(Paper("step"));
  root.remove("integration_step_ms");
  root.remove("seed");
  const Scenario s = ResolveScenario(root, "inline", testing::SourcePath("scenarios/paper"));
  EXPECT_EQ(s.resolved["integration_step_ms"].as<double>(), 0.5);
  EXPECT_EQ(s.resolved["seed"].as<int>(), 1);
}

TEST(CanonicalJson, SortsKeysAndPrintsNumbersExactly) {
  const YAML::Node n = YAML::Load("{b: 0.1, a: [1, 'x', true], c: {z: 2, y: \"3\"}}");
  EXPECT_EQ(CanonicalJson(n),
            "{\"a\":[1,\"x\",true],\"b\":0.10000000000000001,\"c\":{\"y\":\"3\",\"z\":2}}");
}

// A fixed test vector of the parameter hash: the canonical text and its SHA-256, written out
// here rather than computed. A change here changes the parameter hash of every recorded run.
TEST(CanonicalJson, FixedTestVector) {
  const YAML::Node n = YAML::Load(
      "z: 0.1\n"
      "a: [1, \"2\", -3, 1e3, 2.5e-8, true, ~, '']\n"
      "m: {y: \"q\\\"b\\\\s\\n\\t\\x01/\", x: .inf, big: 123456789012345678901234,\n"
      "    seed: 18446744073709551615, zero: 007, name: step}\n");
  const std::string expected =
      R"({"a":[1,"2",-3,1000,2.4999999999999999e-08,true,null,""],"m":{"big":)"
      R"(1.2345678901234569e+23,"name":"step","seed":18446744073709551615,"x":".inf",)"
      R"("y":"q\"b\\s\n\t\u0001/","zero":7},"z":0.10000000000000001})";
  EXPECT_EQ(CanonicalJson(n), expected);
  EXPECT_EQ(Sha256Hex(CanonicalJson(n)),
            "cb8c7af1c00a051fbc40d8464f0e998b95a948edd18961de0542718f34b5caac");
  // The same from the JSON value, and from that value back in YAML (how replay reads a
  // recorded scenario).
  EXPECT_EQ(CanonicalJson(ScenarioJson(n)), expected);
  EXPECT_EQ(CanonicalJson(ScenarioYaml(ScenarioJson(n))), expected);
  EXPECT_EQ(CanonicalJson(ScenarioYaml(nlohmann::json::parse(ScenarioJson(n).dump()))), expected);
}

// Invalid UTF-8 in a string cannot make the canonical text invalid JSON: it is replaced.
TEST(CanonicalJson, InvalidUtf8IsReplaced) {
  YAML::Node n;
  n["name"] = std::string(
      "a\xff\xfe"
      "b");
  const std::string replaced =
      "a\xef\xbf\xbd\xef\xbf\xbd"
      "b";  // U+FFFD twice
  const std::string text = CanonicalJson(n);
  EXPECT_EQ(text, "{\"name\":\"" + replaced + "\"}");
  EXPECT_EQ(nlohmann::json::parse(text)["name"], replaced);
}

// The hash of the paper's scenarios survives summary.json: its "scenario" read back gives the
// same canonical text.
TEST(CanonicalJson, RoundTripsThroughJsonText) {
  for (const char* name : {"step", "pit", "random_C", "dlc"}) {
    const Scenario s = LoadScenario(Paper(name));
    const nlohmann::json back = nlohmann::json::parse(ScenarioJson(s.resolved).dump(2));
    EXPECT_EQ(CanonicalJson(ScenarioYaml(back)), CanonicalJson(s.resolved)) << name;
  }
}

// Writes the paper's step scenario, changed by `edit`, next to the paper files, and expects it
// refused naming `key` and `reason`.
void ExpectRefused(const std::function<void(YAML::Node&)>& edit, const std::string& key,
                   const std::string& reason, const std::vector<std::string>& overrides = {}) {
  YAML::Node root = YAML::LoadFile(Paper("step"));
  edit(root);
  const std::string dir = testing::SourcePath("build-test-scenarios");
  std::filesystem::create_directories(dir);
  const std::string file = dir + "/bad_" + std::to_string(::getpid()) + "_" + key + ".yaml";
  root["vehicle"] = testing::SourcePath("scenarios/vehicles/paper_table1.yaml");
  {
    std::ofstream out(file);
    out << root;
  }
  try {
    LoadScenario(file, overrides);
    ADD_FAILURE() << "accepted a scenario with a bad " << key;
  } catch (const ConfigError& e) {
    EXPECT_NE(e.file().find(file), std::string::npos) << e.what();
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_NE(e.reason().find(reason), std::string::npos) << e.what();
  }
  std::filesystem::remove(file);
}

TEST(BadScenario, UnknownKey) {
  ExpectRefused([](YAML::Node& n) { n["speed_kph"] = 108; }, "speed_kph", "unknown key");
  ExpectRefused([](YAML::Node& n) { n["steering"]["delta_deg"] = 1; }, "steering.delta_deg",
                "unknown key");
}

TEST(BadScenario, WrongType) {
  ExpectRefused([](YAML::Node& n) { n["duration_s"] = "long"; }, "duration_s", "expected a number");
  ExpectRefused([](YAML::Node& n) { n["road"] = "smooth"; }, "road", "expected a mapping");
  ExpectRefused([](YAML::Node& n) { n["seed"] = -3; }, "seed", "whole number");
}

TEST(BadScenario, InputPolicyAndRealtime) {
  ExpectRefused([](YAML::Node& n) { n["input_policy"] = YAML::Load("{on_missing: wait}"); },
                "input_policy.on_missing", "'wait' is not one of: hold, stop");
  ExpectRefused([](YAML::Node& n) { n["input_policy"] = YAML::Load("{max_abs_road_m: 0}"); },
                "input_policy.max_abs_road_m", "must be > 0");
  ExpectRefused([](YAML::Node& n) { n["input_policy"] = YAML::Load("{max_held: 3}"); },
                "input_policy.max_held", "unknown key");
  ExpectRefused([](YAML::Node& n) { n["realtime"] = YAML::Load("{fifo_priority: 120}"); },
                "realtime.fifo_priority", "1..99");
  ExpectRefused([](YAML::Node& n) { n["realtime"] = YAML::Load("{lock_memory: yes please}"); },
                "realtime.lock_memory", "expected true or false");
  ExpectRefused([](YAML::Node& n) { n["realtime"] = YAML::Load("{cpus: [0, x]}"); },
                "realtime.cpus", "whole numbers");
}

TEST(Scenario, InputPolicyAndRealtimeDefaultsAreWrittenAndOverridable) {
  const Scenario d = LoadScenario(Paper("step"));
  EXPECT_TRUE(d.input_policy.hold);
  EXPECT_EQ(d.input_policy.max_held_steps, 250u);
  EXPECT_DOUBLE_EQ(d.input_policy.max_abs_delta_rad, 45.0 * std::numbers::pi / 180.0);
  EXPECT_EQ(d.input_policy.max_abs_road_m, 1.0);
  EXPECT_EQ(d.realtime.start_delay_s, 0.5);
  EXPECT_FALSE(d.realtime.lock_memory);
  EXPECT_EQ(d.realtime.fifo_priority, 0);
  EXPECT_TRUE(d.realtime.cpus.empty());
  // The defaults are in the resolved scenario (so in the parameter hash and summary.json).
  EXPECT_EQ(d.resolved["input_policy"]["on_missing"].as<std::string>(), "hold");
  EXPECT_EQ(d.resolved["realtime"]["fifo_priority"].as<int>(), 0);
  // --set reaches into a block the file does not have.
  const Scenario o = LoadScenario(
      Paper("step"), {"realtime.fifo_priority=80", "realtime.cpus=[1]",
                      "input_policy.on_missing=stop", "input_policy.max_held_steps=7"});
  EXPECT_EQ(o.realtime.fifo_priority, 80);
  EXPECT_EQ(o.realtime.cpus, std::vector<int>{1});
  EXPECT_FALSE(o.input_policy.hold);
  EXPECT_EQ(o.input_policy.max_held_steps, 7u);
  EXPECT_NE(CanonicalJson(o.resolved), CanonicalJson(d.resolved));
}

TEST(BadScenario, MissingFiles) {
  ExpectRefused([](YAML::Node& n) { n["road"] = YAML::Load("{type: profile, file: nothere.csv}"); },
                "road.file", "no such file");
  ExpectRefused(
      [](YAML::Node& n) {
        n["steering"] = YAML::Load("{type: trace, file: nothere.csv, angle_unit: deg}");
      },
      "steering.file", "no such file");
}

// A scenario written as text (yaml-cpp cannot emit a repeated key), in the test folder; with
// `csv` beside it as steer.csv when not empty. The file's path.
std::string Slurp(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string WriteScenarioText(const std::string& name, const std::string& text,
                              const std::string& csv = "") {
  const std::string dir = testing::SourcePath("build-test-scenarios");
  std::filesystem::create_directories(dir);
  const std::string file = dir + "/" + name + "_" + std::to_string(::getpid()) + ".yaml";
  std::ofstream(file) << text;
  if (!csv.empty()) std::ofstream(dir + "/steer_" + std::to_string(::getpid()) + ".csv") << csv;
  return file;
}

// The step scenario's text, its vehicle by absolute path, with `extra` appended.
std::string StepText(const std::string& extra) {
  return "name: t\nvehicle: " + testing::SourcePath("scenarios/vehicles/paper_table1.yaml") +
         "\nspeed_mps: 30\nduration_s: 1\nintegrator: rk4\nintegration_step_ms: 0.5\n"
         "exchange_step_ms: 1\noutput_interval_ms: 10\ninputs: sampled\nroad:\n  type: smooth\n" +
         extra;
}

ConfigError RefusedText(const std::string& file) {
  try {
    LoadScenario(file);
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << file << " was accepted";
  return ConfigError("", "", "");
}

TEST(BadScenario, ADuplicatedKeyIsRefusedWithBothLines) {
  // yaml-cpp keeps the first of two equal keys: "speed_mps: 10", "speed_mps: 30" would run at 10.
  const std::string file =
      WriteScenarioText("dup", StepText("steering:\n  type: none\nspeed_mps: 10\n"));
  const ConfigError e = RefusedText(file);
  EXPECT_EQ(e.file(), file);
  EXPECT_EQ(e.key(), "speed_mps");
  EXPECT_EQ(e.reason(), "given twice (lines 3 and 14)");
  // At depth too.
  const std::string nested =
      WriteScenarioText("dup_nested", StepText("steering:\n  type: none\n  type: step\n"));
  EXPECT_EQ(RefusedText(nested).key(), "steering.type");
  std::filesystem::remove(file);
  std::filesystem::remove(nested);
}

TEST(BadScenario, AnOverrideWithADuplicatedKeyIsRefused) {
  try {
    LoadScenario(Paper("step"), {"road={type: smooth, type: pit}"});
    ADD_FAILURE();
  } catch (const ConfigError& e) {
    EXPECT_NE(e.reason().find("given twice"), std::string::npos) << e.what();
  }
}

TEST(BadScenario, CsvCellsMustBeWholeNumbers) {
  // Refused, not read as their leading number: "2 garbage here", "0.5abc", "2.5.3e9", an extra
  // field, a NUL byte; nor as hexadecimal ("0x10"). Named with line, column and text.
  const std::string pid = std::to_string(::getpid());
  const std::string steer =
      "steering:\n  type: trace\n  file: steer_" + pid + ".csv\n  angle_unit: deg\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"2 garbage here", "'2 garbage here' is not a number"},
      {"0.5abc", "'0.5abc' is not a number"},
      {"2.5.3e9", "'2.5.3e9' is not a number"},
      {std::string("2\0", 2), "is not a number"},
      {"nan", "'nan' is not a finite number"},
      {"1e999", "'1e999' is out of range"},
      {"0x10", "'0x10' is not a decimal number"},  // strtod would read 16
      {"-0X1p4", "'-0X1p4' is not a decimal number"},
      {"2,7", "has 3 columns, not 2"},
  };
  for (const auto& [cell, said] : cases) {
    const std::string file =
        WriteScenarioText("cell", StepText(steer), "t_s,delta_deg\n0,0\n0.5," + cell + "\n1,0\n");
    const ConfigError e = RefusedText(file);
    EXPECT_EQ(e.key(), "steering.file") << cell;
    EXPECT_NE(e.reason().find("line 3"), std::string::npos) << e.what();
    EXPECT_NE(e.reason().find(said), std::string::npos) << e.what();
    std::filesystem::remove(file);
  }
  // A subnormal is a number, though strtod reports ERANGE for it.
  const std::string file =
      WriteScenarioText("subnormal", StepText(steer), "t_s,delta_deg\n0,0\n0.5,1e-320\n1,0\n");
  EXPECT_NO_THROW(LoadScenario(file));
  std::filesystem::remove(file);
}

TEST(BadScenario, DevicesFifosAndHugeFilesAreNotRead) {
  // /dev/zero as a scenario or a trace would grow memory until killed.
  EXPECT_NE(RefusedText("/dev/zero").reason().find("not a regular file"), std::string::npos);
  const std::string steer_zero =
      WriteScenarioText("zero", StepText("steering:\n  type: trace\n  file: /dev/zero\n"
                                         "  angle_unit: deg\n"));
  const ConfigError z = RefusedText(steer_zero);
  EXPECT_EQ(z.key(), "steering.file");
  EXPECT_NE(z.reason().find("not a regular file"), std::string::npos) << z.what();
  const std::string fifo =
      testing::SourcePath("build-test-scenarios") + "/fifo_" + std::to_string(::getpid()) + ".yaml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_NE(RefusedText(fifo).reason().find("not a regular file"), std::string::npos);
  // Over the limit of a scenario (4 MiB): refused before it is parsed.
  const std::string big = WriteScenarioText(
      "big", StepText("steering:\n  type: none\n# " + std::string(5 << 20, 'x') + "\n"));
  EXPECT_NE(RefusedText(big).reason().find("more than the limit of 4194304"), std::string::npos);
  for (const std::string& f : {steer_zero, fifo, big}) std::filesystem::remove(f);
}

TEST(BadScenario, RunsOfAbsurdSizeAreRefusedUnlessConfirmed) {
  // duration_s = 1e7 would spend 40 s resolving without a word; 1e5 s would write a trace until
  // the disk is full; integration_step_ms = 1e-6 would run for days.
  const auto refused = [](const std::vector<std::string>& sets, const std::string& key,
                          const std::string& said) {
    try {
      LoadScenario(Paper("step"), sets);
      ADD_FAILURE() << "accepted";
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.key(), key) << e.what();
      EXPECT_NE(e.reason().find(said), std::string::npos) << e.what();
    }
  };
  refused({"duration_s=1e7"}, "duration_s", "more than the limit of 1000000000");
  refused({"integration_step_ms=1e-6", "exchange_step_ms=1e-6"}, "integration_step_ms",
          "integration steps, more than the limit");
  refused({"duration_s=1e5"}, "duration_s", "a trace of about 9 GB (10000000 rows)");
  // Confirmed, it is accepted; and the key is written only when given (an ordinary scenario's
  // parameter hash does not depend on it).
  const Scenario big = LoadScenario(
      Paper("step"), {"duration_s=1e5", "output_interval_ms=1000", "allow_large_run=true"});
  EXPECT_EQ(big.duration_s, 1e5);
  EXPECT_FALSE(LoadScenario(Paper("step")).resolved["allow_large_run"]);
}

TEST(BadScenario, PhysicallyAbsurdValuesAndFolderNamesAreRefused) {
  const auto refused = [](const std::vector<std::string>& sets, const std::string& key,
                          const std::string& said) {
    try {
      LoadScenario(Paper("step"), sets);
      ADD_FAILURE() << "accepted " << sets[0];
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.key(), key) << e.what();
      EXPECT_NE(e.reason().find(said), std::string::npos) << e.what();
    }
  };
  refused({"speed_mps=1e6"}, "speed_mps", "beyond the 100 m/s");
  refused({"vehicle.mu0=1e9"}, "vehicle.mu0", "not a tyre on a road");
  refused({"vehicle.sn=50"}, "vehicle.sn", "not a road");
  refused({"name=.."}, "name", "not a folder name of its own");  // would write into results/..
  EXPECT_NO_THROW(LoadScenario(Paper("step"), {"speed_mps=100", "vehicle.mu0=1.2"}));
}

TEST(BadScenario, AVehicleKeyIsNamedWhereItIsWritten) {
  // The error names the file that has the key and the key's line there: the vehicle file for a
  // vehicle given by file (and the scenario it belongs to), the scenario for an inline one.
  const std::string vehicle_text =
      Slurp(testing::SourcePath("scenarios/vehicles/paper_table1.yaml"));
  std::string bad_vehicle;
  int kf_line = 0, line = 0;
  std::istringstream in(vehicle_text);
  for (std::string l; std::getline(in, l);) {
    ++line;
    if (l.rfind("kf_n_per_m:", 0) == 0) {
      l = "kf_n_per_m: abc";
      kf_line = line;
    }
    bad_vehicle += l + "\n";
  }
  ASSERT_GT(kf_line, 0);
  const std::string dir = testing::SourcePath("build-test-scenarios");
  const std::string vehicle = dir + "/vehicle_" + std::to_string(::getpid()) + ".yaml";
  std::ofstream(vehicle) << bad_vehicle;
  std::string scenario_text = StepText("steering:\n  type: none\n");
  scenario_text.replace(scenario_text.find("vehicle: "),
                        std::string("vehicle: ").size() +
                            testing::SourcePath("scenarios/vehicles/paper_table1.yaml").size(),
                        "vehicle: " + vehicle);
  const std::string by_file = WriteScenarioText("by_file", scenario_text);
  const ConfigError f = RefusedText(by_file);
  EXPECT_EQ(f.file(), vehicle + " (the vehicle of " + by_file + ")");
  EXPECT_EQ(f.key(), "kf_n_per_m");
  EXPECT_EQ(f.reason(), "'abc' is not a number");
  EXPECT_EQ(f.line(), kf_line);
  EXPECT_NE(
      std::string(f.what()).find("'abc' is not a number (line " + std::to_string(kf_line) + ")"),
      std::string::npos)
      << f.what();
  // Inline: the scenario's own line.
  std::string inline_text =
      "name: t\nspeed_mps: 30\nduration_s: 1\nroad:\n  type: smooth\n"
      "steering:\n  type: none\nvehicle:\n";
  int inline_kf = 8;
  std::istringstream v(bad_vehicle);
  for (std::string l; std::getline(v, l);) {
    if (l.empty() || l[0] == '#') continue;
    inline_text += "  " + l + "\n";
    ++inline_kf;
    if (l.rfind("kf_n_per_m:", 0) == 0) break;
  }
  std::istringstream rest(bad_vehicle);
  bool after = false;
  for (std::string l; std::getline(rest, l);) {
    if (after && !l.empty() && l[0] != '#') inline_text += "  " + l + "\n";
    if (l.rfind("kf_n_per_m:", 0) == 0) after = true;
  }
  const std::string inline_file = WriteScenarioText("inline", inline_text);
  const ConfigError i = RefusedText(inline_file);
  EXPECT_EQ(i.file(), inline_file);
  EXPECT_EQ(i.key(), "vehicle.kf_n_per_m");
  EXPECT_EQ(i.reason(), "'abc' is not a number");
  EXPECT_EQ(i.line(), inline_kf);
  EXPECT_EQ(std::string(i.what()), inline_file +
                                       ": vehicle.kf_n_per_m: 'abc' is not a number (line " +
                                       std::to_string(inline_kf) + ")");
  for (const std::string& file : {vehicle, by_file, inline_file}) std::filesystem::remove(file);
}

TEST(BadScenario, MissingVehicleFile) {
  const std::string dir = testing::SourcePath("build-test-scenarios");
  std::filesystem::create_directories(dir);
  const std::string file = dir + "/novehicle_" + std::to_string(::getpid()) + ".yaml";
  YAML::Node root = YAML::LoadFile(Paper("step"));
  root["vehicle"] = "no_such_vehicle.yaml";
  {
    std::ofstream out(file);
    out << root;
  }
  try {
    LoadScenario(file);
    ADD_FAILURE();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "vehicle");
    EXPECT_NE(e.reason().find("no such file"), std::string::npos);
  }
  std::filesystem::remove(file);
}

TEST(BadScenario, ValuesOutOfRange) {
  ExpectRefused([](YAML::Node& n) { n["speed_mps"] = 0; }, "speed_mps", "> 0");
  ExpectRefused([](YAML::Node& n) { n["speed_mps"] = -30; }, "speed_mps", "> 0");
  ExpectRefused([](YAML::Node&) {}, "vehicle.m1_kg", "> 0", {"vehicle.m1_kg=0"});
  ExpectRefused([](YAML::Node& n) { n["road"] = YAML::Load("{type: pit, side: middle}"); },
                "road.side", "not one of");
}

TEST(BadScenario, StepsThatDoNotDivide) {
  ExpectRefused([](YAML::Node& n) { n["integration_step_ms"] = 0.3; }, "integration_step_ms",
                "divide the exchange step");
  ExpectRefused([](YAML::Node& n) { n["exchange_step_ms"] = 3; }, "exchange_step_ms",
                "divide the output interval");
  ExpectRefused([](YAML::Node& n) { n["duration_s"] = 6.005; }, "duration_s",
                "whole number of output intervals");
}

TEST(BadScenario, RoadClassThatDoesNotExist) {
  ExpectRefused([](YAML::Node& n) { n["road"] = YAML::Load("{type: random, class: J}"); },
                "road.class", "not an ISO 8608 class");
}

TEST(BadScenario, ClosedLoopCannotBeAnalytic) {
  ExpectRefused(
      [](YAML::Node& n) {
        n["inputs"] = "analytic";
        n["steering"] = YAML::Load(
            "{type: path_follower, path: iso3888, vehicle_width_m: 1.7, preview_s: 0.15, "
            "bandwidth_rad_per_s: 2.2, damping: 2.5, max_delta_deg: 20}");
      },
      "inputs", "closed-loop");
}

TEST(BadOverride, NamesTheSetAndTheKey) {
  try {
    LoadScenario(Paper("step"), {"vehicle.kf_n_per_m=-5"});
    ADD_FAILURE();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "vehicle.kf_n_per_m");
    EXPECT_NE(e.file().find("--set vehicle.kf_n_per_m=-5"), std::string::npos) << e.what();
    EXPECT_NE(e.reason().find(">= 0"), std::string::npos);
  }
  for (const auto& [text, reason] :
       std::vector<std::pair<std::string, std::string>>{{"duration_s", "KEY=VALUE"},
                                                        {"nosuch.key=1", "no key 'nosuch'"},
                                                        {"steering.t0_s=soon", "expected a number"},
                                                        {"speed_mps=[1, 2", "bad value"}}) {
    try {
      LoadScenario(Paper("step"), {text});
      ADD_FAILURE() << text;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << e.what();
    }
  }
}

std::string TestDir() {
  const std::string dir = testing::SourcePath("build-test-scenarios");
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(FileProfiles, SteeringTraceReproducesTheStepSteer) {
  // The step steer sampled every 50 ms (its corners at 0.5 and 0.65 s are samples): the linear
  // trace is the same function, so the run is the same to rounding.
  const std::string csv = TestDir() + "/step_trace_" + std::to_string(::getpid()) + ".csv";
  {
    std::ofstream out(csv);
    out << "t_s,delta_deg\n";
    for (int i = 0; i <= 120; ++i) {
      const double t = 0.05 * i;
      out << monitor::FormatDouble(t) << ","
          << monitor::FormatDouble(std::clamp((t - 0.5) / 0.15, 0.0, 1.0)) << "\n";
    }
  }
  const plant::Metrics step = RunFile(Paper("step"), {"inputs=analytic"}).metrics;
  const plant::Metrics trace =
      RunFile(Paper("step"), {"inputs=analytic", "steering={type: trace, file: " + csv + "}"})
          .metrics;
  EXPECT_NEAR(trace.max_roll_deg / step.max_roll_deg, 1.0, 1e-9);
  EXPECT_NEAR(trace.yaw_end_deg / step.yaw_end_deg, 1.0, 1e-9);
  std::filesystem::remove(csv);
}

TEST(FileProfiles, MeasuredRoadReproducesThePit) {
  // The pit of scenarios/paper/pit.yaml as a measured profile every 5 cm, starting at the pit
  // entry distance: the Hermite interpolant rounds the four corners, so agreement is close, not
  // exact.
  const std::string csv = TestDir() + "/pit_profile_" + std::to_string(::getpid()) + ".csv";
  const road::PitGeometry pit{0.05, 1.5, 4.5};
  const double entry_m = 15.0 * 0.50037;
  {
    std::ofstream out(csv);
    out << "s_m,left_m,right_m\n";
    for (int i = 0; i <= 1000; ++i) {
      const double s = -10.0 + 0.05 * i;
      out << monitor::FormatDouble(s + entry_m) << ",0,"
          << monitor::FormatDouble(road::PitProfile(pit, s)) << "\n";
    }
  }
  const plant::Metrics reference = RunFile(Paper("pit")).metrics;
  const plant::Metrics measured =
      RunFile(Paper("pit"), {"road={type: profile, file: " + csv + ", start_m: 0}"}).metrics;
  EXPECT_NEAR(measured.max_roll_deg / reference.max_roll_deg, 1.0, 0.01);
  EXPECT_NEAR(measured.max_az_m_per_s2 / reference.max_az_m_per_s2, 1.0, 0.03);
  std::filesystem::remove(csv);
}

TEST(FileProfiles, BrokenCsvIsNamed) {
  const std::string csv = TestDir() + "/broken_" + std::to_string(::getpid()) + ".csv";
  {
    std::ofstream out(csv);
    out << "s_m,left_m,right_m\n0,0,0\n1,0,x\n";
  }
  try {
    LoadScenario(Paper("pit"), {"road={type: profile, file: " + csv + "}"});
    ADD_FAILURE();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "road.file");
    EXPECT_NE(e.reason().find("line 3"), std::string::npos) << e.what();
  }
  std::filesystem::remove(csv);
}

}  // namespace
}  // namespace roadrig::scenario
