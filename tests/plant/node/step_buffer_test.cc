// The plant's step buffer: inputs by step number, whatever order the network delivers them in.

#include "plant/node/step_buffer.h"

#include <gtest/gtest.h>

namespace roadrig::plant_node {
namespace {

// The held value of a step, or -1 when there is none.
template <class T>
T At(const StepBuffer<T>& b, std::uint64_t step) {
  const T* p = b.Get(step);
  return p != nullptr ? *p : T(-1);
}

TEST(StepBuffer, OutOfOrderArrivalsAreHeldByStep) {
  StepBuffer<double> b(8);
  EXPECT_EQ(b.Put(2, 2.5), Admission::kStored);
  EXPECT_EQ(b.Put(0, 0.5), Admission::kStored);
  EXPECT_EQ(b.Get(1), nullptr);  // not arrived: nothing advances on missing data
  EXPECT_EQ(b.Put(1, 1.5), Admission::kStored);
  EXPECT_EQ(At(b, 0), 0.5);
  EXPECT_EQ(At(b, 1), 1.5);
  EXPECT_EQ(At(b, 2), 2.5);
}

TEST(StepBuffer, DuplicatesStaleAndFarFutureAreRefused) {
  StepBuffer<double> b(4);
  EXPECT_EQ(b.Put(0, 1.0), Admission::kStored);
  EXPECT_EQ(b.Put(0, 9.0), Admission::kDuplicate);
  EXPECT_EQ(At(b, 0), 1.0);  // the first stays
  b.ReleaseBefore(2);
  EXPECT_EQ(b.Put(1, 1.0), Admission::kStale);
  EXPECT_EQ(b.Put(5, 5.0), Admission::kStored);  // window [2, 6)
  EXPECT_EQ(b.Put(6, 6.0), Admission::kTooFar);
  EXPECT_EQ(b.Get(0), nullptr);
  EXPECT_EQ(b.first(), 2u);
}

TEST(StepBuffer, SlotsAreReusedAcrossTheWindow) {
  StepBuffer<int> b(3);
  for (int k = 0; k < 100; ++k) {
    ASSERT_EQ(b.Put(static_cast<std::uint64_t>(k), k), Admission::kStored) << k;
    ASSERT_EQ(At(b, static_cast<std::uint64_t>(k)), k);
    if (k >= 1) b.ReleaseBefore(static_cast<std::uint64_t>(k));
  }
}

}  // namespace
}  // namespace roadrig::plant_node
