// Real time's scheduling request (runtime/scheduling.h): the default, the scenario's explicit
// settings, and --normal-scheduler.

#include "runtime/scheduling.h"

#include <gtest/gtest.h>

namespace roadrig::runtime {
namespace {

TEST(RealtimeRequest, TheDefaultIsFifo80WithLockedMemory) {
  const SchedulingRequest r = RealtimeRequest(0, false, {}, false);
  EXPECT_EQ(r.fifo_priority, kDefaultFifoPriority);
  EXPECT_EQ(kDefaultFifoPriority, 80);
  EXPECT_TRUE(r.lock_memory);
  EXPECT_TRUE(r.priority_key.empty());  // a warning then names the default, not a scenario key
}

TEST(RealtimeRequest, TheScenariosPriorityWinsAndIsNamed) {
  const SchedulingRequest r = RealtimeRequest(42, false, {1}, false);
  EXPECT_EQ(r.fifo_priority, 42);
  EXPECT_EQ(r.priority_key, "realtime.fifo_priority");
  EXPECT_TRUE(r.lock_memory);
  EXPECT_EQ(r.cpus, std::vector<int>{1});
}

TEST(RealtimeRequest, NormalSchedulerKeepsOnlyWhatTheScenarioAsks) {
  const SchedulingRequest none = RealtimeRequest(0, false, {}, true);
  EXPECT_EQ(none.fifo_priority, 0);
  EXPECT_FALSE(none.lock_memory);
  const SchedulingRequest asked = RealtimeRequest(30, true, {}, true);
  EXPECT_EQ(asked.fifo_priority, 30);
  EXPECT_TRUE(asked.lock_memory);
}

TEST(CurrentScheduling, NamesTheNormalSchedulerOfATestProcess) {
  // Nothing here asked for SCHED_FIFO or locked memory.
  EXPECT_EQ(CurrentScheduling(), "the normal scheduler, memory pageable");
}

}  // namespace
}  // namespace roadrig::runtime
