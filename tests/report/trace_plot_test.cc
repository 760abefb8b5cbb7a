// The figures of `roadrig plot` as text (report/trace_plot.h): columns are found by name
// in whatever order the header has them, a missing one is named, and the script quotes what it
// is given. The drawn figures themselves are checked by tests/cli/plot_cli.py.

#include "report/trace_plot.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "monitor/core/trace_format.h"
#include "report/gnuplot_text.h"

namespace roadrig::report {
namespace {

std::vector<std::string> TraceHeader() {
  return std::vector<std::string>(monitor::kTraceHeader.begin(), monitor::kTraceHeader.end());
}

std::vector<PlotFigure> Figures(const std::vector<std::string>& header, const std::string& label) {
  std::string missing;
  std::vector<PlotFigure> figures = TraceFigures(header, label, &missing);
  EXPECT_EQ(missing, "");
  return figures;
}

const PlotFigure& Named(const std::vector<PlotFigure>& figures, const std::string& name) {
  const auto it = std::find_if(figures.begin(), figures.end(),
                               [&](const PlotFigure& f) { return f.name == name; });
  if (it == figures.end()) throw std::runtime_error("no figure " + name);
  return *it;
}

TEST(SplitCsvHeader, TrimsBlanksAndTheCarriageReturn) {
  EXPECT_EQ(SplitCsvHeader("t, X ,Y\r"), (std::vector<std::string>{"t", "X", "Y"}));
  EXPECT_EQ(SplitCsvHeader("t"), (std::vector<std::string>{"t"}));
}

TEST(ResolveColumns, UsesOneBasedPositionsAndNamesTheMissingColumn) {
  std::string resolved, missing;
  ASSERT_TRUE(ResolveColumns("atan2({v}, V)*180/pi+{t}", {"t", "x", "v"}, &resolved, &missing));
  EXPECT_EQ(resolved, "atan2(column(3), V)*180/pi+column(1)");
  EXPECT_FALSE(ResolveColumns("{t}-{zdd}", {"t"}, &resolved, &missing));
  EXPECT_EQ(missing, "zdd");
}

TEST(TraceFigures, FindColumnsByNameNotByPosition) {
  const std::vector<PlotFigure> in_order = Figures(TraceHeader(), "run");
  ASSERT_EQ(in_order.size(), 9u);
  // Appendix B: phi is the 5th column, zdd the 28th, v the 12th.
  EXPECT_EQ(Named(in_order, "roll").curves.at(0).expression, "column(5)*180/pi");
  EXPECT_EQ(Named(in_order, "acceleration").curves.at(1).expression, "column(28)");
  EXPECT_EQ(Named(in_order, "yaw_rate_sideslip").curves.at(1).expression,
            "atan2(column(12), V)*180/pi");
  EXPECT_EQ(Named(in_order, "trajectory").x_expression, "column(2)");
  EXPECT_TRUE(Named(in_order, "trajectory").equal_axes);
  EXPECT_EQ(Named(in_order, "roll").title, "run: roll angle");

  // The same trace with its columns reversed: every expression follows the names.
  std::vector<std::string> reversed = TraceHeader();
  std::reverse(reversed.begin(), reversed.end());
  const std::vector<PlotFigure> moved = Figures(reversed, "run");
  const int n = monitor::kTraceColumns;
  EXPECT_EQ(Named(moved, "roll").curves.at(0).expression,
            "column(" + std::to_string(n + 1 - 5) + ")*180/pi");
  EXPECT_EQ(Named(moved, "roll").x_expression, "column(" + std::to_string(n) + ")");
}

TEST(TraceFigures, ANeededColumnMissingGivesNoFigures) {
  for (const std::string drop : {"zdd", "u4", "Fy3", "v", "t"}) {
    std::vector<std::string> header = TraceHeader();
    std::erase(header, drop);
    std::string missing;
    EXPECT_TRUE(TraceFigures(header, "", &missing).empty()) << drop;
    EXPECT_EQ(missing, drop);
  }
}

TEST(TracePlotScript, SetsTheSpeedAndWritesEveryFileOnce) {
  const std::vector<PlotFigure> figures = Figures(TraceHeader(), "it's");
  const std::string script =
      TracePlotScript(figures, "/data/it's/trace.csv", "/out", 30.000000000000004, "a test");
  EXPECT_NE(script.find("\nV = 30.000000000000004\n"), std::string::npos);  // %.17g
  EXPECT_NE(script.find("'/data/it''s/trace.csv' skip 1 using"), std::string::npos);
  EXPECT_NE(script.find("set title 'it''s: roll angle' noenhanced"), std::string::npos);
  EXPECT_NE(script.find("set size ratio -1"), std::string::npos);
  const std::vector<std::string> files = TracePlotFiles(figures, "/out");
  ASSERT_EQ(files.size(), 2 * figures.size());
  for (const std::string& f : files) {
    const std::string line = "set output " + GnuplotQuote(f) + "\n";
    const auto first = script.find(line);
    ASSERT_NE(first, std::string::npos) << f;
    EXPECT_EQ(script.find(line, first + 1), std::string::npos) << f;
  }
}

TEST(GnuplotQuote, DoublesSingleQuotesOnly) {
  EXPECT_EQ(GnuplotQuote("a'b\"c\\d"), "'a''b\"c\\d'");
}

}  // namespace
}  // namespace roadrig::report
