#pragma once
// The open-loop driver role: a scripted steering profile, published for every exchange step
// inside the producers' window ahead of the plant (runtime/producer.h), as the road's profile is.

#include <cstdint>
#include <memory>
#include <string>

#include "driver/node/driver_node.h"
#include "runtime/bus.h"
#include "runtime/control.h"
#include "runtime/lifecycle.h"
#include "runtime/producer.h"

namespace roadrig::driver_node {

/// Publishes delta_k = profile(t_k) for k = 0..N, never more than node::kProducerWindow steps
/// ahead of the plant's progress; with --rejoin from node::kRejoinMargin steps after it. Its
/// writer exists from Configure to Shutdown. `run.law` holds an OpenLoop (std::bad_variant_access
/// otherwise); `run` outlives the role. DriverSetup::answer_states is AnsweringDriver's.
class OpenLoopDriver final : public runtime::Role {
 public:
  OpenLoopDriver(const node::NodeOptions& options, const DriverRun& run);

  void Configure(runtime::Bus* bus, runtime::ProcessContext* process) override;
  bool Activate(std::string* error) override;
  StepResult Step(const runtime::StepTime& time, std::string* error) override;
  bool PeersThere(std::string* error) override;
  std::string Awaited() const override { return node::Pacer::Awaited(k_); }
  double patience_s() const override { return options_.peer_timeout_s; }
  bool Finish(std::string* error) override;
  bool Refused() const override { return control_ != nullptr && control_->refused(); }
  bool Rejoin() const override { return control_ != nullptr && control_->rejoin(); }
  void OnFailure(const std::string& error) override;
  void Shutdown() override;

 private:
  const node::NodeOptions options_;  // a copy: the maker's options die with its call
  const DriverRun& run_;
  const OpenLoop& profile_;
  runtime::ProcessContext* process_ = nullptr;
  std::unique_ptr<node::Control> control_;
  std::unique_ptr<runtime::Writer<msg::DriverCommand>> writer_;
  std::unique_ptr<node::Pacer> pacer_;
  std::unique_ptr<node::StatusReporter> status_;
  std::uint64_t k_ = 0;  // the next step to publish
};

}  // namespace roadrig::driver_node
