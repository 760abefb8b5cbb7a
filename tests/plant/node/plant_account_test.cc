// The plant's account (plant/node/plant_account.h) alone, on the in-memory bus: the owners of
// the driver topic as integrated and the processes they were, the holds counted and the other
// events kept, the gates' counts and the missed deadlines in the report and the status.

#include "plant/node/plant_account.h"

#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cstring>
#include <memory>

#include "runtime/memory_bus.h"
#include "runtime/status.h"

namespace roadrig::plant_node {
namespace {

constexpr std::int64_t kStepNs = 1000000;

// An account as the plant role makes it, on a bus of its own.
struct Accounting {
  node::NodeOptions options;
  PlantRun run;
  runtime::SimWorld world;
  std::unique_ptr<runtime::Joined> bus = world.Join("plant", options.run_id);
  std::unique_ptr<node::StatusReporter> status =
      node::StatusReporter::Create(bus.get(), bus.get(), msg::kRolePlant, kStepNs);
  LoopLog log{options.run_id};
  PlantAccount account{LoopSettings{options, run, kStepNs}, &bus->clock(), status.get(), &log};
};

TEST(PlantAccount, RecordsEachNewOwnerOfTheDriverTopicAndTheProcessItWas) {
  Accounting a;
  // Participant 22 said what it is (node::Control::Identify); the others did not.
  a.account.IdentifyWith([](std::uint64_t participant, msg::Role role, msg::InputSource* out) {
    if (participant != 22) return false;
    std::array<char, 32> name{};
    std::memcpy(name.data(), "joystick", 8);
    out->name(name);
    out->role(role);
    return true;
  });
  // The driver of participant 11 steers steps 0 and 1; one of strength 10 (participant 22)
  // takes over from step 2; the road (participant 5) stays.
  InputResolution r;
  r.road_origin = 5;
  r.driver_origin = 11;
  a.account.NoteInputs(0, r);
  a.account.NoteInputs(1, r);
  r.driver_origin = 22;
  r.driver_strength = 10;
  a.account.NoteInputs(2, r);
  a.account.NoteInputs(3, r);

  const msg::PlantReport report = a.account.Report(3, {}, {});
  ASSERT_EQ(report.driver_owner_changes(), 2u);
  EXPECT_EQ(report.driver_owners()[0].from_step(), 0u);
  EXPECT_EQ(report.driver_owners()[0].strength(), 0u);
  EXPECT_EQ(report.driver_owners()[1].from_step(), 2u);
  EXPECT_EQ(report.driver_owners()[1].strength(), 10u);
  // The sources in the order they were first integrated: the first driver, the road, the new
  // driver, as it said it is.
  ASSERT_EQ(report.source_count(), 3u);
  EXPECT_EQ(report.driver_owners()[0].source(), 0u);
  EXPECT_EQ(report.driver_owners()[1].source(), 2u);
  EXPECT_EQ(report.sources()[0].role(), msg::kRoleDriver);
  EXPECT_STREQ(report.sources()[0].name().data(), "unknown");
  EXPECT_EQ(report.sources()[1].role(), msg::kRoleRoad);
  EXPECT_EQ(report.sources()[2].role(), msg::kRoleDriver);
  EXPECT_STREQ(report.sources()[2].name().data(), "joystick");
}

TEST(PlantAccount, CountsTheHoldsThatBeganAndKeepsTheOtherEvents) {
  Accounting a;
  InputResolution r;
  r.road_hold_run = 1;  // the road began to be held at step 4 ...
  a.account.NoteInputs(4, r);
  r.road_hold_run = 2;  // ... and still is: no new hold
  a.account.NoteInputs(5, r);
  a.account.Event(6, {msg::kEventPeerVanished, msg::kRoleRoad, "the road vanished"});
  a.log.Drain();

  const msg::PlantReport report = a.account.Report(6, {}, {});
  EXPECT_EQ(report.hold_starts(), 1u);
  ASSERT_EQ(report.events(), 1u);  // a hold is counted, not kept
  EXPECT_EQ(report.event()[0].step(), 6u);
  EXPECT_EQ(report.event()[0].kind(), msg::kEventPeerVanished);
  EXPECT_EQ(report.event()[0].role(), msg::kRoleRoad);
  msg::ProcessStatus s;
  a.account.FillStatus({}, {}, &s);
  EXPECT_EQ(s.events(), 1u);
  EXPECT_EQ(s.last_event().step(), 6u);
  EXPECT_EQ(s.last_event().kind(), msg::kEventPeerVanished);
}

TEST(PlantAccount, ReportsTheGatesCountsAndTheMissedDeadlines) {
  Accounting a;
  GateCounts road;
  road.bad[msg::kBadForeign] = 2;  // two samples of a writer the run did not admit
  road.held = 3;
  GateCounts driver;
  driver.bad[msg::kBadNan] = 1;
  a.account.NoteLateness(std::chrono::microseconds(30));
  a.account.NoteLateness(std::chrono::microseconds(1500));
  a.account.NoteMiss(8, std::chrono::microseconds(1500));
  a.log.Drain();

  const msg::PlantReport report = a.account.Report(8, road, driver);
  EXPECT_EQ(report.road().bad()[msg::kBadForeign], 2u);
  EXPECT_EQ(report.road().held(), 3u);
  EXPECT_EQ(report.driver().bad()[msg::kBadNan], 1u);
  EXPECT_EQ(report.deadline_misses(), 1u);
  EXPECT_EQ(report.steps(), 2u);                   // the steps paced on a deadline
  EXPECT_EQ(report.clock(), msg::kClockLockstep);  // lockstep options
  msg::ProcessStatus s;
  a.account.FillStatus(road, driver, &s);
  EXPECT_EQ(s.held_steps(), 3u);
  EXPECT_EQ(s.bad_samples(), 3u);
  EXPECT_EQ(s.deadline_misses(), 1u);
}

}  // namespace
}  // namespace roadrig::plant_node
