#include "plant/integrator/stepper.h"

#include <utility>

#include "plant/integrator/run_support.h"

namespace roadrig::plant {

std::unique_ptr<ExchangeStepper> ExchangeStepper::Create(const Model& model,
                                                         const ExchangeStepperConfig& config) {
  const SimulationOptions& options = config.options;
  const long long per_exchange = WholeSteps(config.exchange_step_s, options.step_s);
  const long long exchanges = WholeSteps(config.duration_s, config.exchange_step_s);
  if (per_exchange <= 0) {
    throw IntegratorError("exchange step is not a whole number of integration steps");
  }
  if (exchanges < 0) throw IntegratorError("duration is not a whole number of exchange steps");
  if (WholeSteps(config.duration_s, options.step_s) != exchanges * per_exchange) {
    throw IntegratorError("duration is not a whole number of steps");
  }
  const long long stride = WholeSteps(options.output_interval_s, options.step_s);
  if (stride <= 0) throw IntegratorError("output interval is not a whole number of steps");
  // The integrator reads the stepper's own ExchangeInputs, so it is made once the stepper is.
  std::unique_ptr<ExchangeStepper> stepper(
      new ExchangeStepper(config, per_exchange, exchanges, stride));
  stepper->integrator_ =
      internal::MakeIntegrator(model, stepper->exchange_, stepper->config_.options);
  return stepper;
}

ExchangeStepper::ExchangeStepper(const ExchangeStepperConfig& config, long long per_exchange,
                                 long long exchange_steps, long long stride)
    : config_(config),
      per_exchange_(per_exchange),
      exchange_steps_(exchange_steps),
      stride_(stride),
      step_s_(config.options.step_s) {}

ExchangeStepper::~ExchangeStepper() = default;

StepStatus ExchangeStepper::Reset(const StateVector& x0) {
  k_ = 0;
  failed_ = false;
  trace_.clear();
  if (config_.options.keep_trace) {
    // Room for every row of the run, so that Advance never allocates.
    trace_.reserve(static_cast<std::size_t>(exchange_steps_ * per_exchange_ / stride_ + 1));
  }
  observer_ = std::make_unique<internal::RunObserver>(stride_, config_.options, &trace_);
  running_ = integrator_->Reset(x0) == StepStatus::kOk;
  if (!running_) return Fail(StepStatus::kIntegratorFailed);
  return status_ = StepStatus::kOk;
}

StepStatus ExchangeStepper::Advance(const InputSample& at_k, const InputSample& at_k1) {
  if (!running_) return Fail(StepStatus::kNotReset);
  if (failed_) return Fail(StepStatus::kIntegratorFailed);  // the message of the failure stays
  if (k_ >= exchange_steps_) return Fail(StepStatus::kPastEnd);
  exchange_.SetInterval(time_s(k_), time_s(k_ + 1), at_k, at_k1);
  if (integrator_->AdvanceTo((k_ + 1) * per_exchange_, observer_.get()) != StepStatus::kOk) {
    failed_ = true;
    return Fail(StepStatus::kIntegratorFailed);
  }
  ++k_;
  return status_ = StepStatus::kOk;
}

SimulationResult ExchangeStepper::Finish() {
  SimulationResult result;
  if (!running_) {
    Fail(StepStatus::kNotReset);
    result.error = error();
    return result;
  }
  running_ = false;
  if (failed_ || k_ < exchange_steps_) {
    Fail(failed_ ? StepStatus::kIntegratorFailed : StepStatus::kNotAtEnd);
    result.error = error();
    result.trace = std::move(trace_);
    return result;
  }
  integrator_->Observe(observer_.get());
  status_ = StepStatus::kOk;
  result.ok = true;
  result.metrics = observer_->metrics();
  result.final_state = integrator_->state();
  result.trace = std::move(trace_);
  return result;
}

std::string_view ExchangeStepper::error() const {
  switch (status_) {
    case StepStatus::kOk:
      return {};
    case StepStatus::kNotReset:
      return "no run in progress: Reset the stepper first (after Create or Finish)";
    case StepStatus::kPastEnd:
      return "Advance past the last exchange step of the run";
    case StepStatus::kNotAtEnd:
      return "the run was finished before its last exchange step";
    case StepStatus::kIntegratorFailed:
      return integrator_->error();
  }
  return {};
}

StepStatus ExchangeStepper::Fail(StepStatus status) { return status_ = status; }

}  // namespace roadrig::plant
