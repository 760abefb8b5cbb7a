#include "driver/node/driver_node.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "driver/node/adapters.h"
#include "runtime/header.h"
#include "runtime/lifecycle.h"
#include "runtime/log.h"
#include "runtime/scheduling.h"
#include "runtime/status.h"

namespace roadrig::driver_node {

namespace {

// The driver role: an open-loop profile published inside the producers' window ahead of the
// plant, or the answer to every state (a closed-loop law, a person, or a scripted profile that
// may be taken over): command k + 1 for the state of step k, x_0 answered for steps 0 and 1.
class DriverRole final : public runtime::Role {
 public:
  DriverRole(const node::NodeOptions& options, const DriverRun& run)
      : options_(options),
        run_(run),
        open_loop_(std::get_if<OpenLoop>(&run.law)),
        closed_loop_(std::get_if<ClosedLoop>(&run.law)),
        human_(std::holds_alternative<HumanInput*>(run.law) ? std::get<HumanInput*>(run.law)
                                                            : nullptr),
        answers_(closed_loop_ != nullptr || human_ != nullptr || run.setup.answer_states) {}

  void Configure(runtime::Bus* bus) override {
    bus_ = bus;
    const node::ExchangeGrid& grid = run_.grid;
    control_ = node::Control::Create(
        bus, msg::kRoleDriver, run_.parameter_hash, grid.steps, grid.exchange_step_ns,
        answers_ ? msg::kReadsState : msg::kReadsProgress, options_.realtime);
    control_->Apply(options_);
    // A person at the wheel steers from outside the scenario (provenance, docs/protocol.md).
    if (human_ != nullptr) control_->SetIdentity("roadrig driver", msg::kSourceExternal);
    // An answering driver that joins a run under way owns the topic only from its first
    // answer: were its writer there before it heard a state, a stronger one would silence the
    // driver that steers while it has nothing to say, and a lockstep plant would wait forever.
    // One started without --rejoin learns that it joins under way from the plant's start on the
    // control topic (transient local), before its writer exists: it waits up to kHearPlantFor to
    // hear the plant.
    if (answers_ && human_ == nullptr && !options_.rejoin) {
      const auto by = bus->clock().Now() + kHearPlantFor;
      while (control_->Last(msg::kRolePlant) == 0 && bus->clock().Now() < by) {
        if (!control_->Pump(std::chrono::milliseconds(20), &configure_error_)) break;
      }
      late_ = configure_error_.empty() && control_->started();
      if (late_) log::Info("the run started without this driver: it joins under way");
    }
    if (!Joining()) {
      writer_ = std::make_unique<runtime::Writer<msg::DriverCommand>>(bus, run_.setup.strength);
    }
    // Every reader exists before this process reports ready (the plant waits for them).
    if (answers_) {
      states_ = std::make_unique<runtime::Reader<msg::VehicleState>>(bus);
      // Only its plant's states (docs/protocol.md, "One run per run id"), held at the barrier.
      states_->AcceptOnly([c = control_.get()](std::uint64_t p) { return c->FromOurPlant(p); });
      control_->WhileWaiting([r = states_.get()] { r->Hold(); });
      control_->NeedsWriter([r = states_.get()] { return r->matched(); },
                            "a writer of the state topic");
    } else {
      pacer_ = node::Pacer::Create(bus, node::kProducerWindow, options_.realtime, control_.get());
    }
    status_ = node::StatusReporter::Create(bus, msg::kRoleDriver, grid.exchange_step_ns);
    plant_watch_.emplace(node::VanishWatch::For(&bus->clock(), options_.realtime));
  }

  bool Activate(std::string* error) override {
    if (!configure_error_.empty()) {  // an abort or another scenario, heard in Configure
      *error = configure_error_;
      return false;
    }
    if (Joining()) {
      // Ready, the plant's start; the readers are awaited with the writer, at the first answer.
      if (!node::JoinStart(options_, control_.get(), status_.get(), error)) return false;
      k_ = 0;  // taken up from the first state heard
      return true;
    }
    if (!node::StartProducing(options_, control_.get(), status_.get(), writer_.get(),
                              msg::kReadsDriver, error)) {
      return false;
    }
    if (!answers_) return pacer_->FirstStep(options_, run_.grid.steps, &k_, error);
    // The initial state answered twice, then one exchange step of transport delay.
    // Closed loop: delta_0 = delta_1 = g(x_0); an open-loop or human law at t_0 and t_1.
    k_ = 1;
    return Poll(0, error) && Publish(0, Command(0, run_.initial_state), error) && Poll(1, error) &&
           Publish(1, Command(1, run_.initial_state), error);
  }

