// runtime/lifecycle.h: the order RunRole drives a role through, when the outcome is final
// (on_teardown) relative to what the role still does, and the time RunRole owns between the
// steps (a paced role's deadlines; a waiting role's stop, peers and patience), on the simulated
// clock of the in-memory bus.
#include "runtime/lifecycle.h"

#include <gtest/gtest.h>

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "runtime/memory_bus.h"

namespace roadrig::runtime {
namespace {

class Recorder final : public Role {
 public:
  Recorder(std::vector<std::string>* calls, bool finish_ok)
      : calls_(calls), finish_ok_(finish_ok) {}
  void Configure(Bus* /*bus*/, ProcessContext* /*process*/) override {
    calls_->push_back("Configure");
  }
  bool Activate(std::string* /*error*/) override {
    calls_->push_back("Activate");
    return true;
  }
  StepResult Step(const StepTime& /*time*/, std::string* /*error*/) override {
    calls_->push_back("Step");
    return ++steps_ < 2 ? StepResult::kProgress : StepResult::kDone;
  }
  bool PeersThere(std::string* /*error*/) override { return true; }
  std::string Awaited() const override { return "nothing"; }
  double patience_s() const override { return 1.0; }
  bool Finish(std::string* error) override {
    calls_->push_back("Finish");
    if (!finish_ok_) *error = "the last states were not acknowledged";
    return finish_ok_;
  }
  void AfterEnd() override { calls_->push_back("AfterEnd"); }
  void OnFailure(const std::string& /*error*/) override { calls_->push_back("OnFailure"); }
  void Shutdown() override { calls_->push_back("Shutdown"); }

 private:
  std::vector<std::string>* calls_;
  bool finish_ok_;
  int steps_ = 0;
};

// RunRole of `role` as process "p" of a simulated world: its exit code.
int RunInWorld(Role* role, const std::function<void(int)>& on_teardown = {},
               const std::function<void(SimWorld*)>& meanwhile = {}) {
  SimWorld world;
  std::unique_ptr<Joined> bus = world.Join("p", "lifecycle");
  int code = -1;
  world.Hold();  // the clock waits for `meanwhile`
  world.Spawn("p", [&] { return code = RunRole(role, bus.get(), on_teardown); });
  if (meanwhile) meanwhile(&world);
  world.Release();
  world.JoinAll();
  return code;
}

TEST(Lifecycle, TheOutcomeIsFinalBeforeWhatTheRoleDoesAfterItsEnd) {
  std::vector<std::string> calls;
  Recorder role(&calls, true);
  const int code = RunInWorld(&role, [&](int c) { calls.push_back("final " + std::to_string(c)); });
  EXPECT_EQ(code, 0);
  const std::vector<std::string> expected{"Configure", "Activate", "Step",     "Step",
                                          "Finish",    "final 0",  "AfterEnd", "Shutdown"};
  EXPECT_EQ(calls, expected);
}

TEST(Lifecycle, AFinishThatFailsIsToldAndHasNoAfterEnd) {
  std::vector<std::string> calls;
  Recorder role(&calls, false);
  const int code = RunInWorld(&role, [&](int c) { calls.push_back("final " + std::to_string(c)); });
  EXPECT_EQ(code, 1);
  const std::vector<std::string> expected{"Configure", "Activate",  "Step",    "Step",
                                          "Finish",    "OnFailure", "final 1", "Shutdown"};
  EXPECT_EQ(calls, expected);
}

// A role whose steps are paced on deadlines 10 ms apart; step 2 overruns its slot by 5 ms.
class Paced final : public Role {
 public:
  std::vector<StepTime> times;
  std::optional<TimePoint> start;
  void Configure(Bus* /*bus*/, ProcessContext* /*process*/) override {}
  bool Activate(std::string* /*error*/) override { return true; }
  StepResult Step(const StepTime& time, std::string* /*error*/) override {
    if (!start) start = time.now;
    times.push_back(time);
    if (times.size() == 6) return StepResult::kDone;
    if (times.size() == 3) clock->SleepUntil(time.now + std::chrono::milliseconds(15));
    return StepResult::kProgress;
  }
  std::optional<TimePoint> Deadline() const override {
    if (!start) return std::nullopt;  // the first step at once
    return *start + std::chrono::milliseconds(10) * static_cast<int>(times.size());
  }
  bool PeersThere(std::string* /*error*/) override { return true; }
  std::string Awaited() const override { return "its deadline"; }
  bool Finish(std::string* /*error*/) override { return true; }
  double patience_s() const override { return 1.0; }
  void OnFailure(const std::string& /*error*/) override {}
  void Shutdown() override {}
  Clock* clock = nullptr;
};

TEST(Lifecycle, APacedRoleStepsAtItsDeadlinesAndAnOverrunIsAMiss) {
  SimWorld world;
  std::unique_ptr<Joined> bus = world.Join("p", "lifecycle");
  Paced role;
  role.clock = &bus->clock();
  int code = -1;
  world.Spawn("p", [&] { return code = RunRole(&role, bus.get()); });
  world.JoinAll();
  ASSERT_EQ(code, 0);
  ASSERT_EQ(role.times.size(), 6u);
  for (std::size_t i = 1; i < role.times.size(); ++i) {
    const TimePoint deadline = *role.start + std::chrono::milliseconds(10) * static_cast<int>(i);
    const StepTime& t = role.times[i];
    if (i == 3) {  // step 2 ran to start + 35 ms, past the deadline of 30 ms
      EXPECT_TRUE(t.missed);
      EXPECT_EQ(t.late, std::chrono::milliseconds(5));
      EXPECT_EQ(t.now, deadline + std::chrono::milliseconds(5));
    } else {  // slept to its deadline, not before
      EXPECT_FALSE(t.missed) << "step " << i;
      EXPECT_EQ(t.now, deadline) << "step " << i;
      EXPECT_EQ(t.late, std::chrono::nanoseconds(0)) << "step " << i;
    }
  }
}

// A role that waits for something that never comes, each step a wait of the period.
class Waiting final : public Role {
 public:
  explicit Waiting(bool peers_there) : peers_there_(peers_there) {}
  int steps = 0;
  std::string failed;
  void Configure(Bus* /*bus*/, ProcessContext* process) override { process_ = process; }
  bool Activate(std::string* /*error*/) override { return true; }
  StepResult Step(const StepTime& time, std::string* /*error*/) override {
    ++steps;
    EXPECT_EQ(time.period, kWaitSlice);
    process_->clock().SleepUntil(time.now + time.period);
    return StepResult::kWaiting;
  }
  bool PeersThere(std::string* error) override {
    if (peers_there_ || steps < 3) return true;
    *error = "the plant vanished";
    return false;
  }
  std::string Awaited() const override { return "state for step 7"; }
  bool Finish(std::string* /*error*/) override { return true; }
  double patience_s() const override { return 1.0; }
  std::string Failure(const std::string& what) override { return what + "; so it goes"; }
  void OnFailure(const std::string& error) override { failed = error; }
  void Shutdown() override {}

