// The two driver roles alone (driver/node/open_loop_driver.h, driver/node/answering_driver.h),
// each stepped through its lifecycle on the in-memory bus (runtime/memory_bus.h) against a fake
// plant: the plant's side of the start-up barrier and of the topics, with states that are no
// model's. On the simulated clock, "nothing for 1 s" is exact.

#include <gtest/gtest.h>
#include <spdlog/sinks/ostream_sink.h>

#include <array>
#include <chrono>
#include <cstdint>
#include <functional>
#include <initializer_list>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "driver/node/answering_driver.h"
#include "driver/node/open_loop_driver.h"
#include "runtime/header.h"
#include "runtime/log.h"
#include "runtime/memory_bus.h"
#include "runtime/producer.h"
#include "tests/support/fake_plant.h"

namespace roadrig::driver_node {
namespace {

using namespace std::chrono_literals;
using runtime::Role;
using State = std::array<double, 19>;

// A run of `steps` exchange steps of 1 ms.
DriverRun RunOf(SteeringLaw law, std::uint64_t steps) {
  DriverRun run;
  run.grid.steps = steps;
  run.grid.integration_per_exchange = 1;
  run.grid.integration_step_s = 0.001;
  run.grid.exchange_step_ns = 1000000;
  run.parameter_hash = std::string(64, 'c');
  run.steering_ratio = 16.0;
  run.initial_state[0] = 0.5;
  run.law = std::move(law);
  return run;
}

node::NodeOptions Options() {
  node::NodeOptions o;
  o.run_id = "mem";
  o.monitor_required = false;  // the driver and its plant, no one else
  o.barrier_timeout_s = 10.0;
  return o;
}

// x_k of the fake plant: x[0] = k (x_0 is the run's initial state).
State StateOf(std::uint64_t k) {
  State x{};
  x[0] = static_cast<double>(k);
  return x;
}

using FakePlant = testing::FakePlant<msg::DriverCommand>;

// The role's run as runtime::RunRole drives it (its process's exit code 0): whether every phase
// succeeded.
struct Driven {
  bool ok = false;
};
Driven Drive(Role* role, runtime::Joined* bus) { return Driven{runtime::RunRole(role, bus) == 0}; }

// The run's log lines while `body` runs.
std::string LogOf(const std::function<void()>& body) {
  std::ostringstream lines;
  log::Init("test", log::Level::kInfo, std::make_shared<spdlog::sinks::ostream_sink_mt>(lines));
  body();
  log::Flush();
  log::Init("roadrig", log::Level::kInfo);
  return lines.str();
}

void ExpectCommand(const msg::DriverCommand& c, std::uint64_t step, double delta,
                   const DriverRun& run) {
  EXPECT_EQ(c.header().step(), step);
  EXPECT_EQ(c.header().source_id(), msg::kRoleDriver);
  EXPECT_EQ(c.delta_rad(), delta) << "step " << step;
  EXPECT_EQ(c.steering_wheel_angle_rad(), run.steering_ratio * delta) << "step " << step;
  EXPECT_EQ(c.ownership_strength(), run.setup.strength);
}

TEST(OpenLoopDriver, RunsAheadOfThePlantByTheProducersWindowAndNoFurther) {
  constexpr std::uint64_t kSteps = 400;
  const OpenLoop profile = [](double t) { return 0.01 * t; };
  const DriverRun run = RunOf(profile, kSteps);
  const node::NodeOptions options = Options();
  runtime::SimWorld world;
  auto plant_bus = world.Join("plant", "mem");
  auto driver_bus = world.Join("driver", "mem");
  std::vector<msg::DriverCommand> ahead, after_64, rest;
  Driven driven;
  world.Hold();
  world.Spawn("plant", [&] {
    FakePlant plant(plant_bus.get(), options, run.parameter_hash, run.grid, msg::kReadsDriver);
    plant.ExpectPaced();
    std::string error;
    EXPECT_TRUE(plant.Start({msg::kRoleDriver}, &error)) << error;
    plant.Collect(&ahead);  // no progress heard: steps 0..window, then none for 1 s
    plant.PublishProgress(64);
    plant.Collect(&after_64);
    plant.PublishProgress(kSteps);
    msg::DriverCommand c;  // the rest, at once (then the end: no wait that ties with its own)
    for (std::uint64_t k = 64 + node::kProducerWindow + 1; k <= kSteps; ++k) {
      EXPECT_TRUE(plant.TakeFrom(k, &c)) << "no command of step " << k;
      rest.push_back(c);
    }
    plant.End();
    return 0;
  });
  world.Spawn("driver", [&] {
    OpenLoopDriver role(options, run);
    driven = Drive(&role, driver_bus.get());
    return driven.ok ? 0 : 1;
  });
  world.Release();
  const std::map<std::string, int> codes = world.JoinAll();
  EXPECT_EQ(codes.at("driver"), 0);
  EXPECT_EQ(ahead.size(), node::kProducerWindow + 1);
  EXPECT_EQ(after_64.size(), 64u);  // to step 64 + window
  std::vector<msg::DriverCommand> all = ahead;
  all.insert(all.end(), after_64.begin(), after_64.end());
  all.insert(all.end(), rest.begin(), rest.end());
  ASSERT_EQ(all.size(), kSteps + 1);
  for (std::uint64_t k = 0; k <= kSteps; ++k) {
    ExpectCommand(all[k], k, profile(run.grid.Time(k)), run);
  }
}

TEST(AnsweringDriver, AnswersStateKWithTheCommandOfStepKPlusOneAndX0Twice) {
  constexpr std::uint64_t kSteps = 50;
  const ClosedLoop law = [](const State& x) { return 0.1 * x[0]; };
  const DriverRun run = RunOf(law, kSteps);
  const node::NodeOptions options = Options();
  runtime::SimWorld world;
  auto plant_bus = world.Join("plant", "mem");
  auto driver_bus = world.Join("driver", "mem");
  std::vector<msg::DriverCommand> answers, unasked;
  Driven driven;
  world.Hold();
  world.Spawn("plant", [&] {
    FakePlant plant(plant_bus.get(), options, run.parameter_hash, run.grid, msg::kReadsDriver);
    std::string error;
    EXPECT_TRUE(plant.Start({msg::kRoleDriver}, &error)) << error;
    msg::DriverCommand c;
    for (std::uint64_t k = 0; k <= 1; ++k) {  // g(x_0) for steps 0 and 1
      EXPECT_TRUE(plant.TakeFrom(k, &c)) << "no command of step " << k;
      answers.push_back(c);
    }
    // Nothing new without a state: its last command, re-sent while it waits.
    plant.CollectFor(1s, &unasked);
    plant.PublishState(0, run.initial_state);  // answered already
    for (std::uint64_t k = 1; k < kSteps; ++k) {
      plant.PublishState(k, StateOf(k));
      EXPECT_TRUE(plant.TakeFrom(k + 1, &c)) << "no answer to state " << k;
      answers.push_back(c);
    }
    plant.End();
    return 0;
  });
  world.Spawn("driver", [&] {
    AnsweringDriver role(options, run);
    driven = Drive(&role, driver_bus.get());
    return driven.ok ? 0 : 1;
  });
  world.Release();
  const std::map<std::string, int> codes = world.JoinAll();
  EXPECT_EQ(codes.at("driver"), 0);
  ASSERT_EQ(answers.size(), kSteps + 1);
  ExpectCommand(answers[0], 0, law(run.initial_state), run);
  ExpectCommand(answers[1], 1, law(run.initial_state), run);
  for (std::uint64_t k = 1; k < kSteps; ++k) {
    ExpectCommand(answers[k + 1], k + 1, law(StateOf(k)), run);
  }
  ASSERT_FALSE(unasked.empty());  // re-sent every 100 ms
  for (const msg::DriverCommand& c : unasked) EXPECT_EQ(c.header().step(), 1u);
}

TEST(AnsweringDriver, StartedAfterItsPlantsStartItJoinsUnderWayAndOwnsTheTopicFromItsFirstAnswer) {
  // Without --rejoin: it hears the plant's start in Activate, before its writer exists; were its
  // writer there before it had a state to answer, a stronger one would silence the driver that
  // steers.
  constexpr std::uint64_t kSteps = 30;
  constexpr std::uint64_t kFirst = 10;  // the first state it hears
  const ClosedLoop law = [](const State& x) { return 0.1 * x[0]; };
  const DriverRun run = RunOf(law, kSteps);
  const node::NodeOptions options = Options();
  runtime::SimWorld world;
  auto plant_bus = world.Join("plant", "mem");
  auto driver_bus = world.Join("driver", "mem");
  std::vector<msg::DriverCommand> answers;
  int writers_at_ready = -1;
  int writers_after = -1;
  Driven driven;
  const std::string log = LogOf([&] {
    world.Hold();
    world.Spawn("plant", [&] {
      FakePlant plant(plant_bus.get(), options, run.parameter_hash, run.grid, msg::kReadsDriver);
      std::string error;
      EXPECT_TRUE(plant.Start({}, &error)) << error;  // alone
      EXPECT_TRUE(plant.AwaitReady(msg::kRoleDriver, &error)) << error;
      writers_at_ready = plant.writers();
      msg::DriverCommand c;
      for (std::uint64_t k = kFirst; k < kSteps; ++k) {
        plant.PublishState(k, StateOf(k));
        EXPECT_TRUE(plant.TakeFrom(k + 1, &c)) << "no answer to state " << k;
        answers.push_back(c);
        if (k == kFirst) writers_after = plant.writers();
      }
      plant.End();
      return 0;
    });
    world.Spawn("driver", [&] {
      driver_bus->clock().SleepUntil(driver_bus->clock().Now() + 100ms);  // the run under way
      AnsweringDriver role(options, run);
      driven = Drive(&role, driver_bus.get());
      return driven.ok ? 0 : 1;
    });
    world.Release();
    EXPECT_EQ(world.JoinAll().at("driver"), 0);
  });
  EXPECT_NE(log.find("the run started without this driver: it joins under way"), std::string::npos)
      << log;
  EXPECT_NE(log.find("rejoining at step " + std::to_string(kFirst + 1)), std::string::npos) << log;
  EXPECT_EQ(writers_at_ready, 0);  // ready, and no writer yet
  EXPECT_EQ(writers_after, 1);
  ASSERT_EQ(answers.size(), kSteps - kFirst);
  for (std::uint64_t i = 0; i < answers.size(); ++i) {
    ExpectCommand(answers[i], kFirst + i + 1, law(StateOf(kFirst + i)), run);
  }
}

// A person who steers from t_from to t_to (0.03 rad meanwhile).
class PersonAtTheWheel final : public HumanInput {
 public:
  PersonAtTheWheel(double from_s, double to_s) : from_s_(from_s), to_s_(to_s) {}
  bool Poll(double t_s, std::string* /*error*/) override {
    t_s_ = t_s;
    return true;
  }
  double delta_rad() const override { return 0.03; }
  bool engaged() const override { return t_s_ >= from_s_ && t_s_ < to_s_; }

