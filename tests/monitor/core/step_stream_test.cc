// Completeness of a step-numbered topic: gaps, duplicates and reordering counted and named.
#include "monitor/core/step_stream.h"

#include <gtest/gtest.h>

namespace roadrig::monitor {
namespace {

TEST(StepStream, InOrderIsComplete) {
  StepStream s;
  for (std::uint64_t k = 0; k <= 100; ++k) EXPECT_EQ(s.Feed(k), StepStream::Kind::kInOrder);
  s.Finish(100);
  EXPECT_TRUE(s.complete());
  EXPECT_EQ(s.samples(), 101u);
  EXPECT_TRUE(s.notes().empty());
}

TEST(StepStream, GapDuplicateAndReorderingAreCountedAndNamed) {
  StepStream s;
  for (std::uint64_t k : {0, 1, 2, 5, 6, 6, 4, 7}) s.Feed(k);
  s.Finish(7);
  EXPECT_FALSE(s.complete());
  EXPECT_EQ(s.gaps(), 1u);
  EXPECT_EQ(s.missing(), 1u);  // 3 (4 came late)
  EXPECT_EQ(s.duplicates(), 1u);
  EXPECT_EQ(s.out_of_order(), 1u);
  ASSERT_EQ(s.notes().size(), 3u);
  EXPECT_EQ(s.notes()[0], "step 3 missing");
  EXPECT_EQ(s.notes()[1], "step 6 twice");
  EXPECT_EQ(s.notes()[2], "step 4 after step 6");
}

TEST(StepStream, LateArrivalsSplitTheMissingRange) {
  StepStream s;
  s.Feed(0);
  s.Feed(10);  // 1..9 missing
  EXPECT_EQ(s.Feed(5), StepStream::Kind::kOutOfOrder);
  EXPECT_EQ(s.Feed(1), StepStream::Kind::kOutOfOrder);
  EXPECT_EQ(s.Feed(9), StepStream::Kind::kOutOfOrder);
  EXPECT_EQ(s.Feed(5), StepStream::Kind::kDuplicate);  // no longer missing
  EXPECT_EQ(s.missing(), 6u);
  EXPECT_EQ(s.out_of_order(), 3u);
}

TEST(StepStream, AMissingEndIsAGap) {
  StepStream s;
  for (std::uint64_t k = 0; k < 50; ++k) s.Feed(k);
  s.Finish(59);
  EXPECT_EQ(s.missing(), 10u);
  EXPECT_EQ(s.gaps(), 1u);
  EXPECT_EQ(s.notes().back(), "steps 50-59 missing");
}

TEST(StepStream, ALateJoinerStartsWhereItJoined) {
  StepStream s(1000);
  EXPECT_EQ(s.Feed(1000), StepStream::Kind::kInOrder);
  s.Finish(1000);
  EXPECT_TRUE(s.complete());
}

TEST(StepStream, MemoryStaysBoundedUnderManyGaps) {
  StepStream s;
  for (std::uint64_t k = 0; k < 3 * StepStream::kMaxOpenRanges; ++k) s.Feed(2 * k);
  EXPECT_EQ(s.gaps(), 3 * StepStream::kMaxOpenRanges - 1);
  // The oldest missing step was given up: it counts as a duplicate now, a recent one as late.
  EXPECT_EQ(s.Feed(1), StepStream::Kind::kDuplicate);
  EXPECT_EQ(s.Feed(2 * (3 * StepStream::kMaxOpenRanges - 1) - 1), StepStream::Kind::kOutOfOrder);
  s.Finish(2 * (3 * StepStream::kMaxOpenRanges - 1));
  ASSERT_EQ(s.notes().size(), StepStream::kMaxNotes);
  EXPECT_EQ(s.notes()[0],
            std::to_string(2 * StepStream::kMaxOpenRanges - 1) + " earlier runs of steps missing");
}

}  // namespace
}  // namespace roadrig::monitor
