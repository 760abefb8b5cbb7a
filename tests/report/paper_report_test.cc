// The paper report (report/paper_report.h): the trend test of docs/model.md 11.7 on synthetic
// series, and the figures, verdicts and HTML built from the real cases of
// scenarios/sweeps/paper.yaml with metrics made up here, so that every verdict is known in advance.
// The report as the CLI writes it, on the real sweep, is checked by tests/cli/report_cli.py.

#include "report/paper_report.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "report/paper_claims.h"
#include "sim/run.h"
#include "tests/support/test_support.h"

namespace roadrig::report {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

const TrendWords kWords{"q", "u", "f", "U"};

TEST(JudgeTrend, RisingSeriesHoldsARiseAndNotAFall) {
  const TrendVerdict up = JudgeTrend({1, 2, 3}, {1, 2, 3}, Trend::kRises, kWords);
  EXPECT_TRUE(up.holds);
  EXPECT_TRUE(up.endpoints_agree);
  EXPECT_EQ(up.text, "holds: q rises at every step, from 1.0000 u at f = 1U to 3.0000 u at f = 3U");
  EXPECT_EQ(up.endpoints_text,
            "endpoints agree: q at f = 3U (3.0000 u) is larger than at f = 1U (1.0000 u)");

  const TrendVerdict down = JudgeTrend({1, 2, 3}, {1, 2, 3}, Trend::kFalls, kWords);
  EXPECT_FALSE(down.holds);
  EXPECT_FALSE(down.endpoints_agree);
  EXPECT_EQ(down.text,
            "does not hold: q rises instead at every step, from 1.0000 u at f = 1U to 3.0000 u at "
            "f = 3U");
  EXPECT_THAT(down.endpoints_text, HasSubstr("endpoints do not agree"));
}

TEST(JudgeTrend, FallingSeriesHoldsAFall) {
  const TrendVerdict v = JudgeTrend({10, 20, 40}, {3, 2, 1}, Trend::kFalls, kWords);
  EXPECT_TRUE(v.holds) << v.text;
  EXPECT_TRUE(v.endpoints_agree);
  EXPECT_FALSE(JudgeTrend({10, 20, 40}, {3, 2, 1}, Trend::kRises, kWords).holds);
}

TEST(JudgeTrend, StepsWithin1e6RelativeAreTiesThatBreakTheTrend) {
  // 5e-7 relative is inside the margin of 11.7; 2e-6 is outside.
  const TrendVerdict tied = JudgeTrend({1, 2, 3}, {1.0, 1.0 + 5e-7, 2.0}, Trend::kRises, kWords);
  EXPECT_FALSE(tied.holds);
  EXPECT_THAT(tied.text, HasSubstr("q is tied within 1e-6 relative between f = 1U and 2U"));
  EXPECT_THAT(tied.text, Not(HasSubstr("2U and 3U")));  // the second step rises as claimed
  EXPECT_TRUE(tied.endpoints_agree);
  EXPECT_TRUE(JudgeTrend({1, 2}, {1.0, 1.0 + 2e-6}, Trend::kRises, kWords).holds);
  // The margin is relative to the larger magnitude: 0.5 on 1e6 is a tie, 1e-9 on 1e-9 is not.
  EXPECT_FALSE(JudgeTrend({1, 2}, {1e6, 1e6 + 0.5}, Trend::kRises, kWords).holds);
  EXPECT_TRUE(JudgeTrend({1, 2}, {1e-9, 2e-9}, Trend::kRises, kWords).holds);
  // Equal values are tied both ways, and so are their endpoints.
  for (const Trend t : {Trend::kRises, Trend::kFalls}) {
    const TrendVerdict equal = JudgeTrend({1, 2}, {2, 2}, t, kWords);
    EXPECT_FALSE(equal.holds);
    EXPECT_FALSE(equal.endpoints_agree);
    EXPECT_THAT(equal.endpoints_text, HasSubstr("tied within 1e-6 relative"));
  }
}

TEST(JudgeTrend, NonMonotonicSeriesNamesEveryStepAgainstTheClaim) {
  // The lane-change roll against damping of docs/model.md 11.7, rounded: it rises where the paper
  // says it falls, except from 1.5x to 2x.
  const TrendVerdict v =
      JudgeTrend({0.5, 0.75, 1.0, 1.5, 2.0}, {0.8566, 0.8579, 0.8710, 0.8810, 0.8782},
                 Trend::kFalls, {"max roll", "deg", "c", "x"});
  EXPECT_FALSE(v.holds);
  EXPECT_THAT(v.text, HasSubstr("max roll rises from 0.85660 to 0.85790 deg between c = 0.5x and "
                                "0.75x"));
  EXPECT_THAT(v.text, HasSubstr("max roll rises from 0.87100 to 0.88100 deg between c = 1x and "
                                "1.5x"));
  EXPECT_THAT(v.text, Not(HasSubstr("and 2x")));
  EXPECT_FALSE(v.endpoints_agree);  // 0.8782 at 2x is above 0.8566 at 0.5x
  // Endpoints can agree where the steps do not.
  const TrendVerdict dip = JudgeTrend({0, 1, 2}, {1, 3, 2}, Trend::kRises, kWords);
  EXPECT_FALSE(dip.holds);
  EXPECT_THAT(dip.text, HasSubstr("q falls from 3.0000 to 2.0000 u between f = 1U and 2U"));
  EXPECT_TRUE(dip.endpoints_agree);
}

TEST(JudgeTrend, TakesThePointsInAscendingFactor) {
  EXPECT_TRUE(JudgeTrend({3, 1, 2}, {30, 10, 20}, Trend::kRises, kWords).holds);
  EXPECT_FALSE(JudgeTrend({3, 1, 2}, {10, 30, 20}, Trend::kRises, kWords).holds);
}

TEST(JudgeTrend, TooFewOrNonFiniteValuesDoNotHold) {
  EXPECT_FALSE(JudgeTrend({1}, {1}, Trend::kRises, kWords).holds);
  EXPECT_FALSE(JudgeTrend({}, {}, Trend::kRises, kWords).holds);
  const TrendVerdict v = JudgeTrend({1, 2, 3}, {1, std::nan(""), 3}, Trend::kRises, kWords);
  EXPECT_FALSE(v.holds);
  EXPECT_THAT(v.text, HasSubstr("not a finite number"));
}

// The real cases of the paper sweep (settings as paper.yaml writes them), not run: each gets the
// metrics `value(case, metric name)` says.
using ValueOf = std::function<double(const sim::SweepCase&, const std::string&)>;

std::vector<sim::CaseResult> SyntheticResults(const ValueOf& value) {
  const sim::SweepFile sweep = sim::LoadSweep(testing::SourcePath("scenarios/sweeps/paper.yaml"));
  std::vector<sim::CaseResult> results;
  for (const sim::SweepCase& c : sim::EnumerateCases(sweep)) {
    sim::CaseResult r;
    r.c = c;
    r.ok = true;
    plant::Metrics& m = r.metrics;
    for (auto [name, field] : std::initializer_list<std::pair<const char*, double*>>{
             {"max_roll_deg", &m.max_roll_deg},
             {"max_pitch_deg", &m.max_pitch_deg},
             {"yaw_end_deg", &m.yaw_end_deg},
             {"max_abs_yaw_deg", &m.max_abs_yaw_deg},
             {"max_ay_m_per_s2", &m.max_ay_m_per_s2},
             {"max_az_m_per_s2", &m.max_az_m_per_s2},
             {"max_v_m_per_s", &m.max_v_m_per_s},
             {"max_abs_y_m", &m.max_abs_y_m}}) {
      *field = value(c, name);
    }
    results.push_back(std::move(r));
  }
  return results;
}

// Position of a case in its sweep, 0..4 (its id ends in -1..-5).
int PositionInSweep(const sim::SweepCase& c) {
  return std::stoi(c.id.substr(c.id.rfind('-') + 1)) - 1;
}

// The claims the report ships (report/paper_claims.yaml), read once.
const std::vector<Claim>& ShippedClaims() {
  static const std::vector<Claim> claims = LoadPaperClaims(testing::SourcePath(kPaperClaimsFile));
  return claims;
}

const std::map<std::string, DampingBaseline> kBaselines = {
    {"step", {2000, 1500}}, {"lc", {2000, 1500}}, {"pit", {2000, 1500}}};

TEST(PaperReport, EveryClaimSeriesIsDrawnOnceAndJudgedOnItsOwnValues) {
  // Every metric rises along every sweep: exactly the claims of a rise hold.
  const PaperReport report =
      BuildPaperReport(SyntheticResults([](const sim::SweepCase& c, const std::string&) {
                         return 1.0 + PositionInSweep(c);
                       }),
                       kBaselines, ShippedClaims());
  EXPECT_EQ(report.figures.size(), 27u);
  std::size_t expected_verdicts = 0;
  for (const Claim& claim : report.claims) {
    expected_verdicts += claim.series.size();
    for (const SeriesKey& key : claim.series) {
      int drawn = 0;
      for (const Figure& f : report.figures) {
        for (const Series& s : f.series) drawn += s.key == key ? 1 : 0;
      }
      EXPECT_EQ(drawn, 1) << claim.id << " " << key.scenario << " " << key.sweep << " "
                          << key.metric;
    }
  }
  ASSERT_EQ(report.verdicts.size(), expected_verdicts);
  for (const ClaimVerdict& v : report.verdicts) {
    EXPECT_EQ(v.verdict.holds, v.claim.trend == Trend::kRises)
        << v.claim.id << ": " << v.verdict.text;
  }
  for (const Figure& f : report.figures) {
    for (const Series& s : f.series) {
      ASSERT_EQ(s.x.size(), 5u) << f.id;
      EXPECT_TRUE(std::is_sorted(s.x.begin(), s.x.end())) << f.id;
    }
  }
}

TEST(PaperReport, FactorsAreInTheUnitsOfTheirAxes) {
  const PaperReport report =
      BuildPaperReport(SyntheticResults([](const sim::SweepCase& c, const std::string&) {
                         return PositionInSweep(c);
                       }),
                       kBaselines, ShippedClaims());
  auto xs = [&](const std::string& figure) {
    for (const Figure& f : report.figures) {
      if (f.id == figure) return f.series.front().x;
    }
    ADD_FAILURE() << "no figure " << figure;
    return std::vector<double>{};
  };
  EXPECT_EQ(xs("fig05_step"), (std::vector<double>{10, 15, 20, 30, 40}));  // kN/m
  EXPECT_EQ(xs("fig08_lc"), (std::vector<double>{0.5, 0.75, 1, 1.5, 2}));  // of (2000, 1500)
  EXPECT_EQ(xs("fig14a_pit"), (std::vector<double>{0, 1000, 2000, 4000, 8000}));
}

TEST(PaperReport, AVerdictSaysWhereTheSweepBreaksTheClaim) {
  // The pit's deviation against ktf rises, then falls at the last step: c13 (endpoints) does not
  // hold at every step, but its endpoints agree.
  const PaperReport report = BuildPaperReport(
      SyntheticResults([](const sim::SweepCase& c, const std::string& metric) {
        const int i = PositionInSweep(c);
        if (c.scenario == "pit" && c.sweep == "ktf" && metric == "max_abs_y_m") {
          return std::vector<double>{1.0, 2.0, 3.0, 3.5, 3.4}[static_cast<std::size_t>(i)];
        }
        return 1.0 + i;
      }),
      kBaselines, ShippedClaims());
  const auto c13 = std::find_if(report.verdicts.begin(), report.verdicts.end(),
                                [](const ClaimVerdict& v) { return v.claim.id == "c13"; });
  ASSERT_NE(c13, report.verdicts.end());
  EXPECT_FALSE(c13->verdict.holds);
  EXPECT_TRUE(c13->verdict.endpoints_agree);
  EXPECT_EQ(c13->figure_id, "fig14c_pit");
  EXPECT_EQ(c13->verdict.text,
            "does not hold: vehicle deviation max |Y| falls from 3.5000 to 3.4000 m between "
            "ktf = 4000 N m/rad and 8000 N m/rad");
}

TEST(PaperReport, RefusesResultsItCannotDraw) {
  const ValueOf one = [](const sim::SweepCase&, const std::string&) { return 1.0; };
  std::vector<sim::CaseResult> failed = SyntheticResults(one);
  failed[7].ok = false;
  failed[7].error = "boom";
  try {
    BuildPaperReport(failed, kBaselines, ShippedClaims());
    ADD_FAILURE() << "a failed case was drawn";
  } catch (const ReportError& e) {
    EXPECT_THAT(e.what(), HasSubstr(failed[7].c.id + " failed: boom"));
  }

  std::vector<sim::CaseResult> no_k_both = SyntheticResults(one);
  std::erase_if(no_k_both, [](const sim::CaseResult& r) { return r.c.sweep == "k_both"; });
  try {
    BuildPaperReport(no_k_both, kBaselines, ShippedClaims());
    ADD_FAILURE() << "the results lack k_both";
  } catch (const ReportError& e) {
    EXPECT_THAT(e.what(), HasSubstr("no sweep 'k_both' on scenario 'step'"));
  }

  std::vector<sim::CaseResult> odd_damping = SyntheticResults(one);
  for (sim::CaseResult& r : odd_damping) {
    if (r.c.sweep != "c_both") continue;
    for (std::string& s : r.c.settings) {
      if (s.rfind("vehicle.cr_n_s_per_m=", 0) == 0) s = "vehicle.cr_n_s_per_m=1234";
    }
  }
  EXPECT_THROW(BuildPaperReport(odd_damping, kBaselines, ShippedClaims()), ReportError);
}

TEST(PaperReport, CsvHoldsTheFullValues) {
  const double third = 1.0 / 3.0;
  const PaperReport report =
      BuildPaperReport(SyntheticResults([&](const sim::SweepCase& c, const std::string&) {
                         return third * (1 + PositionInSweep(c));
                       }),
                       kBaselines, ShippedClaims());
  const Figure& f = report.figures.front();
  ASSERT_EQ(f.id, "fig05_step");
  std::istringstream csv(FigureCsv(f));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "k_kN_per_m,k_both:max_roll_deg,kf_only:max_roll_deg,kr_only:max_roll_deg");
  int row = 0;
  while (std::getline(csv, line)) {
    std::istringstream cells(line);
    std::string cell;
    std::getline(cells, cell, ',');
    EXPECT_EQ(std::strtod(cell.c_str(), nullptr), f.series[0].x[static_cast<std::size_t>(row)]);
    while (std::getline(cells, cell, ',')) {
      EXPECT_EQ(std::strtod(cell.c_str(), nullptr), third * (1 + row));  // to the bit
    }
    ++row;
  }
  EXPECT_EQ(row, 5);
}

