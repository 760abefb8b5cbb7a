// The road role alone (road/node/road_role.h), run through its lifecycle on the in-memory bus
// (runtime/memory_bus.h) against a fake plant (tests/support/fake_plant.h).

#include "road/node/road_role.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "runtime/memory_bus.h"
#include "runtime/producer.h"
#include "tests/support/fake_plant.h"

namespace roadrig::road_node {
namespace {

using FakePlant = testing::FakePlant<msg::RoadSample>;

// Wheel i: u = (i + 1) t, ud = i + 1.
road::WheelRoad RoadAt(double t_s) {
  road::WheelRoad w;
  for (int i = 0; i < 4; ++i) {
    w.u_m[i] = (i + 1) * t_s;
    w.ud_m_per_s[i] = i + 1;
  }
  return w;
}

TEST(RoadRole, RunsAheadOfThePlantByTheProducersWindowAndNoFurther) {
  constexpr std::uint64_t kSteps = 400;
  node::ExchangeGrid grid;  // exchange steps of 1 ms
  grid.steps = kSteps;
  grid.integration_per_exchange = 1;
  grid.integration_step_s = 0.001;
  grid.exchange_step_ns = 1000000;
  const std::string hash(64, 'c');
  node::NodeOptions options;
  options.run_id = "mem";
  options.monitor_required = false;  // the road and its plant, no one else
  options.barrier_timeout_s = 10.0;
  runtime::SimWorld world;
  auto plant_bus = world.Join("plant", "mem");
  auto road_bus = world.Join("road", "mem");
  std::vector<msg::RoadSample> ahead, after_64, rest;
  world.Hold();
  world.Spawn("plant", [&] {
    FakePlant plant(plant_bus.get(), options, hash, grid, msg::kReadsRoad);
    plant.ExpectPaced();
    std::string error;
    EXPECT_TRUE(plant.Start({msg::kRoleRoad}, &error)) << error;
    plant.Collect(&ahead);  // no progress heard: steps 0..window, then none for 1 s
    plant.PublishProgress(64);
    plant.Collect(&after_64);
    plant.PublishProgress(kSteps);
    msg::RoadSample s;  // the rest, at once (then the end: no wait that ties with its own)
    for (std::uint64_t k = 64 + node::kProducerWindow + 1; k <= kSteps; ++k) {
      EXPECT_TRUE(plant.TakeFrom(k, &s)) << "no sample of step " << k;
      rest.push_back(s);
    }
    plant.End();
    return 0;
  });
  world.Spawn("road", [&] {
    RoadRole role(options, grid, hash, RoadAt);
    return runtime::RunRole(&role, road_bus.get());
  });
  world.Release();
  const std::map<std::string, int> codes = world.JoinAll();
  EXPECT_EQ(codes.at("road"), 0);
  EXPECT_EQ(ahead.size(), node::kProducerWindow + 1);
  EXPECT_EQ(after_64.size(), 64u);  // to step 64 + window
  std::vector<msg::RoadSample> all = ahead;
  all.insert(all.end(), after_64.begin(), after_64.end());
  all.insert(all.end(), rest.begin(), rest.end());
  ASSERT_EQ(all.size(), kSteps + 1);
  for (std::uint64_t k = 0; k <= kSteps; ++k) {
    const msg::RoadSample& s = all[k];
    EXPECT_EQ(s.header().step(), k);
    EXPECT_EQ(s.header().source_id(), msg::kRoleRoad);
    const road::WheelRoad want = RoadAt(grid.Time(k));
    for (int i = 0; i < 4; ++i) {
      EXPECT_EQ(s.u_m()[i], want.u_m[i]) << "step " << k << ", wheel " << i;
      EXPECT_EQ(s.ud_m_per_s()[i], want.ud_m_per_s[i]) << "step " << k << ", wheel " << i;
    }
  }
}

}  // namespace
}  // namespace roadrig::road_node
