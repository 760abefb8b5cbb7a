#pragma once
// The road role: the road's profile, published for every exchange step inside the producers'
// window ahead of the plant (runtime/producer.h).

#include <cstdint>
#include <memory>
#include <string>

#include "road/node/road_node.h"
#include "runtime/bus.h"
#include "runtime/control.h"
#include "runtime/lifecycle.h"
#include "runtime/node_common.h"
#include "runtime/producer.h"
#include "runtime/status.h"

namespace roadrig::road_node {

/// Publishes the sample of every exchange step 0..N, profile(t_k), never more than
/// node::kProducerWindow steps ahead of the plant's progress, blocking on the readers'
/// back-pressure; with --rejoin from node::kRejoinMargin steps after it. Its writer exists from
/// Configure to Shutdown. `identity` is what it tells the plant it is (RoadIdentity).
class RoadRole final : public runtime::Role {
 public:
  RoadRole(const node::NodeOptions& options, const node::ExchangeGrid& grid, std::string hash,
           RoadProfile profile, RoadIdentity identity = {});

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
  const node::ExchangeGrid grid_;
  const std::string hash_;
  const RoadProfile profile_;
  const RoadIdentity identity_;
  runtime::ProcessContext* process_ = nullptr;
  std::unique_ptr<node::Control> control_;
  std::unique_ptr<runtime::Writer<msg::RoadSample>> writer_;
  std::unique_ptr<node::Pacer> pacer_;
  std::unique_ptr<node::StatusReporter> status_;
  std::uint64_t k_ = 0;  // the next step to publish
};

}  // namespace roadrig::road_node
