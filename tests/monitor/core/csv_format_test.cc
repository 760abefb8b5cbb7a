// monitor/core's text of the recordings, pure: %.17g numbers, rows, headers and parsed lines.
#include "monitor/core/csv_format.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "monitor/core/inputs_format.h"
#include "monitor/core/trace_format.h"

namespace roadrig::monitor {
namespace {

TEST(CsvFormat, NumbersAreWrittenAsPercent17g) {
  // The bytes of trace.csv and inputs.csv: these strings are what printf("%.17g") gives.
  EXPECT_EQ(FormatDouble(0.1), "0.10000000000000001");
  EXPECT_EQ(FormatDouble(1.0), "1");
  EXPECT_EQ(FormatDouble(-0.0), "-0");
  EXPECT_EQ(FormatDouble(1e-300), "1e-300");
  EXPECT_EQ(FormatDouble(1.0 / 3.0), "0.33333333333333331");
  EXPECT_EQ(FormatDouble(123456789012345678.0), "1.2345678901234568e+17");
  EXPECT_EQ(FormatDouble(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(FormatDouble(std::nan("")), "nan");
  // And printf's own text, for doubles of every magnitude: a recording's bytes are fprintf's
  // %.17g, whatever code writes them.
  std::mt19937_64 bits(17);
  for (int i = 0; i < 100000; ++i) {
    const double v =
        std::ldexp(static_cast<double>(bits() >> 11), static_cast<int>(bits() % 200) - 150);
    char text[32];
    std::snprintf(text, sizeof text, "%.17g", i % 2 == 0 ? v : -v);
    ASSERT_EQ(FormatDouble(i % 2 == 0 ? v : -v), text);
  }
}

TEST(CsvFormat, RowsAndHeaders) {
  std::string text;
  const std::vector<double> values = {0.5, -2.0};
  AppendCsvRow(values, &text);
  AppendCsvRow(7, values, &text);
  AppendCsvRow(8, {}, &text);
  EXPECT_EQ(text, "0.5,-2\n7,0.5,-2\n8\n");
  EXPECT_EQ(InputsHeaderLine(), "step,t,u1,u2,u3,u4,ud1,ud2,ud3,ud4,delta\n");
  EXPECT_EQ(TraceHeaderLine().substr(0, 12), "t,X,Y,z,phi,");
  EXPECT_EQ(SplitCsvLine("1,,x"), (std::vector<std::string>{"1", "", "x"}));
}

TEST(InputsFormat, ARowRoundTripsAndBadCellsAreNamed) {
  InputsRow r;
  r.step = 42;
  r.t_s = 0.042;
  r.u_m = {0.1, 0.2, 0.3, 1.0 / 3.0};
  r.ud_m_per_s = {-1.0, 0.0, 1e-17, 5.0};
  r.delta_rad = -std::exp(-1.0);
  std::string line;
  AppendInputsRow(r, &line);
  ASSERT_EQ(line.back(), '\n');
  line.pop_back();
  InputsRow back;
  std::string error;
  ASSERT_TRUE(ParseInputsRow(line, &back, &error)) << error;
  EXPECT_EQ(back.step, r.step);
  EXPECT_EQ(back.t_s, r.t_s);
  EXPECT_EQ(back.u_m, r.u_m);
  EXPECT_EQ(back.ud_m_per_s, r.ud_m_per_s);
  EXPECT_EQ(back.delta_rad, r.delta_rad);
  EXPECT_FALSE(ParseInputsRow("1,0.001,0,0,x,0,0,0,0,0,0", &back, &error));
  EXPECT_EQ(error, "column u3: 'x' is not a number");
  EXPECT_FALSE(ParseInputsRow("0,0,0", &back, &error));
  EXPECT_EQ(error, "3 columns, not 11");
  EXPECT_FALSE(ParseInputsRow("-1,0,0,0,0,0,0,0,0,0,0", &back, &error));
  EXPECT_EQ(error, "column step: '-1' is not a step number");
}

}  // namespace
}  // namespace roadrig::monitor