 private:
  bool peers_there_;
  ProcessContext* process_ = nullptr;
};

TEST(Lifecycle, AWaitingRoleFailsOnceItsPatienceIsOverNamingWhatItAwaited) {
  Waiting role(true);
  EXPECT_EQ(RunInWorld(&role), 1);
  EXPECT_EQ(role.failed, "no state for step 7 within 1.000000 s; so it goes");
  EXPECT_EQ(role.steps, 11);  // the eleventh wait of 100 ms is the first past 1 s
}

TEST(Lifecycle, AWaitingRoleWhosePeerVanishedFailsNamingIt) {
  Waiting role(false);
  EXPECT_EQ(RunInWorld(&role), 1);
  EXPECT_EQ(role.failed, "the plant vanished");
  EXPECT_EQ(role.steps, 3);
}

TEST(Lifecycle, AStopEndsTheStepsAsTheRoleTellsIt) {
  Waiting role(true);
  EXPECT_EQ(RunInWorld(&role, {}, [](SimWorld* world) { world->Stop("p"); }), 1);
  EXPECT_EQ(role.failed, "stopped; so it goes");
  EXPECT_LT(role.steps, 11);
}

TEST(Lifecycle, AWaitOutsideTheStepsEndsWithItsAttemptTheStopOrItsTimeout) {
  SimWorld world;
  std::unique_ptr<Joined> bus = world.Join("p", "lifecycle");
  Waited done = Waited::kTimedOut;
  Waited timed_out = Waited::kDone;
  TimePoint timed_out_at;
  const TimePoint start = world.Now();
  world.Spawn("p", [&] {
    int attempts = 0;
    done = WaitWithin(*bus, std::chrono::seconds(1), [&](std::chrono::nanoseconds slice) {
      bus->clock().SleepUntil(bus->clock().Now() + slice);
      return ++attempts == 3;
    });
    timed_out = WaitWithin(*bus, std::chrono::milliseconds(250), [&](std::chrono::nanoseconds s) {
      bus->clock().SleepUntil(bus->clock().Now() + s);
      return false;
    });
    timed_out_at = world.Now();
    return 0;
  });
  world.JoinAll();
  EXPECT_EQ(done, Waited::kDone);
  EXPECT_EQ(timed_out, Waited::kTimedOut);
  // 300 ms of attempts, then 250 ms: the last attempt cut to what was left of the timeout.
  EXPECT_EQ(timed_out_at - start, std::chrono::milliseconds(550));
}

}  // namespace
}  // namespace roadrig::runtime