TEST(PaperReport, HtmlHasEveryFigureTableAndVerdict) {
  const PaperReport report =
      BuildPaperReport(SyntheticResults([](const sim::SweepCase& c, const std::string&) {
                         return PositionInSweep(c);
                       }),
                       kBaselines, ShippedClaims());
  const std::string html = ReportHtml(report, {"paper.yaml", "sampled", "test", 75});
  for (const Figure& f : report.figures) {
    EXPECT_THAT(html, HasSubstr("<img src=\"" + f.id + ".png\" width=\"1000\" height=\"600\""));
    EXPECT_THAT(html, HasSubstr("<table class=\"values\" data-figure=\"" + f.id + "\">"));
    EXPECT_THAT(html, HasSubstr("<a href=\"" + f.id + ".csv\">"));
  }
  for (const ClaimVerdict& v : report.verdicts) {
    EXPECT_THAT(html, HasSubstr("<p class=\"verdict\" data-claim=\"" + v.claim.id +
                                "\" data-series=\"" + v.key.sweep + ":" + v.key.metric + "\""));
  }
  // The claims' arrows and the verdicts' |psi| are text, escaped.
  EXPECT_THAT(html, HasSubstr("higher k -&gt; lower max roll (Fig 5)"));
  EXPECT_THAT(html, Not(HasSubstr("->")));
  const std::string script = ReportGnuplotScript(report, "/out");
  for (const std::string& png : ReportImages(report, "/out")) {
    EXPECT_THAT(script, HasSubstr("set output '" + png + "'"));
  }
}

}  // namespace
}  // namespace roadrig::report