 private:
  double from_s_, to_s_, t_s_ = 0.0;
};

TEST(AnsweringDriver, APersonsWriterExistsOnlyWhileTheyTakeOver) {
  constexpr std::uint64_t kSteps = 30;
  PersonAtTheWheel person(0.0095, 0.0195);  // steps 10 to 19
  const DriverRun run = RunOf(static_cast<HumanInput*>(&person), kSteps);
  const node::NodeOptions options = Options();
  runtime::SimWorld world;
  auto plant_bus = world.Join("plant", "mem");
  auto driver_bus = world.Join("driver", "mem");
  std::vector<msg::DriverCommand> got;
  std::vector<int> writers;  // matched after each state
  Driven driven;
  const std::string log = LogOf([&] {
    world.Hold();
    world.Spawn("plant", [&] {
      FakePlant plant(plant_bus.get(), options, run.parameter_hash, run.grid, msg::kReadsDriver);
      std::string error;
      EXPECT_TRUE(plant.Start({msg::kRoleDriver}, &error)) << error;
      msg::DriverCommand c;
      for (std::uint64_t k = 0; k < kSteps; ++k) {
        plant.PublishState(k, StateOf(k));
        // Its answer, if it steers at t_k+1: the plant waits 100 ms for it.
        if (plant.TakeFrom(k + 1, &c, 100ms)) got.push_back(c);
        writers.push_back(plant.writers());
      }
      plant.End();
      return 0;
    });
    world.Spawn("driver", [&] {
      AnsweringDriver role(options, run);
      driven = Drive(&role, driver_bus.get());
      return driven.ok ? 0 : 1;
    });
    world.Release();
    EXPECT_EQ(world.JoinAll().at("driver"), 0);
  });
  EXPECT_NE(log.find("taking over at step 10 (strength 10)"), std::string::npos) << log;
  EXPECT_NE(log.find("handing back at step 20"), std::string::npos) << log;
  ASSERT_EQ(got.size(), 10u);
  for (std::uint64_t i = 0; i < got.size(); ++i) ExpectCommand(got[i], 10 + i, 0.03, run);
  // The answer to state k is the command of step k + 1: a writer from state 9 to state 18.
  for (std::uint64_t k = 0; k < kSteps; ++k) {
    EXPECT_EQ(writers[k], k >= 9 && k < 19 ? 1 : 0) << "after state " << k;
  }
}

}  // namespace
}  // namespace roadrig::driver_node
