// The plant's state publisher (plant/node/state_publisher.h) alone, on the in-memory bus with a
// monitor process: the state of a step with its inputs and the progress at its interval; an
// optional monitor that leaves is an event, a required one that vanished ends the run; a write
// held up by a full reader asks whether to give up.

#include "plant/node/state_publisher.h"

#include <gtest/gtest.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "runtime/memory_bus.h"
#include "tests/support/test_support.h"

namespace roadrig::plant_node {
namespace {

constexpr std::int64_t kStepNs = 1000000;

PlantRun OneSecondRun(const plant::Model* model) {
  PlantRun run;
  run.model = model;
  run.duration_s = 1.0;
  run.exchange_step_s = 1e-3;
  return run;
}

// A publisher as the plant role makes it, with a monitor reading the state and the progress.
struct Publishing {
  node::NodeOptions options;
  plant::Model model = testing::MakeModel(testing::PaperParams(), 20.0);
  PlantRun run = OneSecondRun(&model);
  runtime::SimWorld world;
  std::unique_ptr<runtime::Joined> plant = world.Join("plant", options.run_id);
  std::unique_ptr<runtime::Joined> monitor = world.Join("monitor", options.run_id);
  runtime::Writer<msg::VehicleState> state{plant.get()};
  runtime::Writer<msg::Progress> progress{plant.get()};
  std::optional<runtime::Reader<msg::VehicleState>> states{monitor.get()};
  runtime::Reader<msg::Progress> progresses{monitor.get()};
  StatePublisher publisher{LoopSettings{options, run, kStepNs}, plant.get(),
                           StateWriters{&state, &progress}};
};

TEST(PlantStatePublisher, PublishesTheStateOfAStepAndTheProgressAtItsInterval) {
  Publishing p;
  plant::InputSample inputs;
  inputs.delta_rad = 0.01;
  std::string error;
  ASSERT_EQ(p.publisher.Publish(0, plant::StateVector::Zero(), inputs, &error), PublishStatus::kOk)
      << error;
  ASSERT_EQ(p.publisher.Publish(1, plant::StateVector::Zero(), inputs, &error), PublishStatus::kOk)
      << error;
  msg::VehicleState v;
  ASSERT_TRUE(p.states->TryTake(&v));
  EXPECT_EQ(v.header().step(), 0u);
  ASSERT_TRUE(p.states->TryTake(&v));
  EXPECT_EQ(v.header().step(), 1u);
  EXPECT_FALSE(p.states->TryTake(&v));
  // The progress of step 0 only: every 64 steps in lockstep.
  msg::Progress progress;
  ASSERT_TRUE(p.progresses.TryTake(&progress));
  EXPECT_EQ(progress.header().step(), 0u);
  EXPECT_FALSE(p.progresses.TryTake(&progress));
}

TEST(PlantStatePublisher, AnOptionalMonitorThatLeavesIsAnEvent) {
  Publishing p;
  std::vector<std::uint64_t> steps;
  std::vector<LoopEvent> events;
  p.publisher.TellEvents([&](std::uint64_t step, const LoopEvent& e) {
    steps.push_back(step);
    events.push_back(e);
  });
  std::string error;
  ASSERT_EQ(p.publisher.Publish(0, plant::StateVector::Zero(), {}, &error), PublishStatus::kOk);
  p.states.reset();  // the monitor's reader of the state topic leaves
  for (std::uint64_t k = 1; k <= 64; ++k) {
    ASSERT_EQ(p.publisher.Publish(k, plant::StateVector::Zero(), {}, &error), PublishStatus::kOk)
        << error;
  }
  ASSERT_EQ(events.size(), 1u);  // noticed with the progress, at step 64
  EXPECT_EQ(steps[0], 64u);
  EXPECT_EQ(events[0].kind, msg::kEventPeerVanished);
  EXPECT_EQ(events[0].role, msg::kRoleMonitor);
}

TEST(PlantStatePublisher, ARequiredMonitorThatVanishedEndsTheRun) {
  Publishing p;
  p.publisher.RequireStateReaders(1);
  p.states.reset();
  std::string error;
  EXPECT_EQ(p.publisher.Publish(0, plant::StateVector::Zero(), {}, &error),
            PublishStatus::kReaderVanished);
  EXPECT_EQ(error,
            "a reader of the state topic vanished by step 0 (0 of 1 left): the monitor's process "
            "or host is gone, and the run's recording is incomplete");
}

TEST(PlantStatePublisher, AWriteHeldUpByAFullReaderAsksWhetherToGiveUp) {
  Publishing p;
  int asked = 0;
  p.publisher.GiveUpWhen([&](std::uint64_t step, std::string* error) {
    ++asked;
    *error = "gave up at step " + std::to_string(step);
    return true;
  });
  // Nobody takes the states: the reader's history fills, then a write waits for room.
  std::string error;
  PublishStatus status = PublishStatus::kOk;
  std::uint64_t k = 0;
  for (; k < 5000 && status == PublishStatus::kOk; ++k) {
    status = p.publisher.Publish(k, plant::StateVector::Zero(), {}, &error);
  }
  EXPECT_EQ(status, PublishStatus::kGaveUp);
  EXPECT_EQ(asked, 1);
  EXPECT_EQ(error, "gave up at step " + std::to_string(k - 1));
}

}  // namespace
}  // namespace roadrig::plant_node
