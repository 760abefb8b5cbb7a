// Sweeps (docs/model.md 12.2): the tables of 12.4 to their printed digits, the trends of 11.7 in
// the form their test column gives, identical bytes for any --jobs, and shards that merge into the
// whole.

#include "sim/sweep.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "config/config_error.h"
#include "tests/support/test_support.h"

namespace roadrig::sim {
namespace {

const std::string kPaperSweep = testing::SourcePath("scenarios/sweeps/paper.yaml");

// Results by (sweep, scenario) -> the five cases in sweep order.
using Table = std::map<std::pair<std::string, std::string>, std::vector<const CaseResult*>>;

Table ByTable(const std::vector<CaseResult>& results) {
  Table t;
  for (const CaseResult& r : results) t[{r.c.sweep, r.c.scenario}].push_back(&r);
  return t;
}

class PaperSweep : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const SweepFile sweep = LoadSweep(kPaperSweep);
    // Analytic inputs: the reference values of 12.4 are class A.
    analytic_ =
        new std::vector<CaseResult>(RunCases(EnumerateCases(sweep, {"inputs=analytic"}), 2));
    // The default exchange contract, as a user runs it.
    sampled_ = new std::vector<CaseResult>(RunCases(EnumerateCases(sweep), 2));
  }
  static void TearDownTestSuite() {
    delete analytic_;
    delete sampled_;
  }
  static std::vector<CaseResult>* analytic_;
  static std::vector<CaseResult>* sampled_;
};
std::vector<CaseResult>* PaperSweep::analytic_ = nullptr;
std::vector<CaseResult>* PaperSweep::sampled_ = nullptr;

std::vector<double> TableMetrics(const plant::Metrics& m) {
  return {m.max_roll_deg,    m.max_pitch_deg, m.yaw_end_deg, m.max_abs_yaw_deg, m.max_ay_m_per_s2,
          m.max_az_m_per_s2, m.max_v_m_per_s, m.max_abs_y_m, m.min_fz_n};
}

TEST_F(PaperSweep, Has75CasesThatAllRan) {
  ASSERT_EQ(analytic_->size(), 75u);
  for (const CaseResult& r : *analytic_) EXPECT_TRUE(r.ok) << r.c.id << ": " << r.error;
  for (const CaseResult& r : *sampled_) EXPECT_TRUE(r.ok) << r.c.id << ": " << r.error;
}

TEST_F(PaperSweep, ReproducesTheTablesOf12_4ToTheirPrintedDigits) {
  const Table table = ByTable(*analytic_);
  std::ifstream in(testing::SourcePath("tests/sim/data/sweep_tables_12_4.csv"));
  std::map<std::pair<std::string, std::string>, int> row_of;
  int checked = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream split(line);
    for (std::string c; std::getline(split, c, ',');) cells.push_back(c);
    ASSERT_EQ(cells.size(), 12u) << line;
    const std::pair<std::string, std::string> key{cells[0], cells[1]};
    const int row = row_of[key]++;
    ASSERT_TRUE(table.count(key)) << cells[0] << " " << cells[1];
    const CaseResult& r = *table.at(key)[static_cast<std::size_t>(row)];
    const std::vector<double> got = TableMetrics(r.metrics);
    for (std::size_t i = 0; i < got.size(); ++i) {
      const testing::Printed want = testing::ParsePrinted(cells[i + 3]);
      EXPECT_NEAR(got[i], want.value, want.rounding * 1.0000001)
          << r.c.id << " (" << cells[2] << ") column " << i;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 75 * 9);
}

enum class Trend { kIncreasing, kDecreasing, kEndpointsUp, kEndpointsDown };

