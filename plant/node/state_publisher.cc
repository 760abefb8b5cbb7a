#include "plant/node/state_publisher.h"

#include "plant/core/model.h"
#include "plant/integrator/integrator.h"
#include "plant/integrator/simulate.h"
#include "plant/node/adapters.h"
#include "runtime/header.h"
#include "runtime/producer.h"

namespace roadrig::plant_node {

StatePublisher::StatePublisher(const LoopSettings& settings, runtime::ProcessContext* process,
                               const StateWriters& writers)
    : settings_(settings),
      process_(process),
      writers_(writers),
      final_step_(static_cast<std::uint64_t>(
          plant::WholeSteps(settings.run.duration_s, settings.run.exchange_step_s))),
      progress_every_(settings.options.realtime ? 8 : node::kProgressEvery) {}

PublishStatus StatePublisher::Publish(std::uint64_t step, const plant::StateVector& x,
                                      const plant::InputSample& inputs, std::string* error) {
  plant::Inputs in{inputs.delta_rad, inputs.u_m, inputs.ud_m_per_s};
  plant::Outputs y;
  plant::CalcOutputs(*settings_.run.model, x, in, &y);
  const plant::StepSample s{static_cast<std::int64_t>(step), 0.0, x, in, y};
  const msg::VehicleState v = ToVehicleState(
      s,
      msg::MakeHeader(settings_.options.run_id, step, settings_.exchange_step_ns, msg::kRolePlant));
  // Back-pressure from a slow monitor blocks here (lockstep; in real time the writer keeps
  // the last 1024 and never blocks); a write that times out is tried again while the readers
  // are there.
  while (!writers_.state->Write(v)) {
    // A reader that died holds the history until its participant's lease ends; a vanished
    // input peer is found sooner by its liveliness.
    if (give_up_ && give_up_(step, error)) return PublishStatus::kGaveUp;
    if (process_->stop_requested() || writers_.state->matched() == 0) {
      *error = "cannot publish the state of step " + std::to_string(step) +
               (writers_.state->matched() == 0 ? ": its readers are gone" : "");
      return PublishStatus::kCannotWrite;
    }
  }
  if (step % progress_every_ == 0) {
    // Not at the last step: an answering driver leaves once it answered the state before, and
    // the end of the run counts the monitors' readers then (PlantRole::Finish). Checked at the
    // last step, a run of N steps, N a multiple of the progress interval, would fail here,
    // blaming its monitor.
    if (step < final_step_) {
      const PublishStatus readers = StateReadersThere(step, required_state_readers_, error);
      if (readers != PublishStatus::kOk) return readers;
      NoteStateReaders(step);
    }
    PublishProgress(step);
  }
  return PublishStatus::kOk;
}

PublishStatus StatePublisher::PublishFinal(std::uint64_t step, const plant::StateVector& x,
                                           const plant::InputSample& inputs, std::string* error) {
  const PublishStatus published = Publish(step, x, inputs, error);
  if (published == PublishStatus::kOk && step % progress_every_ != 0) PublishProgress(step);
  return published;
}

PublishStatus StatePublisher::StateReadersThere(std::uint64_t step, int required,
                                                std::string* error) const {
  if (required == 0) return PublishStatus::kOk;
  const int matched = writers_.state->matched();
  if (matched >= required) return PublishStatus::kOk;
  *error = "a reader of the state topic vanished by step " + std::to_string(step) + " (" +
           std::to_string(matched) + " of " + std::to_string(required) +
           " left): the monitor's process or host is gone, and the run's recording is "
           "incomplete";
  return PublishStatus::kReaderVanished;
}

// An optional monitor (no required readers): one that leaves is an event, and the run goes
// on; one that joins later counts from then on.
void StatePublisher::NoteStateReaders(std::uint64_t step) {
  if (required_state_readers_ > 0) return;
  const int matched = writers_.state->matched();
  if (matched < state_readers_seen_ && events_) {
    events_(step, {msg::kEventPeerVanished, msg::kRoleMonitor,
                   "a reader of the state topic left (a monitor's process or host is gone); "
                   "the run goes on without it"});
  }
  state_readers_seen_ = matched;
}

// Keep last 1: never blocks on a reader.
void StatePublisher::PublishProgress(std::uint64_t step) {
  msg::Progress p;
  p.header(
      msg::MakeHeader(settings_.options.run_id, step, settings_.exchange_step_ns, msg::kRolePlant));
  writers_.progress->Write(p);
}

}  // namespace roadrig::plant_node
