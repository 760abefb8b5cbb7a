// The duration histogram of the status topic: quantiles at bin upper edges, exact maximum.
#include "runtime/histogram.h"

#include <gtest/gtest.h>

namespace roadrig::node {
namespace {

using std::chrono::microseconds;
using std::chrono::nanoseconds;

TEST(DurationHistogram, EmptyIsZero) {
  DurationHistogram h;
  EXPECT_EQ(h.count(), 0u);
  EXPECT_EQ(h.QuantileUs(0.5), 0.0);
  EXPECT_EQ(h.MaxUs(), 0.0);
}

TEST(DurationHistogram, QuantilesOfOneToHundredMicroseconds) {
  DurationHistogram h;
  for (int us = 1; us <= 100; ++us) h.Add(nanoseconds(us * 1000 + 500));  // 1.5 .. 100.5 us
  EXPECT_EQ(h.count(), 100u);
  EXPECT_EQ(h.QuantileUs(0.5), 51.0);    // the 50th value, 50.5 us, is in bin [50, 51)
  EXPECT_EQ(h.QuantileUs(0.99), 100.0);  // 99.5 us
  EXPECT_EQ(h.QuantileUs(1.0), 100.5);   // capped by the exact maximum
  EXPECT_EQ(h.MaxUs(), 100.5);
}

TEST(DurationHistogram, LongDurationsInMillisecondBinsAndNegativeAsZero) {
  DurationHistogram h;
  h.Add(microseconds(25'300));  // 25.3 ms: bin [25, 26) ms
  h.Add(nanoseconds(-5));
  EXPECT_EQ(h.QuantileUs(0.5), 1.0);  // the negative one counts as 0
  EXPECT_EQ(h.QuantileUs(1.0), 25'300.0);
  h.Add(std::chrono::seconds(100));  // beyond 10 s: the last bin, the maximum exact
  EXPECT_EQ(h.MaxUs(), 100e6);
  EXPECT_EQ(h.QuantileUs(0.6), 26'000.0);
}

TEST(ReportBins, EdgesAreHistogramEdgesAndLabelsFollowThem) {
  // Every report edge must be a bin edge of DurationHistogram (whole us to 10 ms, whole ms to
  // 10 s), else CountBelowUs would count part of a bin: a duration just below it is below, one at
  // it is not.
  std::int64_t previous = 0;
  for (const std::int64_t edge : kReportBinEdgesUs) {
    EXPECT_GT(edge, previous);
    previous = edge;
    DurationHistogram h;
    h.Add(microseconds(edge) - nanoseconds(1));
    h.Add(microseconds(edge));
    EXPECT_EQ(h.CountBelowUs(edge), 1u) << edge;
  }
  EXPECT_EQ(ReportBinLabel(0), "<1");
  EXPECT_EQ(ReportBinLabel(13), "<100000");
  EXPECT_EQ(ReportBinLabel(kReportBins - 1), ">=1000000");
}

}  // namespace
}  // namespace roadrig::node