// docs/model.md 11.7: every successive difference has the stated sign and exceeds 1e-6 relative, or
// (endpoints) the last value against the first.
void ExpectTrend(const Table& t, const std::string& sweep, const std::string& scenario,
                 double (*metric)(const plant::Metrics&), Trend trend, const std::string& what) {
  const auto& cases = t.at({sweep, scenario});
  ASSERT_EQ(cases.size(), 5u);
  std::vector<double> v;
  for (const CaseResult* c : cases) v.push_back(metric(c->metrics));
  auto up = [](double a, double b) { return b - a > 1e-6 * std::max(std::abs(a), std::abs(b)); };
  std::string values;
  for (const double x : v) values += " " + std::to_string(x);
  switch (trend) {
    case Trend::kIncreasing:
      for (std::size_t i = 1; i < v.size(); ++i) EXPECT_TRUE(up(v[i - 1], v[i])) << what << values;
      break;
    case Trend::kDecreasing:
      for (std::size_t i = 1; i < v.size(); ++i) EXPECT_TRUE(up(v[i], v[i - 1])) << what << values;
      break;
    case Trend::kEndpointsUp:
      EXPECT_TRUE(up(v.front(), v.back())) << what << values;
      break;
    case Trend::kEndpointsDown:
      EXPECT_TRUE(up(v.back(), v.front())) << what << values;
      break;
  }
}

double Roll(const plant::Metrics& m) { return m.max_roll_deg; }
double Pitch(const plant::Metrics& m) { return m.max_pitch_deg; }
double YawEnd(const plant::Metrics& m) { return m.yaw_end_deg; }
double MaxYaw(const plant::Metrics& m) { return m.max_abs_yaw_deg; }
double Ay(const plant::Metrics& m) { return m.max_ay_m_per_s2; }
double Az(const plant::Metrics& m) { return m.max_az_m_per_s2; }
double Deviation(const plant::Metrics& m) { return m.max_abs_y_m; }

void ExpectPaperTrends(const std::vector<CaseResult>& results) {
  const Table t = ByTable(results);
  for (const std::string k : {"k_both", "kf_only", "kr_only"}) {
    for (const std::string sc : {"step", "lc"}) {
      ExpectTrend(t, k, sc, Roll, Trend::kDecreasing,
                  "Fig 5: higher k, lower max roll: " + k + " " + sc);
      ExpectTrend(t, k, sc, Pitch, Trend::kDecreasing,
                  "Fig 7: higher k, lower max pitch: " + k + " " + sc);
    }
    ExpectTrend(t, k, "step", YawEnd, Trend::kIncreasing, "Fig 6: higher k, larger yaw: " + k);
    ExpectTrend(t, k, "lc", MaxYaw, Trend::kIncreasing, "Fig 6: higher k, larger max|yaw|: " + k);
  }
  for (const std::string sc : {"step", "lc"}) {
    ExpectTrend(t, "k_both", sc, Ay, Trend::kIncreasing, "Fig 11: higher k, larger max a_y " + sc);
    ExpectTrend(t, "k_both", sc, Az, Trend::kDecreasing, "Fig 11: higher k, smaller max a_z " + sc);
    ExpectTrend(t, "c_both", sc, Pitch, Trend::kDecreasing, "Fig 10: higher c, lower pitch " + sc);
  }
  ExpectTrend(t, "c_both", "step", Roll, Trend::kEndpointsDown, "Fig 8: higher c, lower max roll");
  ExpectTrend(t, "c_both", "step", YawEnd, Trend::kIncreasing, "Fig 9: higher c, larger yaw");
  ExpectTrend(t, "ktf", "pit", Roll, Trend::kIncreasing, "Fig 14: stiffer ARB, larger pit roll");
  ExpectTrend(t, "ktf", "pit", MaxYaw, Trend::kIncreasing, "Fig 14: stiffer ARB, larger max|yaw|");
  ExpectTrend(t, "ktf", "pit", YawEnd, Trend::kIncreasing, "Fig 14: stiffer ARB, larger yaw");
  ExpectTrend(t, "ktf", "pit", Deviation, Trend::kEndpointsUp, "Fig 14: stiffer ARB, deviation");
  ExpectTrend(t, "ktf", "pit", Ay, Trend::kEndpointsUp, "Fig 15: stiffer ARB, larger a_y");
  ExpectTrend(t, "ktf", "pit", Az, Trend::kEndpointsUp, "Fig 15: stiffer ARB, larger a_z");
  ExpectTrend(t, "kf_only", "pit", Roll, Trend::kIncreasing, "stiffer front, larger bump roll");
  for (const std::string k : {"k_both", "kf_only"}) {
    ExpectTrend(t, k, "pit", Pitch, Trend::kIncreasing, "stiffer, larger bump pitch: " + k);
  }
  for (const std::string k : {"k_both", "kr_only"}) {
    ExpectTrend(t, k, "pit", Az, Trend::kIncreasing, "stiffer, larger bump a_z: " + k);
  }
}