  StepResult Step(std::string* error) override {
    return answers_ ? Answer(error) : RunAhead(error);
  }

  bool Finish(std::string* error) override {
    if (!writer_) {
      // A person who handed back: nothing of ours to flush; wait for the end with the others.
      status_->Set(node::kStatusDone, run_.grid.steps + 1);
      status_->Flush();
      return control_->WaitFor(
          {msg::kRolePlant}, node::kEnd,
          std::chrono::milliseconds(std::llround(options_.peer_timeout_s * 1000)), error);
    }
    return node::FinishProducing(run_.grid, control_.get(), status_.get(), writer_.get(), error);
  }

  bool Refused() const override { return control_ != nullptr && control_->refused(); }
  bool Rejoin() const override { return control_ != nullptr && control_->rejoin(); }
  void OnFailure(const std::string& /*error*/) override {
    if (status_) status_->Set(node::kStatusFailed);
  }

  void Shutdown() override {
    status_.reset();
    pacer_.reset();
    states_.reset();
    writer_.reset();
    control_.reset();
  }

 private:
  // Open loop: step k_ of the profile, inside the window ahead of the plant.
  StepResult RunAhead(std::string* error) {
    if (k_ > run_.grid.steps) {
      pacer_.reset();  // all published: stop reading the progress topic
      return StepResult::kDone;
    }
    if (bus_->stop_requested()) return Failed("stopped", error);  // every step, not only waiting
    if (!pacer_->Allow(k_, writer_.get(), options_.peer_timeout_s, error)) {
      return StepResult::kFailed;
    }
    status_->BeginStep();
    const double delta = (*open_loop_)(run_.grid.Time(k_));
    status_->Measure(k_);
    if (!Publish(k_, delta, error)) return StepResult::kFailed;
    status_->Tick();
    ++k_;
    return StepResult::kContinue;
  }

