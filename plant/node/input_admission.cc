#include "plant/node/input_admission.h"

#include <algorithm>
#include <chrono>

#include "plant/node/adapters.h"
#include "runtime/header.h"

namespace roadrig::plant_node {

using namespace std::chrono_literals;

InputAdmission::InputAdmission(const LoopSettings& settings, runtime::Clock* clock,
                               const InputReaders& readers, node::StatusReporter* status,
                               LoopLog* log)
    : settings_(settings),
      clock_(clock),
      readers_(readers),
      status_(status),
      log_(log),
      roads_("road", 4096, settings.run.policy, true),
      drivers_("driver", 4096, settings.run.policy),
      road_watch_(node::VanishWatch::For(clock, settings.options.realtime)),
      driver_watch_(node::VanishWatch::For(clock, settings.options.realtime)) {}

// Checks a sample and offers it to its gate: refused ones are counted by kind, logged at a
// limited rate and never integrated (the policy covers their step).
template <class Sample>
void InputAdmission::Admit(const Sample& s, const runtime::SampleInfo& info, msg::Role role,
                           InputGate<Sample>* gate, std::array<RateLimit, kBadKinds>* limits,
                           node::VanishWatch* watch, const char* topic) {
  const std::uint64_t step = s.header().step();
  LoopLine line;
  line.topic = topic;
  line.step = step;
  // Inputs only from the processes the plant took into the run (node::Control::Admitted):
  // a publisher that claims the run's id and hash is not one of them.
  if (admitted_ && !admitted_(info.participant, role)) {
    gate->OfferUnadmitted();
    if ((*limits)[msg::kBadForeign].Due(clock_->Now(), &line)) {
      line.kind = LoopLine::kUnadmitted;
      line.number = static_cast<std::int64_t>(info.participant);
      log_->Post(line);
    }
    return;
  }
  if (msg::RunId(s.header()) != settings_.options.run_id) {
    gate->OfferForeign();
    if ((*limits)[msg::kBadRunId].Due(clock_->Now(), &line)) {
      line.kind = LoopLine::kForeignRun;
      const auto& id = s.header().run_id();
      std::copy(id.begin(), id.end(), line.run_id.begin());  // NUL-terminated by the 33rd
      log_->Post(line);
    }
    return;
  }
  // Lockstep: a sample of the run proves its producer alive (a lapse of its liveliness ends
  // the run only when no sample came for the grace). Real time keeps the fast detection: the
  // samples queued ahead of a dead producer would otherwise hide it for their length.
  if (!settings_.options.realtime) watch->Heard();
  const Refusal r = CheckValues(s, settings_.run.policy);
  // Under ownership a sender other than the last integrated one's is a switch of owner: its
  // first samples may be for steps the plant integrated from the one before (a driver that
  // joined the run under way answers the states it had heard).
  const bool switching = role == msg::kRoleDriver && gate->last_origin() != 0 &&
                         info.participant != gate->last_origin();
  const Offered offered = gate->Offer(step, s, r.kind, info.participant, switching);
  if (offered.outcome == Offered::Outcome::kConflict) {
    if (conflict_limit_.Due(clock_->Now(), &line)) {
      line.kind = LoopLine::kConflict;
      log_->Post(line);
    }
    return;
  }
  if (offered.outcome == Offered::Outcome::kLateArrival) {
    if (late_limit_.Due(clock_->Now(), &line)) {
      line.kind = switching ? LoopLine::kSwitchArrival : LoopLine::kLateArrival;
      log_->Post(line);
    }
    return;
  }
  if (offered.outcome != Offered::Outcome::kRefused) return;
  const std::uint32_t kind = offered.refused_as;
  if (!(*limits)[kind].Due(clock_->Now(), &line)) return;
  line.kind = r.kind >= 0             ? LoopLine::kRefused
              : kind == msg::kBadPast ? LoopLine::kFromThePast
                                      : LoopLine::kBeyondWindow;
  line.refusal = r;
  line.due = due_;
  log_->Post(line);
}

void InputAdmission::Drain(std::uint64_t step) {
  due_ = step;
  constexpr int kDrainMax = 1024;
  msg::RoadSample r;
  runtime::SampleInfo info;
  for (int i = 0; i < kDrainMax && readers_.road->TryTake(&r, &info); ++i)
    Admit(r, info, msg::kRoleRoad, &roads_, &road_limits_, &road_watch_, "road");
  msg::DriverCommand d;
  for (int i = 0; i < kDrainMax && readers_.driver->TryTake(&d, &info); ++i)
    Admit(d, info, msg::kRoleDriver, &drivers_, &driver_limits_, &driver_watch_, "driver");
}

InputStatus InputAdmission::TakeFor(std::uint64_t step, std::chrono::nanoseconds period,
                                    std::string* error) {
  due_ = step;
  // Take only what the step needs: samples beyond it stay in the DDS history, whose bounded size
  // is what holds the producers back (back-pressure).
  const bool have_road = roads_.Decided(step);
  if (have_road && drivers_.Decided(step)) return InputStatus::kReady;
  // Before every take: a peer whose writer left has vanished at once (VanishWatch), which only a
  // watch that saw it matched can tell.
  if (CheckPeers(step, error) != InputStatus::kReady) return InputStatus::kPeerVanished;
  // Block on whichever is missing (a WaitSet inside Take); the samples of a writer arrive in
  // order, so what is taken is never beyond the step.
  runtime::SampleInfo info;
  if (!have_road) {
    msg::RoadSample s;
    if (!readers_.road->Take(&s, period, &info)) return InputStatus::kWaiting;
    Admit(s, info, msg::kRoleRoad, &roads_, &road_limits_, &road_watch_, "road");
  } else {
    msg::DriverCommand s;
    if (!readers_.driver->Take(&s, period, &info)) return InputStatus::kWaiting;
    Admit(s, info, msg::kRoleDriver, &drivers_, &driver_limits_, &driver_watch_, "driver");
  }
  return InputStatus::kTook;
}

std::string InputAdmission::Awaited(std::uint64_t step) const {
  return std::string(roads_.Decided(step) ? "driver" : "road") + " sample for step " +
         std::to_string(step);
}

std::optional<LoopEvent> InputAdmission::WatchRoad() {
  return Watch(readers_.road->alive_writers(), readers_.road->matched(), &road_watch_, &road_gone_,
               {msg::kEventPeerVanished, msg::kRoleRoad,
                "the road vanished (its writer lost liveliness or left)"},
               {msg::kEventPeerRejoined, msg::kRoleRoad, "the road is back"});
}

std::optional<LoopEvent> InputAdmission::WatchDriver() {
  return Watch(readers_.driver->alive_writers(), readers_.driver->matched(), &driver_watch_,
               &driver_gone_,
               {msg::kEventPeerVanished, msg::kRoleDriver,
                "the driver vanished (its writer lost liveliness or left)"},
               {msg::kEventPeerRejoined, msg::kRoleDriver, "the driver is back"});
}

std::optional<LoopEvent> InputAdmission::Watch(int alive, int matched, node::VanishWatch* watch,
                                               bool* gone, const LoopEvent& vanished,
                                               const LoopEvent& back) {
  if (watch->Vanished(alive, matched)) {
    if (!*gone) {
      *gone = true;
      return vanished;
    }
  } else if (*gone && alive > 0) {
    *gone = false;
    return back;
  }
  return std::nullopt;
}

InputStatus InputAdmission::CheckPeers(std::uint64_t step, std::string* error) {
  if (settings_.options.realtime) return InputStatus::kReady;  // the input policy's: WatchRoad
  const bool road_gone =
      road_watch_.Vanished(readers_.road->alive_writers(), readers_.road->matched());
  const bool driver_gone =
      driver_watch_.Vanished(readers_.driver->alive_writers(), readers_.driver->matched());
  if (!road_gone && !driver_gone) return InputStatus::kReady;
  *error = std::string("the ") + (road_gone ? "road" : "driver") + " process vanished (" +
           (road_gone ? road_watch_ : driver_watch_).why() + ") at step " + std::to_string(step);
  return InputStatus::kPeerVanished;
}

InputStatus InputAdmission::Resolve(std::uint64_t step, std::string* error) {
  msg::RoadSample r;
  msg::DriverCommand d;
  const bool late = settings_.options.realtime;
  const std::uint64_t road_late = roads_.counts().late;
  const std::uint64_t driver_late = drivers_.counts().late;
  const bool ok = roads_.Resolve(step, late, &r, error) && drivers_.Resolve(step, late, &d, error);
  for (std::uint64_t i = road_late + driver_late; i < roads_.counts().late + drivers_.counts().late;
       ++i) {
    status_->CountLate();
  }
  if (!ok) return InputStatus::kPolicyStop;
  driver_strength_ = d.ownership_strength();
  sample_ = ToInputSample(r, d);
  return InputStatus::kReady;
}

InputResolution InputAdmission::resolution() const {
  InputResolution r;
  r.road_hold_run = roads_.hold_run();
  r.driver_hold_run = drivers_.hold_run();
  r.road_origin = roads_.last_origin();
  r.driver_origin = drivers_.last_origin();
  r.driver_strength = driver_strength_;
  return r;
}

}  // namespace roadrig::plant_node
