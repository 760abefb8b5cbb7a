#pragma once
// The plant reduced to its protocol, for a test that runs one producer or driver role alone on
// the in-memory bus (runtime/memory_bus.h): ready, the roles it waits for ready and their readers
// of its topics matched, start; then the states, progress and end a test publishes, and the
// samples of `Sample` (the role's topic) it takes. On the simulated clock "nothing for 1 s" is
// exact.

#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cstdint>
#include <initializer_list>
#include <memory>
#include <string>
#include <vector>

#include "runtime/barrier.h"
#include "runtime/bus.h"
#include "runtime/control.h"
#include "runtime/header.h"
#include "runtime/node_common.h"
#include "runtime/process_context.h"
#include "runtime/producer.h"

namespace roadrig::testing {

template <class Sample>
class FakePlant {
 public:
  /// `reads`: the msg::kReads* bit of `Sample`'s topic; `hash` and `grid` those of the run.
  /// `options` and `grid` outlive the plant.
  FakePlant(runtime::Joined* bus, const node::NodeOptions& options, const std::string& hash,
            const node::ExchangeGrid& grid, std::uint32_t reads)
      : bus_(bus),
        options_(options),
        grid_(grid),
        control_(node::Control::Create(
            bus, bus, {msg::kRolePlant, hash, grid.steps, grid.exchange_step_ns, reads, false})),
        states_(bus),
        progress_(bus),
        samples_(bus) {
    control_->Apply(options);
  }

  /// Ready, `roles` ready, their readers of the state and progress topics matched, start; false
  /// with `error`.
  bool Start(std::initializer_list<msg::Role> roles, std::string* error) {
    control_->Announce(msg::kCommandReady);
    if (control_->WaitFor(roles, msg::kCommandReady, std::chrono::seconds(10), error) !=
        node::WaitOutcome::kDone) {
      return false;
    }
    control_->admission().Admit();
    if (!node::AwaitReaders(options_, control_.get(), &states_, msg::kReadsState, "the state topic",
                            error) ||
        !node::AwaitReaders(options_, control_.get(), &progress_, msg::kReadsProgress,
                            "the progress topic", error)) {
      return false;
    }
    control_->Announce(msg::kCommandStart);
    return true;
  }
  /// From now on every sample taken is checked to be within the producers' window ahead of the
  /// progress published so far (a role paced by it: the road, an open-loop driver).
  void ExpectPaced() { paced_ = true; }
  /// A role that joins under way: until its ready is heard.
  bool AwaitReady(msg::Role role, std::string* error) {
    return control_->WaitFor({role}, msg::kCommandReady, std::chrono::seconds(10), error) ==
           node::WaitOutcome::kDone;
  }
  void PublishState(std::uint64_t k, const std::array<double, 19>& x) {
    msg::VehicleState s;
    s.header(Header(k));
    s.state(x);
    std::string error;
    EXPECT_TRUE(node::PublishBlocking(*bus_, &states_, s, &error)) << error;
  }
  void PublishProgress(std::uint64_t k) {
    msg::Progress p;
    p.header(Header(k));
    std::string error;
    EXPECT_TRUE(node::PublishBlocking(*bus_, &progress_, p, &error)) << error;
    progress_step_ = k;
  }
  /// The next sample of step `step` or later within `timeout` (re-sent copies of earlier ones
  /// skipped).
  bool TakeFrom(std::uint64_t step, Sample* s,
                std::chrono::nanoseconds timeout = std::chrono::seconds(1)) {
    while (samples_.Take(s, timeout)) {
      if (paced_) {
        EXPECT_LE(s->header().step(), progress_step_ + node::kProducerWindow);
      }
      if (s->header().step() >= step) return true;
    }
    return false;
  }
  /// Every sample until none came for 1 s, appended to `got`.
  void Collect(std::vector<Sample>* got) {
    Sample s;
    while (TakeFrom(0, &s)) got->push_back(s);
  }
  /// Every sample for the next `span`, appended to `got`.
  void CollectFor(std::chrono::nanoseconds span, std::vector<Sample>* got) {
    const runtime::TimePoint end = bus_->clock().Now() + span;
    Sample s;
    for (runtime::TimePoint now = bus_->clock().Now(); now < end; now = bus_->clock().Now()) {
      if (samples_.Take(&s, end - now)) got->push_back(s);
    }
  }
  void End() { control_->Announce(msg::kCommandEnd); }
  /// Writers of `Sample`'s topic matched.
  int writers() const { return samples_.matched(); }

 private:
  msg::CommonHeader Header(std::uint64_t k) const {
    return msg::MakeHeader(options_.run_id, k, grid_.exchange_step_ns, msg::kRolePlant);
  }
  runtime::Joined* bus_;
  const node::NodeOptions& options_;
  const node::ExchangeGrid& grid_;
  std::unique_ptr<node::Control> control_;
  runtime::Writer<msg::VehicleState> states_;
  runtime::Writer<msg::Progress> progress_;
  runtime::Reader<Sample> samples_;
  std::uint64_t progress_step_ = 0;
  bool paced_ = false;
};

}  // namespace roadrig::testing