  // Answering: the next state of the plant, answered with the command of the step after it.
  StepResult Answer(std::string* error) {
    if (k_ >= run_.grid.steps) {
      states_.reset();
      return StepResult::kDone;
    }
    const auto timeout = std::chrono::duration<double>(options_.peer_timeout_s);
    for (;;) {
      msg::VehicleState x;
      const auto start = bus_->clock().Now();
      bool got = false;
      while (!got) {
        if (bus_->stop_requested()) return Failed("stopped", error);
        got = states_->Take(&x, std::chrono::milliseconds(100));
        if (got) plant_watch_->Heard();  // a state proves the plant alive
        // No state for 100 ms: the plant may be waiting for our last command, dropped by its
        // reader while another driver still owned the topic (a person handing back). Sent
        // again; a reader that has it counts the copy as a re-send, not a second sample.
        if (!got && sent_ && writer_ &&
            !node::PublishBlocking(*bus_, writer_.get(), last_, error)) {
          return StepResult::kFailed;
        }
        // The plant's state writer vanished (node::VanishWatch).
        if (plant_watch_->Vanished(states_->alive_writers(), states_->matched()) && !got) {
          return Failed(std::string("the plant vanished (state: ") + plant_watch_->why() +
                            ") at step " + std::to_string(k_),
                        error);
        }
        if (!got && bus_->clock().Now() - start > timeout) {
          return Failed("no state for step " + std::to_string(k_) + " within " +
                            std::to_string(options_.peer_timeout_s) + " s",
                        error);
        }
      }
      const std::uint64_t s = x.header().step();
      if (k_ == 0 && (options_.rejoin || late_)) {
        k_ = s;
        log::Info("rejoining at step {}", s + 1);
      }
      if (s < k_) continue;  // state 0: already answered
      if (s != k_ && !sent_) {
        // Nothing of ours on the topic yet (a person watching, not steering): the states before
        // were not ours to answer. Joined after the plant's start (its barrier waits for one
        // ready driver, not for every one), or a state writer that dropped some in real time.
        if (k_ <= 1) log::Info("watching from step {}", s);
        k_ = s;
      } else if (s != k_) {
        // In real time the state writer keeps its last 1024 and never blocks: states may be
        // lost to a driver that fell far behind; it answers from the next one it has (the plant
        // held the steps between). A short backlog is answered state by state, so that the
        // topic stays complete for the recording; the late answers count as late arrivals.
        if (!options_.realtime) {
          return Failed(
              "state of step " + std::to_string(s) + " while waiting for " + std::to_string(k_),
              error);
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
      return StepResult::kContinue;
    }
  }

  // An answering driver restarted or started while the run goes on (--rejoin, or late_).
  bool Joining() const { return answers_ && (options_.rejoin || late_) && human_ == nullptr; }
  // How long Configure listens for the plant (late_).
  static constexpr std::chrono::seconds kHearPlantFor{1};

  static StepResult Failed(const std::string& what, std::string* error) {
    *error = what;
    return StepResult::kFailed;
  }

  // The command of step k for the state of step k - 1 (x_0 for steps 0 and 1).
  double Command(std::uint64_t k, const std::array<double, 19>& x) const {
    if (closed_loop_ != nullptr) return (*closed_loop_)(x);
    if (human_ != nullptr) return human_->delta_rad();
    return (*open_loop_)(run_.grid.Time(k));
  }

  bool Publish(std::uint64_t k, double delta, std::string* error) {
    if (!writer_ && Joining() && !joined_) {
      // The first answer of a driver that joined under way: its writer now, matched by every
      // reader of the topic before the answer goes.
      joined_ = true;
      try {
        writer_ = std::make_unique<runtime::Writer<msg::DriverCommand>>(bus_, run_.setup.strength);
      } catch (const runtime::Error& e) {
        *error = e.what();
        return false;
      }
      if (!node::AwaitReaders(options_, control_.get(), writer_.get(), msg::kReadsDriver,
                              "this process's topic", error)) {
        return false;
      }
    }
    if (!writer_) return true;  // a person who handed back
    last_ = ToDriverCommand(
        delta, run_.steering_ratio,
        msg::MakeHeader(options_.run_id, k, run_.grid.exchange_step_ns, msg::kRoleDriver));
    last_.ownership_strength(run_.setup.strength);
    sent_ = true;
    return node::PublishBlocking(*bus_, writer_.get(), last_, error);
  }

  // A person: the input at step k, and a take-over or hand-back with it.
  bool Poll(std::uint64_t k, std::string* error) {
    if (human_ == nullptr) return true;
    if (!human_->Poll(run_.grid.Time(k), error)) return false;
    if (human_->engaged() && !writer_) {
      try {
        writer_ = std::make_unique<runtime::Writer<msg::DriverCommand>>(bus_, run_.setup.strength);
      } catch (const runtime::Error& e) {
        *error = e.what();
        return false;
      }
      log::Info("taking over at step {} (strength {})", k, run_.setup.strength);
    } else if (!human_->engaged() && writer_) {
      // Every reader has our last commands first (a monitor may lag behind the plant), then
      // the writer goes: unmatched at once, the next strongest driver owns the topic.
      writer_->Flush(std::chrono::milliseconds(250));
      writer_.reset();
      if (sent_) log::Info("handing back at step {}", k);
      sent_ = false;
    }
    return true;
  }

  const node::NodeOptions options_;  // a copy: the maker's options die with its call
  const DriverRun& run_;
  const OpenLoop* open_loop_;
  const ClosedLoop* closed_loop_;
  HumanInput* human_;
  const bool answers_;
  runtime::Bus* bus_ = nullptr;
  std::unique_ptr<node::Control> control_;
  std::unique_ptr<runtime::Writer<msg::DriverCommand>> writer_;  // none while a person watches
  std::unique_ptr<runtime::Reader<msg::VehicleState>> states_;
  std::unique_ptr<node::Pacer> pacer_;
  std::unique_ptr<node::StatusReporter> status_;
  std::optional<node::VanishWatch> plant_watch_;
  std::uint64_t k_ = 0;      // open loop: the next step to publish; answering: the state awaited
  msg::DriverCommand last_;  // the newest command sent
  bool sent_ = false;
  bool joined_ = false;  // Joining(): the writer was made at the first answer
  bool late_ = false;    // started without --rejoin, it heard the plant's start in Configure
  std::string configure_error_;  // what Configure's listening for the plant heard (an abort)
};

}  // namespace

int RunDriver(runtime::Bus* bus, const node::NodeOptions& options, const DriverRun& run) {
  DriverRole role(options, run);
  return runtime::RunRole(&role, bus);
}

int RunDriver(const runtime::BusJoiner& join, const node::NodeOptions& options,
              const DriverRun& run) {
  return runtime::RunRejoiningRole(runtime::MakerOf<DriverRole>(options, run), join);
}

runtime::RoleMaker DriverRoleMaker(const node::NodeOptions& options, const DriverRun& run) {
  return runtime::MakerOf<DriverRole>(options, run);
}

}  // namespace roadrig::driver_node
