#include "driver/node/open_loop_driver.h"

#include <variant>

#include "driver/node/driver_common.h"

namespace roadrig::driver_node {

OpenLoopDriver::OpenLoopDriver(const node::NodeOptions& options, const DriverRun& run)
    : options_(options), run_(run), profile_(std::get<OpenLoop>(run.law)) {}

void OpenLoopDriver::Configure(runtime::Bus* bus, runtime::ProcessContext* process) {
  process_ = process;
  control_ = MakeDriverControl(bus, process, options_, run_, msg::kReadsProgress);
  writer_ = MakeCommandWriter(bus, run_);
  pacer_ =
      node::Pacer::Create(bus, process, node::kProducerWindow, options_.realtime, control_.get());
  status_ = MakeDriverStatus(bus, process, run_);
}

bool OpenLoopDriver::Activate(std::string* error) {
  return node::StartProducing(options_, control_.get(), status_.get(), writer_.get(),
                              msg::kReadsDriver, error) &&
         pacer_->FirstStep(options_, run_.grid.steps, &k_, error);
}

// Step k_ of the profile, inside the window ahead of the plant.
runtime::Role::StepResult OpenLoopDriver::Step(const runtime::StepTime& time, std::string* error) {
  if (k_ > run_.grid.steps) {
    pacer_.reset();  // all published: stop reading the progress topic
    return StepResult::kDone;
  }
  if (const auto wait = pacer_->Wait(k_, time.period, writer_.get(), error)) return *wait;
  status_->BeginStep();
  const double delta = profile_(run_.grid.Time(k_));
  status_->Measure(k_);
  if (!node::PublishBlocking(*process_, writer_.get(), CommandOf(options_, run_, k_, delta),
                             error)) {
    return StepResult::kFailed;
  }
  status_->Tick();
  ++k_;
  return StepResult::kProgress;
}

bool OpenLoopDriver::PeersThere(std::string* error) {
  return pacer_->PlantThere(writer_.get(), error);
}

bool OpenLoopDriver::Finish(std::string* error) {
  return node::FinishProducing(run_.grid, control_.get(), status_.get(), writer_.get(), error);
}

void OpenLoopDriver::OnFailure(const std::string& /*error*/) {
  if (status_) status_->Set(node::kStatusFailed);
}

void OpenLoopDriver::Shutdown() {
  status_.reset();
  pacer_.reset();
  writer_.reset();
  control_.reset();
}

}  // namespace roadrig::driver_node
