#include "road/node/road_role.h"

#include <utility>

#include "road/node/adapters.h"
#include "runtime/header.h"

namespace roadrig::road_node {

RoadRole::RoadRole(const node::NodeOptions& options, const node::ExchangeGrid& grid,
                   std::string hash, RoadProfile profile, RoadIdentity identity)
    : options_(options),
      grid_(grid),
      hash_(std::move(hash)),
      profile_(std::move(profile)),
      identity_(std::move(identity)) {}

void RoadRole::Configure(runtime::Bus* bus, runtime::ProcessContext* process) {
  process_ = process;
  control_ = node::Control::Create(bus, process,
                                   {msg::kRoleRoad, hash_, grid_.steps, grid_.exchange_step_ns,
                                    msg::kReadsProgress, options_.realtime});
  control_->Apply(options_);
  control_->SetIdentity(identity_.name,
                        identity_.scenario_profile ? msg::kSourceScenario : msg::kSourceExternal);
  writer_ = std::make_unique<runtime::Writer<msg::RoadSample>>(bus);
  pacer_ =
      node::Pacer::Create(bus, process, node::kProducerWindow, options_.realtime, control_.get());
  status_ = node::StatusReporter::Create(bus, process, msg::kRoleRoad, grid_.exchange_step_ns);
}

bool RoadRole::Activate(std::string* error) {
  return node::StartProducing(options_, control_.get(), status_.get(), writer_.get(),
                              msg::kReadsRoad, error) &&
         pacer_->FirstStep(options_, grid_.steps, &k_, error);
}

runtime::Role::StepResult RoadRole::Step(const runtime::StepTime& time, std::string* error) {
  if (k_ > grid_.steps) {
    pacer_.reset();  // all published: stop reading the progress topic
    return StepResult::kDone;
  }
  if (const auto wait = pacer_->Wait(k_, time.period, writer_.get(), error)) return *wait;
  status_->BeginStep();
  const msg::RoadSample s =
      ToRoadSample(profile_(grid_.Time(k_)),
                   msg::MakeHeader(options_.run_id, k_, grid_.exchange_step_ns, msg::kRoleRoad));
  status_->Measure(k_);
  if (!node::PublishBlocking(*process_, writer_.get(), s, error)) return StepResult::kFailed;
  status_->Tick();
  ++k_;
  return StepResult::kProgress;
}

bool RoadRole::PeersThere(std::string* error) { return pacer_->PlantThere(writer_.get(), error); }

bool RoadRole::Finish(std::string* error) {
  return node::FinishProducing(grid_, control_.get(), status_.get(), writer_.get(), error);
}

void RoadRole::OnFailure(const std::string& /*error*/) {
  if (status_) status_->Set(node::kStatusFailed);
}

void RoadRole::Shutdown() {
  status_.reset();
  pacer_.reset();
  writer_.reset();
  control_.reset();
}

}  // namespace roadrig::road_node
