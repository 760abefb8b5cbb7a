#include "runtime/status.h"

#include "runtime/header.h"

namespace roadrig::node {

const char* StatusStateName(std::uint32_t state) {
  switch (state) {
    case kStatusConfigured:
      return "configured";
    case kStatusReady:
      return "ready";
    case kStatusRunning:
      return "running";
    case kStatusDone:
      return "done";
    case kStatusFailed:
      return "failed";
    default:
      return "unknown";
  }
}

std::unique_ptr<StatusReporter> StatusReporter::Create(runtime::Bus* bus,
                                                       runtime::ProcessContext* process,
                                                       msg::Role role,
                                                       std::int64_t exchange_step_ns) {
  std::unique_ptr<StatusReporter> r(new StatusReporter());
  r->clock_ = &process->clock();
  r->writer_ = std::make_unique<runtime::Writer<msg::ProcessStatus>>(bus);
  r->role_ = role;
  r->step_ns_ = exchange_step_ns;
  r->run_id_ = process->run_id();
  return r;
}

void StatusReporter::Set(StatusState state) {
  state_ = state;
  Publish();
}

void StatusReporter::Measure(std::uint64_t steps_done) {
  times_.Add(clock_->Now() - begin_);
  steps_done_ = steps_done;
}

void StatusReporter::Tick() {
  if (clock_->Now() - last_publish_ >= std::chrono::milliseconds(500)) {
    Publish();
  }
}

void StatusReporter::Publish() {
  msg::ProcessStatus s;
  s.header(msg::MakeHeader(run_id_, steps_done_, step_ns_, role_));
  s.state(state_);
  s.steps_done(steps_done_);
  s.step_compute_p50_us(times_.QuantileUs(0.5));
  s.step_compute_p99_us(times_.QuantileUs(0.99));
  s.step_compute_max_us(times_.MaxUs());
  s.late_samples(late_);
  if (extra_) extra_(&s);
  writer_->Write(s);  // the control profile does not block: keep last 1
  last_publish_ = clock_->Now();
}

}  // namespace roadrig::node
