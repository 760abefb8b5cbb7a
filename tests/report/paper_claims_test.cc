// The paper's claims as data (report/paper_claims.h): the shipped report/paper_claims.yaml is the
// 18 rows of docs/model.md 11.7, and broken claims files are refused with errors that name the
// file, the entry and the key.

#include "report/paper_claims.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstddef>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "config/config_error.h"
#include "tests/support/test_support.h"

namespace roadrig::report {
namespace {

using ::testing::HasSubstr;

TEST(LoadPaperClaims, ShippedFileIsTheEighteenRowsOf11_7) {
  const std::vector<Claim> claims = LoadPaperClaims(testing::SourcePath(kPaperClaimsFile));
  // docs/model.md 11.7, row by row: the direction, the test form and how many series it names.
  struct Row {
    const char* id;
    Trend trend;
    TrendTest test;
    std::size_t series;
  };
  constexpr Trend kR = Trend::kRises, kF = Trend::kFalls;
  constexpr TrendTest kMono = TrendTest::kMonotonic, kEnds = TrendTest::kEndpoints;
  const std::vector<Row> expected = {
      {"c01", kF, kMono, 6}, {"c02", kF, kMono, 6}, {"c03", kR, kMono, 6}, {"c04", kR, kMono, 2},
      {"c05", kF, kMono, 2}, {"c06", kF, kEnds, 1}, {"c07", kF, kMono, 2}, {"c08", kR, kMono, 1},
      {"c09", kF, kMono, 2}, {"c10", kF, kMono, 1}, {"c11", kR, kMono, 1}, {"c12", kR, kMono, 2},
      {"c13", kR, kEnds, 1}, {"c14", kR, kEnds, 2}, {"c15", kR, kMono, 1}, {"c16", kR, kMono, 3},
      {"c17", kR, kMono, 2}, {"c18", kR, kMono, 2}};
  ASSERT_EQ(claims.size(), expected.size());
  std::size_t series = 0;
  for (std::size_t i = 0; i < claims.size(); ++i) {
    const Claim& c = claims[i];
    EXPECT_EQ(c.id, expected[i].id);
    EXPECT_EQ(c.trend, expected[i].trend) << c.id;
    EXPECT_EQ(c.test, expected[i].test) << c.id;
    EXPECT_EQ(c.series.size(), expected[i].series) << c.id;
    EXPECT_FALSE(c.statement.empty()) << c.id;
    EXPECT_FALSE(c.scope.empty()) << c.id;
    series += c.series.size();
  }
  EXPECT_EQ(series, 43u);  // the series the report judges (docs/monitor.md: "33 of 43 series hold")
  // Yaw is psi(T_end) for the step and max |psi| for the lane change (11.7), in that order.
  EXPECT_EQ(claims[2].series.front(), (SeriesKey{"step", "k_both", "yaw_end_deg"}));
  EXPECT_EQ(claims[2].series.back(), (SeriesKey{"lc", "kr_only", "max_abs_yaw_deg"}));
  EXPECT_EQ(claims[5].statement, "higher c -> lower max roll (Fig 8)");
  EXPECT_EQ(claims[7].statement, "higher c -> larger yaw (\"same pattern\", Fig 9)");
}

// A claims file of one claim, c01, with `edit` applied: each (from, to) replaces the first
// `from` of the valid text.
std::string WriteClaims(const std::string& name,
                        const std::vector<std::pair<std::string, std::string>>& edit) {
  std::string text =
      "claims:\n"
      "  - id: c01\n"
      "    statement: \"higher k -> lower max roll (Fig 5)\"\n"
      "    scope: \"step; k_both\"\n"
      "    trend: falls\n"
      "    test: monotonic\n"
      "    series:\n"
      "      - {scenario: step, sweep: k_both, metric: max_roll_deg}\n"
      "      - {scenario: lc, sweep: k_both, metric: max_roll_deg}\n";
  for (const auto& [from, to] : edit) {
    const std::size_t at = text.find(from);
    if (at == std::string::npos) ADD_FAILURE() << "no '" << from << "' in the claims text";
    if (at != std::string::npos) text.replace(at, from.size(), to);
  }
  const std::string path = ::testing::TempDir() + "paper_claims_" + name + ".yaml";
  std::ofstream(path) << text;
  return path;
}

// The error of loading `path`, or a failure when it loads.
config::ConfigError ErrorOf(const std::string& path) {
  try {
    LoadPaperClaims(path);
  } catch (const config::ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << path << " was accepted";
  return config::ConfigError(path, "", "accepted");
}

TEST(LoadPaperClaims, ReadsAValidFile) {
  const std::vector<Claim> claims = LoadPaperClaims(WriteClaims("valid", {}));
  ASSERT_EQ(claims.size(), 1u);
  EXPECT_EQ(claims[0].id, "c01");
  EXPECT_EQ(claims[0].statement, "higher k -> lower max roll (Fig 5)");
  EXPECT_EQ(claims[0].scope, "step; k_both");
  EXPECT_EQ(claims[0].trend, Trend::kFalls);
  EXPECT_EQ(claims[0].test, TrendTest::kMonotonic);
  EXPECT_EQ(claims[0].series, (std::vector<SeriesKey>{{"step", "k_both", "max_roll_deg"},
                                                      {"lc", "k_both", "max_roll_deg"}}));
}

TEST(LoadPaperClaims, RefusesAnUnknownKeyNamingTheFileEntryAndKey) {
  const std::string path =
      WriteClaims("unknown_key", {{"    test:", "    colour: red\n    test:"}});
  const config::ConfigError e = ErrorOf(path);
  EXPECT_EQ(e.file(), path);
  EXPECT_EQ(e.key(), "claims[0].colour");
  EXPECT_STREQ(e.what(), (path + ": claims[0].colour: unknown key (claim c01)").c_str());
}

TEST(LoadPaperClaims, RefusesABadTrendNamingTheAllowedWords) {
  const std::string path = WriteClaims("bad_trend", {{"trend: falls", "trend: down"}});
  const config::ConfigError e = ErrorOf(path);
  EXPECT_EQ(e.file(), path);
  EXPECT_EQ(e.key(), "claims[0].trend");
  EXPECT_STREQ(
      e.what(),
      (path + ": claims[0].trend: 'down' is not one of: rises, falls (claim c01)").c_str());
  EXPECT_THAT(ErrorOf(WriteClaims("bad_test", {{"test: monotonic", "test: mostly"}})).what(),
              HasSubstr("claims[0].test: 'mostly' is not one of: monotonic, endpoints"));
}

TEST(LoadPaperClaims, RefusesMissingKeysAndValues) {
  EXPECT_THAT(ErrorOf(WriteClaims("no_scope", {{"    scope: \"step; k_both\"\n", ""}})).what(),
              HasSubstr(": claims[0].scope: missing key (claim c01)"));
  EXPECT_THAT(
      ErrorOf(WriteClaims("no_id", {{"  - id: c01\n    statement", "  - statement"}})).what(),
      HasSubstr(": claims[0].id: missing key"));
  EXPECT_THAT(ErrorOf(WriteClaims("empty_trend", {{"trend: falls", "trend:"}})).what(),
              HasSubstr(": claims[0].trend: expected a text value (claim c01)"));
  EXPECT_THAT(ErrorOf(WriteClaims("no_claims", {{"claims:", "rows:"}})).what(),
              HasSubstr(": claims: missing key"));
  EXPECT_THAT(ErrorOf(WriteClaims("empty_series", {{"    series:\n", "    series: []\n"},
                                                   {"      - {scenario: step", "#"},
                                                   {"      - {scenario: lc", "#"}}))
                  .what(),
              HasSubstr(": claims[0].series: expected a non-empty list (claim c01)"));
  EXPECT_THAT(ErrorOf(WriteClaims("no_metric", {{", metric: max_roll_deg}", "}"}})).what(),
              HasSubstr(": claims[0].series[0].metric: missing key (claim c01)"));
}

TEST(LoadPaperClaims, RefusesSeriesNoFigureDraws) {
  const config::ConfigError metric =
      ErrorOf(WriteClaims("bad_metric", {{"metric: max_roll_deg", "metric: max_roll"}}));
  EXPECT_EQ(metric.key(), "claims[0].series[0].metric");
  EXPECT_THAT(metric.reason(), HasSubstr("'max_roll' is not one of: max_roll_deg, "));
  EXPECT_THAT(ErrorOf(WriteClaims("bad_sweep", {{"sweep: k_both", "sweep: k_all"}})).what(),
              HasSubstr(": claims[0].series[0].sweep: 'k_all' is not one of: k_both, kf_only, "
                        "kr_only, c_both, ktf (claim c01)"));
  // Each name is known, but no figure draws the pit's lateral speed.
  EXPECT_THAT(ErrorOf(WriteClaims("not_drawn", {{"scenario: step, sweep: k_both, metric: "
                                                 "max_roll_deg",
                                                 "scenario: pit, sweep: k_both, metric: "
                                                 "max_v_m_per_s"}}))
                  .what(),
              HasSubstr(": claims[0].series[0]: no figure draws max_v_m_per_s of pit against "
                        "k_both (claim c01)"));
  EXPECT_THAT(
      ErrorOf(WriteClaims("series_key", {{"metric: max_roll_deg}", "metric: max_roll_deg, x: 1}"}}))
          .what(),
      HasSubstr(": claims[0].series[0].x: unknown key (claim c01)"));
}

TEST(LoadPaperClaims, RefusesRepeatsAndFilesThatAreNotClaims) {
  EXPECT_THAT(ErrorOf(WriteClaims("twice", {{"scenario: lc", "scenario: step"}})).what(),
              HasSubstr(": claims[0].series[1]: the series is listed twice (claim c01)"));
  const std::string entry =
      "  - {id: c01, statement: s, scope: s, trend: rises, test: monotonic, series: "
      "[{scenario: pit, sweep: ktf, metric: max_roll_deg}]}\n";
  EXPECT_THAT(ErrorOf(WriteClaims("same_id", {{"claims:\n", "claims:\n" + entry}})).what(),
              HasSubstr(": claims[1].id: 'c01' is the id of an earlier claim"));
  EXPECT_THAT(ErrorOf(WriteClaims("top_key", {{"claims:", "version: 1\nclaims:"}})).what(),
              HasSubstr(": version: unknown key"));
  EXPECT_THAT(ErrorOf(WriteClaims("syntax", {{"trend: falls", "trend: [falls"}})).what(),
              HasSubstr("YAML syntax error"));
  const std::string missing = ::testing::TempDir() + "no_such_claims.yaml";
  EXPECT_STREQ(ErrorOf(missing).what(), (missing + ": no such file").c_str());
}

}  // namespace
}  // namespace roadrig::report
