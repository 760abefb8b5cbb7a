#include "plant/node/plant_role.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include "plant/node/adapters.h"
#include "runtime/barrier.h"
#include "runtime/header.h"
#include "runtime/log.h"

namespace roadrig::plant_node {

using namespace std::chrono_literals;

PlantRole::PlantRole(const node::NodeOptions& options, const PlantRun& run)
    : options_(options),
      run_(run),
      steps_(plant::WholeSteps(run.duration_s, run.exchange_step_s)),
      step_ns_(static_cast<std::int64_t>(std::llround(run.exchange_step_s * 1e9))) {}

void PlantRole::Configure(runtime::Bus* bus, runtime::ProcessContext* process) {
  process_ = process;
  control_ = node::Control::Create(
      bus, process,
      {msg::kRolePlant, run_.parameter_hash, static_cast<std::uint64_t>(steps_), step_ns_,
       msg::kReadsRoad | msg::kReadsDriver, options_.realtime});
  control_->Apply(options_);
  state_ = std::make_unique<runtime::Writer<msg::VehicleState>>(bus);
  metrics_ = std::make_unique<runtime::Writer<msg::RunMetrics>>(bus);
  road_ = std::make_unique<runtime::Reader<msg::RoadSample>>(bus);
  driver_ = std::make_unique<runtime::Reader<msg::DriverCommand>>(bus);
  // Before its start no input of this run exists (its producers wait for the start): what
  // comes is another run's on this run id, dropped at the barrier so that its writers are not
  // held up by this plant (docs/protocol.md, "One run per run id").
  const auto started = [c = control_.get()](std::uint64_t /*participant*/) { return c->started(); };
  road_->AcceptOnly(started, &process->clock());
  driver_->AcceptOnly(started, &process->clock());
  control_->WhileWaiting([this] {
    road_->Hold();
    driver_->Hold();
  });
  control_->NeedsWriter([this] { return road_->matched(); }, "a writer of the road topic");
  control_->NeedsWriter([this] { return driver_->matched(); }, "a writer of the driver topic");
  progress_ = std::make_unique<runtime::Writer<msg::Progress>>(bus);
  report_ = std::make_unique<runtime::Writer<msg::PlantReport>>(bus);
  status_ = node::StatusReporter::Create(bus, process, msg::kRolePlant, step_ns_);
  // The integration, checked before anything is announced: a grid that does not fit fails.
  try {
    stepper_ = plant::ExchangeStepper::Create(
        *run_.model, {run_.integration, run_.exchange_step_s, run_.duration_s});
  } catch (const plant::IntegratorError& e) {
    throw runtime::Error(e.what());
  }
  stepper_->Reset(plant::StateVector::Zero());  // docs/model.md 4: x(0) = 0
  if (options_.realtime) {
    // After every entity (and the shared-memory segments) exists: a small RLIMIT_MEMLOCK then
    // fails here, as a warning, not in the participant's creation.
    const runtime::SchedulingRequest sched =
        PlantScheduling(run_.realtime, options_.normal_scheduler);
    const std::vector<std::string> warnings = runtime::LockMemory(sched);
    for (const std::string& w : warnings) log::Warn("{}", w);
    log::Info("real time: {}", runtime::CurrentScheduling());
  }
}

bool PlantRole::Activate(std::string* error) {
  // Every peer ready with our parameter hash, in any start order (runtime/barrier.h).
  const bool ready =
      run_.wait_for_monitor
          ? node::LeadReady(options_, control_.get(), status_.get(),
                            {msg::kRoleRoad, msg::kRoleDriver, msg::kRoleMonitor}, error)
          : node::LeadReady(options_, control_.get(), status_.get(),
                            {msg::kRoleRoad, msg::kRoleDriver}, error);
  // Every process that reads the state (or progress) topic matched before the first state.
  if (!ready ||
      !node::AwaitReaders(options_, control_.get(), state_.get(), msg::kReadsState,
                          "the state topic", error) ||
      !node::AwaitReaders(options_, control_.get(), progress_.get(), msg::kReadsProgress,
                          "the progress topic", error)) {
    return Barrier(*error, error);
  }
  node::LeadStart(control_.get(), status_.get());
  loop_start_ = process_->clock().Now();
  MakeLoop();
  if (options_.realtime) {
    deadlines_.emplace(process_->clock().Now() + std::chrono::nanoseconds(std::llround(
                                                     run_.realtime.start_delay_s * 1e9)),
                       step_ns_);
  }
  return true;
}

std::optional<runtime::TimePoint> PlantRole::Deadline() const {
  if (!deadlines_ || due_ > static_cast<std::uint64_t>(steps_)) return std::nullopt;
  return deadlines_->Deadline(due_);
}

// Exchange step j = due_: its inputs (in lockstep a wait for them), the integration of
// [t_j-1, t_j] with the inputs of both ends, and the state of step j published. The order
// (publish, the deadline's sleep, drain, watch, resolve, integrate) is the run's determinism:
// the closed-loop driver answers the state of j with its command of j + 1.
runtime::Role::StepResult PlantRole::Step(const runtime::StepTime& time, std::string* error) {
  const std::uint64_t j = due_;
  if (j > static_cast<std::uint64_t>(steps_)) return StepResult::kDone;
  if (options_.realtime) {
    account_->NoteLateness(time.late);
    if (time.missed) account_->NoteMiss(j, time.late);
    // Drain: every sample there. Watch: a vanished peer is an event (the policy holds its
    // steps meanwhile), and so is its return.
    admission_->Drain(j);
    if (const std::optional<LoopEvent> e = admission_->WatchRoad()) account_->Event(j, *e);
    if (const std::optional<LoopEvent> e = admission_->WatchDriver()) account_->Event(j, *e);
  } else {
    switch (admission_->TakeFor(j, time.period, error)) {
      case InputStatus::kReady:
        break;
      case InputStatus::kTook:
        return StepResult::kProgress;
      case InputStatus::kPeerVanished:
        loop_log_->Drain();  // the loop's lines before the failure's
        return StepResult::kFailed;
      default:
        return StepResult::kWaiting;
    }
  }
  // Resolve: the samples of step j by the input policy, and what they tell the account.
  if (admission_->Resolve(j, error) != InputStatus::kReady) {
    account_->Event(j, {msg::kEventPolicyStop, msg::kRoleNone, error->c_str()});
    loop_log_->Drain();  // the loop's lines before the failure's
    return StepResult::kFailed;
  }
  account_->NoteInputs(j, admission_->resolution());
  at_k_ = at_k1_;
  at_k1_ = admission_->sample();
  status_->BeginStep();
  if (j >= 1) {
    if (stepper_->Advance(at_k_, at_k1_) != plant::StepStatus::kOk) {
      *error = stepper_->error();
      return StepResult::kFailed;
    }
    k_ = static_cast<long long>(j);
  }
  if (j == static_cast<std::uint64_t>(steps_)) {  // the state of N is Finish's
    due_ = j + 1;
    return StepResult::kProgress;
  }
  if ((k_ & (kHearEvery - 1)) == 0 && !HearOthers(error)) return StepResult::kFailed;
  due_ = j + 1;  // from here on the step of the next inputs (the account's step on a failure)
  // The integration since the inputs is this process's compute time of a step.
  status_->Measure(j + 1);
  // The state of step j with the inputs of its step (the closed-loop driver answers it with
  // j + 1).
  const auto publish_start = process_->clock().Now();
  if (publisher_->Publish(j, stepper_->state(), at_k1_, error) != PublishStatus::kOk) {
    loop_log_->Drain();
    return StepResult::kFailed;
  }
  account_->NotePublish(process_->clock().Now() - publish_start);
  status_->Tick();  // after the state (the driver waits for it), before the deadline's sleep
  return StepResult::kProgress;
}

bool PlantRole::PeersThere(std::string* error) {
  // A vanished peer ends a lockstep run, named: its writer's liveliness (200 ms lease,
  // docs/fast-dds.md) is lost, or its participant is gone.
  if (admission_->CheckPeers(due_, error) == InputStatus::kReady) return true;
  loop_log_->Drain();
  return false;
}

std::string PlantRole::Awaited() const { return admission_->Awaited(due_); }

std::string PlantRole::Failure(const std::string& what) {
  loop_log_->Drain();  // the loop's lines before the failure's
  return what;
}

bool PlantRole::Finish(std::string* error) {
  loop_log_->Drain();  // the loop's lines before the end's
  const plant::SimulationResult result = stepper_->Finish();
  if (!result.ok) {
    *error = result.error;
    return false;
  }
  const auto n = static_cast<std::uint64_t>(steps_);
  status_->EndStep(n);  // the last step's integration
  // The inputs of step N: the samples the last step resolved.
  if (publisher_->PublishFinal(n, result.final_state, admission_->sample(), error) !=
      PublishStatus::kOk) {
    return false;
  }
  report_->Write(Report(n));
  metrics_->Write(
      ToRunMetrics(result.metrics, msg::MakeHeader(options_.run_id, n, step_ns_, msg::kRolePlant)));
  // Every state acknowledged by every reader the run requires (its monitor), or the run failed.
  // (An answering driver may have gone once it answered the last state: the monitors count.)
  const bool states_acknowledged = state_->Flush(5s);
  if (run_.wait_for_monitor &&
      publisher_->StateReadersThere(n, control_->Readers(msg::kReadsState, msg::kRoleMonitor),
                                    error) != PublishStatus::kOk) {
    return false;
  }
  if (!states_acknowledged && run_.wait_for_monitor) {
    *error = "the last states were not acknowledged by every reader within 5 s (the monitor?)";
    return false;
  }
  progress_->Flush(5s);
  report_->Flush(5s);
  metrics_->Flush(5s);
  // Done (every state of 0..N published) before the end, so the monitor hears it first.
  status_->Set(node::kStatusDone, n + 1);
  status_->Flush();
  control_->Announce(msg::kCommandEnd);
  return true;
}

// Lets the peers hear the end before the participant goes. The outcome is final by now: the
// peers leave meanwhile, and a Fast DDS assertion their leaving may trip (docs/fast-dds.md,
// "A known race") cannot fail the run.
void PlantRole::AfterEnd() {
  std::string ignored;
  control_->Pump(200ms, &ignored);
  PrintDone();
}

bool PlantRole::HearOthers(std::string* error) {
  std::string heard;
  if (control_->Pump(std::chrono::milliseconds(0), &heard) || !control_->refused()) return true;
  *error = heard;
  return false;
}

void PlantRole::OnFailure(const std::string& /*error*/) {
  if (!control_) return;  // failed in Configure: nothing announced
  // The account so far before the abort, so that the monitor has it when it hears the abort.
  if (account_) {
    loop_log_->Drain();  // the loop's lines before the failure's
    report_->Write(Report(due_));
    report_->Flush(250ms);
  }
  status_->Set(node::kStatusFailed);
  control_->Announce(msg::kCommandAbort);
}

void PlantRole::Shutdown() {
  publisher_.reset();
  admission_.reset();
  account_.reset();
  loop_log_.reset();  // writes the lines still in it
  deadlines_.reset();
  stepper_.reset();
  status_.reset();
  report_.reset();
  progress_.reset();
  driver_.reset();
  road_.reset();
  metrics_.reset();
  state_.reset();
  control_.reset();
}

bool PlantRole::Barrier(const std::string& what, std::string* error) {
  *error = "start-up barrier: " + what;
  return false;
}

void PlantRole::MakeLoop() {
  const LoopSettings settings{options_, run_, step_ns_};
  loop_log_ = std::make_unique<LoopLog>(options_.run_id);
  account_ =
      std::make_unique<PlantAccount>(settings, &process_->clock(), status_.get(), loop_log_.get());
  admission_ = std::make_unique<InputAdmission>(settings, &process_->clock(),
                                                InputReaders{road_.get(), driver_.get()},
                                                status_.get(), loop_log_.get());
  publisher_ = std::make_unique<StatePublisher>(settings, process_,
                                                StateWriters{state_.get(), progress_.get()});
  status_->SetExtra([this](msg::ProcessStatus* s) {
    account_->FillStatus(admission_->road_counts(), admission_->driver_counts(), s);
  });
  if (run_.wait_for_monitor) {
    publisher_->RequireStateReaders(control_->Readers(msg::kReadsState));
  }
  admission_->AdmitOnly([this](std::uint64_t participant, msg::Role role) {
    return control_->admission().Admitted(participant, role);
  });
  account_->IdentifyWith([this](std::uint64_t participant, msg::Role role, msg::InputSource* out) {
    return control_->admission().Identify(participant, role, out);
  });
  // Lockstep: a state write held up by a slow reader gives up once an input peer vanished.
  publisher_->GiveUpWhen([this](std::uint64_t step, std::string* error) {
    return admission_->CheckPeers(step, error) != InputStatus::kReady;
  });
  publisher_->TellEvents(
      [this](std::uint64_t step, const LoopEvent& e) { account_->Event(step, e); });
}

msg::PlantReport PlantRole::Report(std::uint64_t step) const {
  return account_->Report(step, admission_->road_counts(), admission_->driver_counts());
}

void PlantRole::PrintDone() const {
  const double loop_s =
      std::chrono::duration<double>(process_->clock().Now() - loop_start_).count();
  const PlantAccount& x = *account_;
  if (options_.realtime) {
    std::printf(
        "roadrig plant: run %s done, %lld exchange steps in real time, %.3f s; deadline misses "
        "%llu, lateness p50 %.0f us, p99 %.0f us, max %.0f us; publishing a state p50 %.0f us, "
        "p99 %.0f us, max %.0f us\n",
        options_.run_id.c_str(), steps_, loop_s, static_cast<unsigned long long>(x.misses()),
        x.lateness().QuantileUs(0.5), x.lateness().QuantileUs(0.99), x.lateness().MaxUs(),
        x.publish().QuantileUs(0.5), x.publish().QuantileUs(0.99), x.publish().MaxUs());
  } else {
    std::printf(
        "roadrig plant: run %s done, %lld exchange steps, lockstep loop %.3f s (%.0f steps/s)\n",
        options_.run_id.c_str(), steps_, loop_s, static_cast<double>(steps_) / loop_s);
  }
}

}  // namespace roadrig::plant_node