TEST_F(PaperSweep, TrendsOf11_7WithAnalyticInputs) { ExpectPaperTrends(*analytic_); }
TEST_F(PaperSweep, TrendsOf11_7WithTheExchangeContract) { ExpectPaperTrends(*sampled_); }

TEST(Sweep, SameBytesForAnyJobsAndTwoThreadsRan) {
  const std::vector<SweepCase> cases = EnumerateCases(LoadSweep(kPaperSweep));
  const std::vector<SweepCase> some(cases.begin(), cases.begin() + 12);
  int one = 0, two = 0;
  const std::vector<CaseResult> a = RunCases(some, 1, &one);
  const std::vector<CaseResult> b = RunCases(some, 2, &two);
  EXPECT_EQ(one, 1);
  EXPECT_EQ(two, 2);
  EXPECT_EQ(ResultsCsv(a), ResultsCsv(b));
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].summary_json, b[i].summary_json);
}

TEST(Sweep, ShardsMergeIntoTheWhole) {
  const std::vector<SweepCase> all = EnumerateCases(LoadSweep(kPaperSweep));
  const std::vector<SweepCase> cases(all.begin(), all.begin() + 10);
  const std::string whole = ResultsCsv(RunCases(cases, 2));
  std::vector<std::string> tables;
  std::size_t count = 0;
  for (int shard = 1; shard <= 3; ++shard) {
    const std::vector<SweepCase> part = ShardCases(cases, shard, 3);
    count += part.size();
    tables.push_back(ResultsCsv(RunCases(part, 1)));
  }
  EXPECT_EQ(count, cases.size());
  const std::vector<std::string> files = {"s1/results.csv", "s2/results.csv", "s3/results.csv"};
  EXPECT_EQ(MergeResults(tables, 10, files), whole);
  tables.pop_back();
  try {
    MergeResults(tables, 10, files);
    ADD_FAILURE() << "merged without the third shard";
  } catch (const config::ConfigError& e) {
    EXPECT_EQ(e.file(), "s1/results.csv, s2/results.csv") << e.what();
    EXPECT_NE(e.reason().find("is missing"), std::string::npos) << e.what();
  }
  tables.push_back(tables.front());
  try {
    MergeResults(tables, 10, files);
    ADD_FAILURE() << "merged a shard twice";
  } catch (const config::ConfigError& e) {
    EXPECT_EQ(e.file(), "s3/results.csv") << e.what();  // the second copy of the first
    EXPECT_NE(e.reason().find("appears in two shards"), std::string::npos) << e.what();
  }
}

TEST(Sweep, CaseOrderAndIds) {
  const std::vector<SweepCase> cases = EnumerateCases(LoadSweep(kPaperSweep));
  ASSERT_EQ(cases.size(), 75u);
  EXPECT_EQ(cases[0].id, "step-k_both-1");
  EXPECT_EQ(cases[0].settings,
            (std::vector<std::string>{"vehicle.kf_n_per_m=10000", "vehicle.kr_n_per_m=10000"}));
  EXPECT_EQ(cases[74].id, "pit-ktf-5");
  EXPECT_EQ(cases[74].settings, (std::vector<std::string>{"vehicle.ktf_n_m_per_rad=8000"}));
}

