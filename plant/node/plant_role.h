#pragma once
// The plant role: the clock of the run, its start-up barrier, one exchange step at a time with
// the samples the exchange contract needs (docs/model.md 10), and the run's end.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "plant/core/state.h"
#include "plant/integrator/input_source.h"
#include "plant/integrator/stepper.h"
#include "plant/node/input_admission.h"
#include "plant/node/plant_account.h"
#include "plant/node/plant_loop.h"
#include "plant/node/plant_node.h"
#include "plant/node/realtime.h"
#include "plant/node/state_publisher.h"
#include "runtime/bus.h"
#include "runtime/clock.h"
#include "runtime/control.h"
#include "runtime/lifecycle.h"
#include "runtime/node_common.h"
#include "runtime/status.h"

namespace roadrig::plant_node {

/// The start-up barrier (every peer ready with the run's parameter hash, every reader of its
/// topics matched), then one exchange step at a time (communicate: gather the samples of step k,
/// those of k - 1 gathered the step before; compute: integrate [t_k-1, t_k] with both, never
/// touching the network; communicate: publish the state of k), then the state of N, the account,
/// the metrics and the end. In real time each step begins at its absolute deadline (Deadline:
/// runtime::RunRole sleeps to it) and takes what is there, the input policy covering the rest;
/// in lockstep it waits for the samples. Its loop is three parts it composes: the input admission,
/// the plant's account and the state publisher; what the admission and the publisher notice goes
/// into the account through the role. Configure makes every endpoint and the integration (a grid
/// that does not fit throws runtime::Error); the loop's parts are made in Activate. `run` outlives
/// the role.
class PlantRole final : public runtime::Role {
 public:
  PlantRole(const node::NodeOptions& options, const PlantRun& run);

  void Configure(runtime::Bus* bus, runtime::ProcessContext* process) override;
  bool Activate(std::string* error) override;
  StepResult Step(const runtime::StepTime& time, std::string* error) override;
  std::optional<runtime::TimePoint> Deadline() const override;
  bool PeersThere(std::string* error) override;
  std::string Awaited() const override;
  std::string Failure(const std::string& what) override;
  double patience_s() const override { return options_.peer_timeout_s; }
  bool Finish(std::string* error) override;
  void AfterEnd() override;
  bool Refused() const override { return control_ != nullptr && control_->refused(); }
  bool Rejoin() const override { return control_ != nullptr && control_->rejoin(); }
  void OnFailure(const std::string& error) override;
  void Shutdown() override;

 private:
  // The control messages of the others during the run: a plant that started on this run id
  // before this one (neither heard the other at the barrier) takes it, and this one gives way
  // (Control::FromPlant). Other errors of a peer's message end nothing here (the exchange
  // watches the peers).
  static constexpr std::int64_t kHearEvery = 256;
  bool HearOthers(std::string* error);

  static bool Barrier(const std::string& what, std::string* error);

  // The loop's parts, made at the start (Activate). The account is told what the admission
  // and the publisher notice; the status topic carries the account's fields.
  void MakeLoop();

  // The account so far, with the input gates' counts.
  msg::PlantReport Report(std::uint64_t step) const;

  void PrintDone() const;

  const node::NodeOptions options_;  // a copy: the maker's options die with its call
  const PlantRun& run_;
  const long long steps_;
  const std::int64_t step_ns_;
  runtime::ProcessContext* process_ = nullptr;
  std::unique_ptr<node::Control> control_;
  std::unique_ptr<runtime::Writer<msg::VehicleState>> state_;
  std::unique_ptr<runtime::Writer<msg::RunMetrics>> metrics_;
  std::unique_ptr<runtime::Reader<msg::RoadSample>> road_;
  std::unique_ptr<runtime::Reader<msg::DriverCommand>> driver_;
  std::unique_ptr<runtime::Writer<msg::Progress>> progress_;
  std::unique_ptr<runtime::Writer<msg::PlantReport>> report_;
  std::unique_ptr<node::StatusReporter> status_;
  std::unique_ptr<plant::ExchangeStepper> stepper_;
  std::unique_ptr<LoopLog> loop_log_;
  std::unique_ptr<PlantAccount> account_;
  std::unique_ptr<InputAdmission> admission_;
  std::unique_ptr<StatePublisher> publisher_;
  std::optional<DeadlineClock> deadlines_;  // real time: made at the start
  std::uint64_t due_ = 0;                   // the step whose inputs are gathered next
  runtime::TimePoint loop_start_;
  long long k_ = 0;           // the step the stepper has reached
  plant::InputSample at_k_;   // the inputs of step due_ - 2 (the integration's start)
  plant::InputSample at_k1_;  // of due_ - 1: the last resolved
};

}  // namespace roadrig::plant_node
