#include "driver/node/answering_driver.h"

#include <cmath>
#include <variant>

#include "driver/node/driver_common.h"
#include "runtime/barrier.h"
#include "runtime/log.h"
#include "runtime/producer.h"

namespace roadrig::driver_node {

namespace {

HumanInput* PersonOf(const SteeringLaw& law) {
  return std::holds_alternative<HumanInput*>(law) ? std::get<HumanInput*>(law) : nullptr;
}

}  // namespace

AnsweringDriver::AnsweringDriver(const node::NodeOptions& options, const DriverRun& run)
    : options_(options), run_(run), person_(PersonOf(run.law)) {}

void AnsweringDriver::Configure(runtime::Bus* bus, runtime::ProcessContext* process) {
  bus_ = bus;
  process_ = process;
  control_ = MakeDriverControl(bus, process, options_, run_, msg::kReadsState);
  if (person_ != nullptr) {
    // A person at the wheel steers from outside the scenario (provenance, docs/protocol.md).
    control_->SetIdentity("roadrig driver", msg::kSourceExternal);
    // Its writer is there for the barrier; the first Poll hands back unless the person steers.
    writer_ = MakeCommandWriter(bus, run_);
  }
  // Every reader exists before this process reports ready (the plant waits for them).
  states_ = std::make_unique<runtime::Reader<msg::VehicleState>>(bus);
  // Only its plant's states (docs/protocol.md, "One run per run id"), held at the barrier.
  states_->AcceptOnly(
      [c = control_.get()](std::uint64_t p) { return c->binding().FromOurPlant(p); },
      &process->clock());
  control_->WhileWaiting([r = states_.get()] { r->Hold(); });
  control_->NeedsWriter([r = states_.get()] { return r->matched(); },
                        "a writer of the state topic");
  plant_watch_.emplace(node::VanishWatch::For(&process->clock(), options_.realtime));
}

bool AnsweringDriver::Activate(std::string* error) {
  // A driver that joins a run under way owns the topic only from its first answer: were its
  // writer there before it heard a state, a stronger one would silence the driver that steers
  // while it has nothing to say, and a lockstep plant would wait forever. One started without
  // --rejoin learns that it joins under way from the plant's start on the control topic, before
  // its writer exists. Then the status, so that a failure to make the writer, like one to make
  // any endpoint, is not told to the peers (OnFailure has no status to set).
  std::string heard;
  try {
    if (person_ == nullptr && !options_.rejoin) {
      late_ = HearWhetherUnderWay(&heard);
      if (!late_) writer_ = MakeCommandWriter(bus_, run_);
    }
    status_ = MakeDriverStatus(bus_, process_, run_);
  } catch (const runtime::Error& e) {
    *error = e.what();
    return false;
  }
  if (!heard.empty()) {  // an abort or another scenario
    *error = heard;
    return false;
  }
  if (Joining()) {
    // Ready, the plant's start; the readers are awaited with the writer, at the first answer.
    if (!node::JoinStart(options_, control_.get(), status_.get(), error)) return false;
    status_->Set(node::kStatusRunning);
    k_ = 0;  // taken up from the first state heard
    return true;
  }
  if (!node::StartProducing(options_, control_.get(), status_.get(), writer_.get(),
                            msg::kReadsDriver, error)) {
    return false;
  }
  // The initial state answered twice, then one exchange step of transport delay.
  // Closed loop: delta_0 = delta_1 = g(x_0); an open-loop or human law at t_0 and t_1.
  k_ = 1;
  return Poll(0, error) && Publish(0, Command(0, run_.initial_state), error) && Poll(1, error) &&
         Publish(1, Command(1, run_.initial_state), error);
}

bool AnsweringDriver::HearWhetherUnderWay(std::string* heard) {
  // The plant's start is on the control topic (transient local): heard at once when the run is
  // under way. Meanwhile its states may arrive: held, so that no writer waits for this reader.
  const auto by = process_->clock().Now() + kHearPlantFor;
  while (control_->Last(msg::kRolePlant) == msg::kCommandNone && process_->clock().Now() < by) {
    states_->Hold();
    if (!control_->Pump(std::chrono::milliseconds(20), heard)) break;
  }
  const bool late = heard->empty() && control_->started();
  if (late) log::Info("the run started without this driver: it joins under way");
  return late;
}

// The next state of the plant, answered with the command of the step after it.
runtime::Role::StepResult AnsweringDriver::Step(const runtime::StepTime& time, std::string* error) {
  if (k_ >= run_.grid.steps) {
    states_.reset();
    return StepResult::kDone;
  }
  msg::VehicleState x;
  if (!states_->Take(&x, time.period)) {
    // No state within the period: the plant may be waiting for our last command, dropped by its
    // reader while another driver still owned the topic (a person handing back). Sent again; a
    // reader that has it counts the copy as a re-send, not a second sample.
    if (sent_ && writer_ && !node::PublishBlocking(*process_, writer_.get(), last_, error)) {
      return StepResult::kFailed;
    }
    return StepResult::kWaiting;
  }
  plant_watch_->Heard();  // a state proves the plant alive
  // The watch sees its writer's matches on every take, so that it knows the writer was there
  // when the writer leaves (VanishWatch: a writer that left has vanished at once).
  plant_watch_->Vanished(states_->alive_writers(), states_->matched());
  const std::uint64_t s = x.header().step();
  if (k_ == 0 && (options_.rejoin || late_)) {
    k_ = s;
    log::Info("rejoining at step {}", s + 1);
  }
  if (s < k_) return StepResult::kProgress;  // state 0: already answered
  if (s != k_ && !sent_) {
    // Nothing of ours on the topic yet (a person watching, not steering): the states before
    // were not ours to answer. Joined after the plant's start (its barrier waits for one ready
    // driver, not for every one), or a state writer that dropped some in real time.
    if (k_ <= 1) log::Info("watching from step {}", s);
    k_ = s;
  } else if (s != k_) {
    // In real time the state writer keeps its last 1024 and never blocks: states may be lost to
    // a driver that fell far behind; it answers from the next one it has (the plant held the
    // steps between). A short backlog is answered state by state, so that the topic stays
    // complete for the recording; the late answers count as late arrivals.
    if (!options_.realtime) {
      return Failed(
          "state of step " + std::to_string(s) + " while waiting for " + std::to_string(k_), error);
    }
    k_ = s;
  }
  if (!Poll(k_ + 1, error)) return StepResult::kFailed;
  status_->BeginStep();
  const double delta = Command(k_ + 1, x.state());
  status_->Measure(k_ + 1);
  if (!Publish(k_ + 1, delta, error)) return StepResult::kFailed;
  status_->Tick();  // after the command: the status never delays it
  ++k_;
  return StepResult::kProgress;
}

bool AnsweringDriver::PeersThere(std::string* error) {
  // The plant's state writer vanished (node::VanishWatch).
  if (!plant_watch_->Vanished(states_->alive_writers(), states_->matched())) return true;
  *error = std::string("the plant vanished (state: ") + plant_watch_->why() + ") at step " +
           std::to_string(k_);
  return false;
}

bool AnsweringDriver::Finish(std::string* error) {
  if (!writer_) {
    // A person who handed back: nothing of ours to flush; wait for the end with the others.
    status_->Set(node::kStatusDone, run_.grid.steps + 1);
    status_->Flush();
    return control_->WaitFor(
               {msg::kRolePlant}, msg::kCommandEnd,
               std::chrono::milliseconds(std::llround(options_.peer_timeout_s * 1000)),
               error) == node::WaitOutcome::kDone;
  }
  return node::FinishProducing(run_.grid, control_.get(), status_.get(), writer_.get(), error);
}

void AnsweringDriver::OnFailure(const std::string& /*error*/) {
  if (status_) status_->Set(node::kStatusFailed);
}

void AnsweringDriver::Shutdown() {
  status_.reset();
  states_.reset();
  writer_.reset();
  control_.reset();
}

double AnsweringDriver::Command(std::uint64_t k, const std::array<double, 19>& x) const {
  if (const auto* law = std::get_if<ClosedLoop>(&run_.law)) return (*law)(x);
  if (person_ != nullptr) return person_->delta_rad();
  return std::get<OpenLoop>(run_.law)(run_.grid.Time(k));
}

bool AnsweringDriver::Publish(std::uint64_t k, double delta, std::string* error) {
  if (!writer_ && Joining() && !joined_) {
    // The first answer of a driver that joined under way: its writer now, matched by every
    // reader of the topic before the answer goes.
    joined_ = true;
    if (!MakeWriter(error)) return false;
    if (!node::AwaitReaders(options_, control_.get(), writer_.get(), msg::kReadsDriver,
                            "this process's topic", error)) {
      return false;
    }
  }
  if (!writer_) return true;  // a person who handed back
  last_ = CommandOf(options_, run_, k, delta);
  sent_ = true;
  return node::PublishBlocking(*process_, writer_.get(), last_, error);
}

bool AnsweringDriver::Poll(std::uint64_t k, std::string* error) {
  if (person_ == nullptr) return true;
  if (!person_->Poll(run_.grid.Time(k), error)) return false;
  if (person_->engaged() && !writer_) {
    if (!MakeWriter(error)) return false;
    log::Info("taking over at step {} (strength {})", k, run_.setup.strength);
  } else if (!person_->engaged() && writer_) {
    // Every reader has our last commands first (a monitor may lag behind the plant), then
    // the writer goes: unmatched at once, the next strongest driver owns the topic.
    writer_->Flush(std::chrono::milliseconds(250));
    writer_.reset();
    if (sent_) log::Info("handing back at step {}", k);
    sent_ = false;
  }
  return true;
}

bool AnsweringDriver::MakeWriter(std::string* error) {
  try {
    writer_ = MakeCommandWriter(bus_, run_);
  } catch (const runtime::Error& e) {
    *error = e.what();
    return false;
  }
  return true;
}

}  // namespace roadrig::driver_node