TEST(Sweep, GridIsAFullFactorial) {
  const std::string file =
      testing::SourcePath("build-test-scenarios/grid_" + std::to_string(::getpid()) + ".yaml");
  std::filesystem::create_directories(testing::SourcePath("build-test-scenarios"));
  {
    std::ofstream out(file);
    out << "name: grid\nscenarios: [" << testing::SourcePath("scenarios/paper/step.yaml")
        << "]\nsweeps:\n  - name: kc\n    grid:\n      vehicle.kf_n_per_m: [15000, 25000]\n"
           "      vehicle.cf_n_s_per_m: [1000, 2000, 3000]\n";
  }
  const std::vector<SweepCase> cases = EnumerateCases(LoadSweep(file));
  ASSERT_EQ(cases.size(), 6u);
  EXPECT_EQ(cases[1].settings,
            (std::vector<std::string>{"vehicle.kf_n_per_m=15000", "vehicle.cf_n_s_per_m=2000"}));
  EXPECT_EQ(cases[3].settings,
            (std::vector<std::string>{"vehicle.kf_n_per_m=25000", "vehicle.cf_n_s_per_m=1000"}));
  std::filesystem::remove(file);
}

TEST(Sweep, BadSweepFilesAreNamed) {
  const std::string dir = testing::SourcePath("build-test-scenarios");
  std::filesystem::create_directories(dir);
  const std::string step = testing::SourcePath("scenarios/paper/step.yaml");
  const std::pair<std::string, std::string> cases[] = {
      {"name: x\nscenarios: [" + step + "]\nsweeps: []\nextra: 1\n", "extra"},
      {"name: x\nscenarios: [" + step +
           "]\nsweeps:\n  - name: a\n    set: {vehicle.kf_n_per_m: [1, 2], "
           "vehicle.kr_n_per_m: [1]}\n",
       "sweeps[0].set.vehicle.kr_n_per_m"},
      {"name: x\nscenarios: [nothere.yaml]\nsweeps: []\n", "scenarios"},
  };
  for (const auto& [text, key] : cases) {
    const std::string file = dir + "/badsweep_" + std::to_string(::getpid()) + ".yaml";
    {
      std::ofstream out(file);
      out << text;
    }
    try {
      LoadSweep(file);
      ADD_FAILURE() << text;
    } catch (const config::ConfigError& e) {
      EXPECT_EQ(e.key(), key) << e.what();
    }
    std::filesystem::remove(file);
  }
  // A case whose override is refused stops the sweep before it runs.
  const std::string file = dir + "/badcase_" + std::to_string(::getpid()) + ".yaml";
  {
    std::ofstream out(file);
    out << "name: x\nscenarios: [" << step
        << "]\nsweeps:\n  - name: a\n    set: {vehicle.kf_n_per_m: [10000, -1]}\n";
  }
  EXPECT_THROW(EnumerateCases(LoadSweep(file)), config::ConfigError);
  std::filesystem::remove(file);
}

TEST(Sweep, AGridOfTooManyCasesIsRefusedBeforeOneIsMade) {
  const std::string dir = testing::SourcePath("build-test-scenarios");
  std::filesystem::create_directories(dir);
  const std::string step = testing::SourcePath("scenarios/paper/step.yaml");
  std::string values;
  for (int i = 1; i <= 100; ++i) values += (i == 1 ? "" : ", ") + std::to_string(1000 * i);
  const std::string grid = "    grid: {vehicle.kf_n_per_m: [" + values +
                           "], vehicle.kr_n_per_m: [" + values + "], vehicle.cf_n_s_per_m: [" +
                           values + "]}\n";
  const std::string file = dir + "/hugesweep_" + std::to_string(::getpid()) + ".yaml";
  for (const bool allowed : {false, true}) {
    {
      std::ofstream out(file);
      out << "name: x\nscenarios: [" << step << "]\n"
          << (allowed ? "allow_large_run: true\n" : "") << "sweeps:\n  - name: a\n"
          << grid;
    }
    const SweepFile sweep = LoadSweep(file);
    EXPECT_EQ(sweep.allow_large_run, allowed);
    if (allowed) continue;  // 10^6 cases: not made here
    try {
      EnumerateCases(sweep);
      ADD_FAILURE() << "a sweep of 10^6 cases was enumerated";
    } catch (const config::ConfigError& e) {
      EXPECT_EQ(e.key(), "sweeps");
      EXPECT_EQ(e.reason(),
                "1000000 cases, more than the limit of 100000; allow_large_run: true in the "
                "sweep file to run them");
    }
  }
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace roadrig::sim
