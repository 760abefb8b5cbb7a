#include "road/node/road_node.h"

#include "road/node/adapters.h"
#include "runtime/header.h"
#include "runtime/lifecycle.h"
#include "runtime/status.h"

namespace roadrig::road_node {

namespace {

// The road role: publishes the sample of every exchange step 0..N inside the producers' window
// ahead of the plant (runtime/producer.h), blocking on the readers' back-pressure.
class RoadRole final : public runtime::Role {
 public:
  RoadRole(const node::NodeOptions& options, const node::ExchangeGrid& grid, std::string hash,
           RoadProfile profile, RoadIdentity identity = {})
      : options_(options),
        grid_(grid),
        hash_(std::move(hash)),
        profile_(std::move(profile)),
        identity_(std::move(identity)) {}

  void Configure(runtime::Bus* bus) override {
    bus_ = bus;
    control_ =
        node::Control::Create(bus, msg::kRoleRoad, hash_, grid_.steps, grid_.exchange_step_ns,
                              msg::kReadsProgress, options_.realtime);
    control_->Apply(options_);
    control_->SetIdentity(identity_.name,
                          identity_.scenario_profile ? msg::kSourceScenario : msg::kSourceExternal);
    writer_ = std::make_unique<runtime::Writer<msg::RoadSample>>(bus);
    pacer_ = node::Pacer::Create(bus, node::kProducerWindow, options_.realtime, control_.get());
    status_ = node::StatusReporter::Create(bus, msg::kRoleRoad, grid_.exchange_step_ns);
  }

  bool Activate(std::string* error) override {
    return node::StartProducing(options_, control_.get(), status_.get(), writer_.get(),
                                msg::kReadsRoad, error) &&
           pacer_->FirstStep(options_, grid_.steps, &k_, error);
  }

  StepResult Step(std::string* error) override {
    if (k_ > grid_.steps) {
      pacer_.reset();  // all published: stop reading the progress topic
      return StepResult::kDone;
    }
    if (bus_->stop_requested()) {  // every step, not only while waiting
      *error = "stopped";
      return StepResult::kFailed;
    }
    if (!pacer_->Allow(k_, writer_.get(), options_.peer_timeout_s, error)) {
      return StepResult::kFailed;
    }
    status_->BeginStep();
    const msg::RoadSample s =
        ToRoadSample(profile_(grid_.Time(k_)),
                     msg::MakeHeader(options_.run_id, k_, grid_.exchange_step_ns, msg::kRoleRoad));
    status_->Measure(k_);
    if (!node::PublishBlocking(*bus_, writer_.get(), s, error)) return StepResult::kFailed;
    status_->Tick();
    ++k_;
    return StepResult::kContinue;
  }

  bool Finish(std::string* error) override {
    return node::FinishProducing(grid_, control_.get(), status_.get(), writer_.get(), error);
  }

  bool Refused() const override { return control_ != nullptr && control_->refused(); }
  bool Rejoin() const override { return control_ != nullptr && control_->rejoin(); }
  void OnFailure(const std::string& /*error*/) override {
    if (status_) status_->Set(node::kStatusFailed);
  }

  void Shutdown() override {
    status_.reset();
    pacer_.reset();
    writer_.reset();
    control_.reset();
  }

 private:
  const node::NodeOptions options_;  // a copy: the maker's options die with its call
  const node::ExchangeGrid grid_;
  const std::string hash_;
  const RoadProfile profile_;
  const RoadIdentity identity_;
  runtime::Bus* bus_ = nullptr;
  std::unique_ptr<node::Control> control_;
  std::unique_ptr<runtime::Writer<msg::RoadSample>> writer_;
  std::unique_ptr<node::Pacer> pacer_;
  std::unique_ptr<node::StatusReporter> status_;
  std::uint64_t k_ = 0;  // the next step to publish
};

}  // namespace

int RunRoad(runtime::Bus* bus, const node::NodeOptions& options, const node::ExchangeGrid& grid,
            const std::string& parameter_hash, const RoadProfile& profile) {
  RoadRole role(options, grid, parameter_hash, profile);
  return runtime::RunRole(&role, bus);
}

int RunRoad(const runtime::BusJoiner& join, const node::NodeOptions& options,
            const node::ExchangeGrid& grid, const std::string& parameter_hash,
            const RoadProfile& profile) {
  return runtime::RunRejoiningRole(
      runtime::MakerOf<RoadRole>(options, grid, parameter_hash, profile), join);
}

runtime::RoleMaker RoadRoleMaker(const node::NodeOptions& options, const node::ExchangeGrid& grid,
                                 const std::string& parameter_hash, const RoadProfile& profile,
                                 const RoadIdentity& identity) {
  return runtime::MakerOf<RoadRole>(options, grid, parameter_hash, profile, identity);
}

}  // namespace roadrig::road_node
