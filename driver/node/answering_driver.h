#pragma once
// The answering driver role: the answer to every state of the plant, the command of step k + 1
// for the state of step k (docs/model.md 10), so that the owner of the driver topic can change at
// any step.

#include <array>
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "driver/node/driver_node.h"
#include "runtime/bus.h"
#include "runtime/control.h"
#include "runtime/lifecycle.h"
#include "runtime/node_common.h"
#include "runtime/status.h"

namespace roadrig::driver_node {

/// Answers state k with the command of step k + 1, and x_0 with the commands of steps 0 and 1.
/// What answers is `run.law`: a closed-loop law, g(x_k); a person (HumanInput, polled at t_k+1),
/// whose writer exists only while engaged, so that handing back hands the topic to the next
/// strongest driver at once; or an open-loop profile at t_k+1 (DriverSetup::answer_states: a
/// scripted driver that may be taken over). A driver that joins a run under way (--rejoin, or
/// its plant heard to have started without it) owns the topic only from its first answer.
/// Configure makes the control endpoints and the state reader (and a person's writer); Activate
/// listens for the plant (up to 1 s, without --rejoin), then makes the writer it allows and the
/// status. `run`, and a person, outlive the role.
class AnsweringDriver final : public runtime::Role {
 public:
  AnsweringDriver(const node::NodeOptions& options, const DriverRun& run);

  void Configure(runtime::Bus* bus, runtime::ProcessContext* process) override;
  bool Activate(std::string* error) override;
  StepResult Step(const runtime::StepTime& time, std::string* error) override;
  bool PeersThere(std::string* error) override;
  std::string Awaited() const override { return "state for step " + std::to_string(k_); }
  double patience_s() const override { return options_.peer_timeout_s; }
  bool Finish(std::string* error) override;
  bool Refused() const override { return control_ != nullptr && control_->refused(); }
  bool Rejoin() const override { return control_ != nullptr && control_->rejoin(); }
  void OnFailure(const std::string& error) override;
  void Shutdown() override;

 private:
  // How long Activate listens for the plant before a scripted driver started without --rejoin
  // makes its writer (late_).
  static constexpr std::chrono::seconds kHearPlantFor{1};

  // Whether the plant started the run without this process, heard within kHearPlantFor; `heard`:
  // what ended this process's part meanwhile (an abort, another scenario).
  bool HearWhetherUnderWay(std::string* heard);
  // A driver restarted or started while the run goes on (--rejoin, or late_), not a person.
  bool Joining() const { return (options_.rejoin || late_) && person_ == nullptr; }
  // The command of step k for the state of step k - 1 (x_0 for steps 0 and 1).
  double Command(std::uint64_t k, const std::array<double, 19>& x) const;
  bool Publish(std::uint64_t k, double delta, std::string* error);
  // A person: the input at step k, and a take-over or hand-back with it.
  bool Poll(std::uint64_t k, std::string* error);
  // A writer of the driver topic made during the run; false with `error`.
  bool MakeWriter(std::string* error);

  const node::NodeOptions options_;  // a copy: the maker's options die with its call
  const DriverRun& run_;
  HumanInput* const person_;  // the person at the wheel, when one steers
  runtime::Bus* bus_ = nullptr;
  runtime::ProcessContext* process_ = nullptr;
  std::unique_ptr<node::Control> control_;
  std::unique_ptr<runtime::Writer<msg::DriverCommand>> writer_;  // none while a person watches
  std::unique_ptr<runtime::Reader<msg::VehicleState>> states_;
  std::unique_ptr<node::StatusReporter> status_;
  std::optional<node::VanishWatch> plant_watch_;
  std::uint64_t k_ = 0;      // the state awaited
  msg::DriverCommand last_;  // the newest command sent
  bool sent_ = false;
  bool joined_ = false;  // Joining(): the writer was made at the first answer
  bool late_ = false;    // started without --rejoin, it heard the plant's start in Activate
};

}  // namespace roadrig::driver_node
