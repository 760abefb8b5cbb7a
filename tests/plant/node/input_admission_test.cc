// The plant's input admission (plant/node/input_admission.h) alone, on the in-memory bus with a
// road and a driver process: a sample of a writer the run did not admit, or of another run, is
// refused and never integrated; an admitted one is; lockstep takes both samples of a step, a
// period at a time, and names the one it waits for.

#include "plant/node/input_admission.h"

#include <gtest/gtest.h>

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "runtime/header.h"
#include "runtime/memory_bus.h"
#include "runtime/status.h"

namespace roadrig::plant_node {
namespace {

constexpr std::int64_t kStepNs = 1000000;

PlantRun RunWithRanges() {
  PlantRun run;
  run.policy.max_abs_delta_rad = 0.5;
  run.policy.max_abs_road_m = 0.5;
  return run;
}

// An admission as the plant role makes it, with the road and driver processes that feed it.
struct Admitting {
  node::NodeOptions options;
  PlantRun run = RunWithRanges();
  runtime::SimWorld world;
  std::unique_ptr<runtime::Joined> plant = world.Join("plant", options.run_id);
  std::unique_ptr<runtime::Joined> road_bus = world.Join("road", options.run_id);
  std::unique_ptr<runtime::Joined> driver_bus = world.Join("driver", options.run_id);
  runtime::Reader<msg::RoadSample> road_reader{plant.get()};
  runtime::Reader<msg::DriverCommand> driver_reader{plant.get()};
  runtime::Writer<msg::RoadSample> road{road_bus.get()};
  runtime::Writer<msg::DriverCommand> driver{driver_bus.get()};
  std::unique_ptr<node::StatusReporter> status =
      node::StatusReporter::Create(plant.get(), plant.get(), msg::kRolePlant, kStepNs);
  LoopLog log{options.run_id};
  InputAdmission admission{LoopSettings{options, run, kStepNs}, &plant->clock(),
                           InputReaders{&road_reader, &driver_reader}, status.get(), &log};

  void SendRoad(std::uint64_t step, double u_m, const std::string& run_id) {
    msg::RoadSample s;
    s.header(msg::MakeHeader(run_id, step, kStepNs, msg::kRoleRoad));
    s.u_m({u_m, u_m, u_m, u_m});
    ASSERT_TRUE(road.Write(s));
  }
  void SendDriver(std::uint64_t step, double delta_rad) {
    msg::DriverCommand d;
    d.header(msg::MakeHeader(options.run_id, step, kStepNs, msg::kRoleDriver));
    d.delta_rad(delta_rad);
    ASSERT_TRUE(driver.Write(d));
  }
};

TEST(PlantInputAdmission, RefusesTheSamplesOfAWriterTheRunDidNotAdmit) {
  Admitting a;
  // The run admitted its driver only: the road's writer claims the run's id, but its process is
  // not one the plant took into the run (a stray publisher, another run's).
  a.admission.AdmitOnly(
      [](std::uint64_t /*participant*/, msg::Role role) { return role == msg::kRoleDriver; });
  a.SendRoad(0, 0.01, a.options.run_id);
  a.SendDriver(0, 0.02);
  a.admission.Drain(0);
  a.log.Drain();
  EXPECT_EQ(a.admission.road_counts().bad[msg::kBadForeign], 1u);
  EXPECT_EQ(a.admission.road_counts().BadTotal(), 1u);
  EXPECT_EQ(a.admission.driver_counts().BadTotal(), 0u);

  // Never integrated: the road of step 0 is held (the default sample, none before), the driver's
  // is its own.
  std::string error;
  ASSERT_EQ(a.admission.Resolve(0, &error), InputStatus::kReady) << error;
  EXPECT_EQ(a.admission.road_counts().held, 1u);
  EXPECT_EQ(a.admission.sample().u_m[0], 0.0);
  EXPECT_EQ(a.admission.sample().delta_rad, 0.02);
  EXPECT_EQ(a.admission.resolution().road_origin, 0u);
  EXPECT_NE(a.admission.resolution().driver_origin, 0u);
}

TEST(PlantInputAdmission, IntegratesTheSamplesOfAdmittedWriters) {
  Admitting a;
  a.admission.AdmitOnly([](std::uint64_t /*participant*/, msg::Role /*role*/) { return true; });
  a.SendRoad(0, 0.01, a.options.run_id);
  a.SendDriver(0, 0.02);
  a.admission.Drain(0);
  std::string error;
  ASSERT_EQ(a.admission.Resolve(0, &error), InputStatus::kReady) << error;
  EXPECT_EQ(a.admission.road_counts().BadTotal(), 0u);
  EXPECT_EQ(a.admission.road_counts().held, 0u);
  EXPECT_EQ(a.admission.sample().u_m[0], 0.01);
  EXPECT_EQ(a.admission.sample().delta_rad, 0.02);
  const InputResolution r = a.admission.resolution();
  EXPECT_NE(r.road_origin, 0u);
  EXPECT_NE(r.driver_origin, 0u);
  EXPECT_NE(r.road_origin, r.driver_origin);  // two processes
  EXPECT_EQ(r.road_hold_run, 0u);
}

TEST(PlantInputAdmission, RefusesASampleOfAnotherRun) {
  Admitting a;
  a.SendRoad(0, 0.01, "another");
  a.SendDriver(0, 0.02);
  a.admission.Drain(0);
  a.log.Drain();
  EXPECT_EQ(a.admission.road_counts().bad[msg::kBadRunId], 1u);
  std::string error;
  ASSERT_EQ(a.admission.Resolve(0, &error), InputStatus::kReady) << error;
  EXPECT_EQ(a.admission.sample().u_m[0], 0.0);  // held
}

TEST(PlantInputAdmission, LockstepTakesBothSamplesOfAStepAndNamesTheOneAwaited) {
  Admitting a;
  a.SendDriver(0, 0.02);
  std::vector<InputStatus> got;
  std::vector<std::string> awaited;
  std::string error;
  runtime::TimePoint waited_until;
  const runtime::TimePoint start = a.world.Now();
  // An actor of the simulated clock: it moves on while the admission waits.
  a.world.Spawn("plant", [&] {
    awaited.push_back(a.admission.Awaited(0));
    got.push_back(a.admission.TakeFor(0, std::chrono::seconds(1), &error));  // no road sample
    waited_until = a.world.Now();
    a.SendRoad(0, 0.01, a.options.run_id);
    got.push_back(a.admission.TakeFor(0, std::chrono::seconds(1), &error));  // the road's
    awaited.push_back(a.admission.Awaited(0));
    got.push_back(a.admission.TakeFor(0, std::chrono::seconds(1), &error));  // the driver's
    got.push_back(a.admission.TakeFor(0, std::chrono::seconds(1), &error));
    return 0;
  });
  a.world.JoinAll();
  const std::vector<InputStatus> expected{InputStatus::kWaiting, InputStatus::kTook,
                                          InputStatus::kTook, InputStatus::kReady};
  EXPECT_EQ(got, expected);
  EXPECT_EQ(awaited,
            (std::vector<std::string>{"road sample for step 0", "driver sample for step 0"}));
  EXPECT_EQ(waited_until - start, std::chrono::seconds(1));  // the period, no more
  ASSERT_EQ(a.admission.Resolve(0, &error), InputStatus::kReady) << error;
  EXPECT_EQ(a.admission.sample().u_m[0], 0.01);
  EXPECT_EQ(a.admission.driver_counts().BadTotal(), 0u);
}

}  // namespace
}  // namespace roadrig::plant_node
