// The road role alone (road/node/road_role.h), run through its lifecycle on the in-memory bus
// (runtime/memory_bus.h) against a fake plant: the plant's side of the start-up barrier, its
// progress, and the road samples it takes. On the simulated clock, "nothing for 1 s" is exact.

#include "road/node/road_role.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "runtime/barrier.h"
#include "runtime/header.h"
#include "runtime/memory_bus.h"
#include "runtime/producer.h"

namespace roadrig::road_node {
namespace {

using namespace std::chrono_literals;

// The plant reduced to its protocol: ready, the road ready and its reader of the progress topic
// matched, start; then the progress a test publishes, the road samples it takes, and the end.
class FakePlant {
 public:
  FakePlant(runtime::Bus* bus, const node::NodeOptions& options, const node::ExchangeGrid& grid,
            const std::string& hash)
      : bus_(bus),
        options_(options),
        grid_(grid),
        control_(node::Control::Create(bus, msg::kRolePlant, hash, grid.steps,
                                       grid.exchange_step_ns, msg::kReadsRoad, false)),
        progress_(bus),
        samples_(bus) {
    control_->Apply(options);
  }

  // False with `error`.
  bool Start(std::string* error) {
    control_->Announce(node::kReady);
    if (control_->WaitFor({msg::kRoleRoad}, node::kReady, 10s, error) != node::WaitOutcome::kDone) {
      return false;
    }
    control_->Admit();
    if (!node::AwaitReaders(options_, control_.get(), &progress_, msg::kReadsProgress,
                            "the progress topic", error)) {
      return false;
    }
    control_->Announce(node::kStart);
    return true;
  }
  void PublishProgress(std::uint64_t k) {
    msg::Progress p;
    p.header(msg::MakeHeader(options_.run_id, k, grid_.exchange_step_ns, msg::kRolePlant));
    std::string error;
    EXPECT_TRUE(node::PublishBlocking(*bus_, &progress_, p, &error)) << error;
    progress_step_ = k;
  }
  // The next sample within 1 s (simulated), checked to be within the producers' window ahead
  // of the progress published so far (none: step 0).
  bool Take(msg::RoadSample* s) {
    if (!samples_.Take(s, 1s)) return false;
    EXPECT_LE(s->header().step(), progress_step_ + node::kProducerWindow);
    return true;
  }
  // Every sample until none came for 1 s, appended to `got`.
  void Collect(std::vector<msg::RoadSample>* got) {
    msg::RoadSample s;
    while (Take(&s)) got->push_back(s);
  }
  void End() { control_->Announce(node::kEnd); }

 private:
  runtime::Bus* bus_;
  const node::NodeOptions& options_;
  const node::ExchangeGrid& grid_;
  std::unique_ptr<node::Control> control_;
  runtime::Writer<msg::Progress> progress_;
  runtime::Reader<msg::RoadSample> samples_;
  std::uint64_t progress_step_ = 0;
};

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
    FakePlant plant(plant_bus.get(), options, grid, hash);
    std::string error;
    EXPECT_TRUE(plant.Start(&error)) << error;
    plant.Collect(&ahead);  // no progress heard: steps 0..window, then none for 1 s
    plant.PublishProgress(64);
    plant.Collect(&after_64);
    plant.PublishProgress(kSteps);
    msg::RoadSample s;  // the rest, at once (then the end: no wait that ties with its own)
    for (std::uint64_t k = 64 + node::kProducerWindow + 1; k <= kSteps; ++k) {
      EXPECT_TRUE(plant.Take(&s)) << "no sample of step " << k;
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
