#include "runtime/control.h"

#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <random>
#include <stdexcept>

#include "runtime/header.h"
#include "runtime/log.h"

namespace roadrig::node {

namespace {

// "14:03:07 UTC" of a CLOCK_REALTIME time in ns.
std::string ClockTime(std::int64_t ns) {
  const time_t s = static_cast<time_t>(ns / 1000000000);
  tm t{};
  gmtime_r(&s, &t);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%d %H:%M:%S UTC", &t);
  return text;
}

}  // namespace

std::unique_ptr<Control> Control::Create(runtime::Bus* bus, runtime::ProcessContext* process,
                                         const RunMember& member) {
  const msg::Role role = member.role;
  std::unique_ptr<Control> c(new Control());
  c->reads_ = member.reads;
  c->role_ = role;
  c->hash_ = member.parameter_hash;
  c->steps_ = member.exchange_steps;
  c->step_ns_ = member.exchange_step_ns;
  c->run_id_ = process->run_id();
  c->clock_ = member.realtime ? msg::kClockRealtime : msg::kClockLockstep;
  c->process_ = process;
  if (role == msg::kRolePlant) {
    c->admission_ = std::make_unique<PlantAdmission>(c.get());
  } else {
    c->binding_ = std::make_unique<JoinerBinding>(c.get());
  }
  c->writer_ = std::make_unique<runtime::Writer<msg::RunControl>>(bus);
  c->reader_ = std::make_unique<runtime::Reader<msg::RunControl>>(bus);
  std::random_device random;
  c->instance_ = ((static_cast<std::uint64_t>(random()) << 32) | random()) | 1;
  c->name_ = std::string("roadrig ") + msg::RoleName(role);
  c->inputs_source_ = role == msg::kRoleRoad || role == msg::kRoleDriver ? msg::kSourceScenario
                                                                         : msg::kSourceUnsaid;
  char host[64] = {};
  ::gethostname(host, sizeof host - 1);
  c->host_ = host;
  c->pid_ = static_cast<std::uint32_t>(::getpid());
  timespec ts{};
  ::clock_gettime(CLOCK_REALTIME, &ts);
  c->since_ns_ = static_cast<std::int64_t>(ts.tv_sec) * 1000000000 + ts.tv_nsec;
  return c;
}

Control::~Control() = default;

void Control::Apply(const NodeOptions& options) {
  session_ = options.session;
  domain_ = options.domain_id;
  if (binding_) binding_->Apply(options);
}

PlantAdmission& Control::admission() {
  if (!admission_) throw std::logic_error("only the plant admits (Control::admission)");
  return *admission_;
}

JoinerBinding& Control::binding() {
  if (!binding_) throw std::logic_error("the plant binds to no plant (Control::binding)");
  return *binding_;
}

const JoinerBinding& Control::binding() const {
  if (!binding_) throw std::logic_error("the plant binds to no plant (Control::binding)");
  return *binding_;
}

std::string Control::InUse(const ControlSender& plant) const {
  return "run id " + run_id_ + " is in use on domain " + std::to_string(domain_) +
         " by the plant on " + plant.host + " (pid " + std::to_string(plant.pid) + ") since " +
         ClockTime(plant.since_ns) + ": give this run its own --run-id";
}

bool Control::Refuse(const std::string& why, std::string* error) {
  refused_ = true;
  *error = why;
  return false;
}

int Control::Discovered(msg::Role role) const {
  int n = 0;
  for (const runtime::Participant& p : process_->Participants()) {
    n += !p.left && p.role == role && p.run_id == run_id_ ? 1 : 0;
  }
  return n;
}

bool Control::PumpUntil(const std::function<bool()>& done, std::chrono::milliseconds timeout,
                        std::string* error) {
  const auto deadline = process_->clock().Now() + timeout;
  while (!done() && process_->clock().Now() < deadline) {
    for (const auto& hold : holds_) hold();  // (before the start: the readers exist)
    if (!Pump(std::chrono::milliseconds(20), error)) return false;
  }
  return true;
}

bool Control::Announce(msg::Command command) {
  if (command == msg::kCommandStart && role_ == msg::kRolePlant) {
    // From now on the run id is this plant's since its start: of two plants that both started
    // (neither heard the other in time), the later one gives way (FromPlant).
    timespec ts{};
    ::clock_gettime(CLOCK_REALTIME, &ts);
    since_ns_ = static_cast<std::int64_t>(ts.tv_sec) * 1000000000 + ts.tv_nsec;
  }
  msg::RunControl m;
  m.header(msg::MakeHeader(run_id_, 0, step_ns_, role_));
  m.command(command);
  std::array<char, 65> hash{};
  std::memcpy(hash.data(), hash_.data(), std::min<std::size_t>(hash_.size(), 64));
  m.parameter_hash_sha256(hash);
  m.exchange_steps(steps_);
  m.exchange_step_ns(step_ns_);
  m.reads(reads_);
  m.clock(clock_);
  m.instance(instance_);
  m.session(session_);
  std::array<std::uint64_t, 16> admitted{};
  if (admission_) {
    const std::vector<std::uint64_t>& ours = admission_->admitted();
    std::copy(ours.begin(), ours.end(), admitted.begin());
  }
  m.admitted(admitted);
  std::array<char, 64> host{};
  std::memcpy(host.data(), host_.data(), std::min<std::size_t>(host_.size(), 63));
  m.host(host);
  m.pid(pid_);
  m.since_ns(since_ns_);
  const auto text = [](const std::string& v) {
    std::array<char, 32> out{};
    std::memcpy(out.data(), v.data(), std::min<std::size_t>(v.size(), 31));
    return out;
  };
  m.name(text(name_));
  m.vendor(text("roadrig"));
  m.version(text(ROADRIG_VERSION));
  m.inputs_source(inputs_source_);
  last_[role_] = command;
  const bool written = writer_->Write(m);
  // The last words of a process must reach the peers before its participant goes. An abort
  // often follows a dead peer, whose reader stays matched (and never acknowledges) until its
  // participant's lease ends: a short flush there, or the exit would wait the whole timeout.
  if (command == msg::kCommandEnd) writer_->Flush(std::chrono::seconds(1));
  if (command == msg::kCommandAbort) writer_->Flush(std::chrono::milliseconds(250));
  return written;
}

bool Control::FromPlant(const msg::RunControl& m, std::uint64_t from, std::uint64_t participant,
                        std::string* error) {
  ControlSender& s = plants_[from];
  s.role = msg::kRolePlant;
  s.command = std::max(s.command, m.command());
  s.session = m.session();
  s.host.assign(m.host().data(), strnlen(m.host().data(), m.host().size()));
  s.pid = m.pid();
  s.since_ns = m.since_ns();
  s.participant = participant;
  s.admitted.clear();
  for (const std::uint64_t a : m.admitted()) {
    if (a != 0) s.admitted.push_back(a);
  }
  return admission_ ? admission_->FromOtherPlant(m, from, participant, s, error)
                    : binding_->FromPlant(m, from, participant, &s, error);
}

bool Control::Readable(const msg::RunControl& m, std::uint64_t participant) {
  const std::string invalid = InvalidControl(m);
  if (invalid.empty()) return true;
  if (unreadable_.insert(participant).second) {
    log::Warn(
        "control topic: {}: a message of participant {:016x} ignored (and any more such, "
        "without a line)",
        invalid, participant);
  }
  return false;
}

bool Control::Pump(std::chrono::milliseconds timeout, std::string* error) {
  msg::RunControl m;
  bool first = true;
  runtime::SampleInfo info;
  while (reader_->Take(&m, first ? timeout : std::chrono::milliseconds::zero(), &info)) {
    first = false;
    const std::uint64_t sender = m.instance();
    if (sender == instance_) continue;  // our own
    if (!Readable(m, info.participant)) continue;
    const msg::Role from = m.header().source_id();
    if (from == msg::kRolePlant) {
      if (!FromPlant(m, sender, info.participant, error)) return false;
      continue;
    }
    // A joiner's message. One of another launch is not part of this run.
    if (session_ != 0 && m.session() != 0 && m.session() != session_) {
      others_.insert(info.participant);
      continue;
    }
    // The plant: once started, only a process of the run (admitted, or one that joins it under
    // way). A joiner: only one its plant admitted, once it started.
    if (admission_ && started() && !admission_->TakesPart(m, sender)) continue;
    if (binding_ && !binding_->OfItsRun(sender, from, info.participant)) continue;
    const std::string hash(m.parameter_hash_sha256().data(),
                           strnlen(m.parameter_hash_sha256().data(), 65));
    // A peer of another clock: its liveliness lease differs, and DDS would match nothing
    // between the two, silently. Refused like another scenario.
    const msg::Clock their_clock = ClockOf(m);
    if (hash != hash_ || their_clock != clock_) {
      if (role_ != msg::kRolePlant) continue;  // the plant judges
      const std::string mismatch =
          hash != hash_
              ? std::string("the ") + msg::RoleName(from) +
                    " runs another scenario: its parameter hash " + hash + ", ours " + hash_
              : std::string("the ") + msg::RoleName(from) + " runs with --clock " +
                    ClockName(their_clock) + ", this process with --clock " + ClockName(clock_);
      // The plant refuses the run. First every process heard so far must match its control
      // writer, or the abort could leave with the plant, unread.
      last_[from] = std::max(last_[from], m.command());
      writer_->WaitForReaders(static_cast<int>(last_.size()) - 1, std::chrono::seconds(2));
      Announce(msg::kCommandAbort);
      *error = mismatch;
      return false;
    }
    if (m.command() == msg::kCommandAbort) {
      *error = std::string("the ") + msg::RoleName(from) + " aborted the run";
      return false;
    }
    if (admission_ && joiners_.count(sender) == 0 && m.command() == msg::kCommandReady) {
      admission_->NoteReady(sender);
    }
    ControlSender& j = joiners_[sender];
    j.role = from;
    j.command = std::max(j.command, m.command());
    j.session = m.session();
    j.participant = info.participant;
    j.name = m.name();
    j.vendor = m.vendor();
    j.version = m.version();
    j.inputs_source = m.inputs_source();
    // Per process, not per role: a second driver (a person who may take over) reads the states
    // too, and the plant must wait for its reader as well as the scripted driver's.
    reads_of_[sender] = m.reads();
    role_of_[sender] = from;
    // A launch's plant waits for its own launch's processes: one started by hand on its run id
    // (a driver of a person, say) takes part, but does not stand in for them at the barrier.
    if (role_ == msg::kRolePlant && session_ != 0 && m.session() != session_) continue;
    msg::Command& last = last_[from];
    last = std::max(last, m.command());
  }
  return true;
}

bool Control::OfThisRun(std::uint64_t sender) const {
  return admission_ ? admission_->OfThisRun(sender) : binding_->OfThisRun(sender);
}

int Control::Readers(std::uint32_t mask) const {
  int n = 0;
  for (const auto& [sender, reads] : reads_of_) {
    n += (reads & mask) != 0 && OfThisRun(sender) ? 1 : 0;
  }
  return n;
}

int Control::Readers(std::uint32_t mask, msg::Role role) const {
  int n = 0;
  for (const auto& [sender, reads] : reads_of_) {
    n += (reads & mask) != 0 && role_of_.at(sender) == role && OfThisRun(sender) ? 1 : 0;
  }
  return n;
}

std::vector<std::uint64_t> Control::ReaderParticipants(std::uint32_t mask) const {
  std::vector<std::uint64_t> out;
  for (const auto& [sender, reads] : reads_of_) {
    if ((reads & mask) == 0 || !OfThisRun(sender)) continue;
    const auto joiner = joiners_.find(sender);
    const auto plant = plants_.find(sender);
    if (joiner != joiners_.end()) {
      out.push_back(joiner->second.participant);
    } else if (plant != plants_.end()) {
      out.push_back(plant->second.participant);
    }
  }
  return out;
}

bool Control::AwaitWriters(std::chrono::milliseconds timeout, std::string* error) {
  const auto deadline = process_->clock().Now() + timeout;
  for (;;) {
    std::string missing;
    for (const Need& n : needs_) {
      if (n.matched() < n.at_least) missing += (missing.empty() ? "" : ", ") + n.topic;
    }
    // A plant of another scenario or clock (whose endpoints may never match ours): ready at
    // once, so that the plant judges and names both (Pump).
    if (missing.empty() || !mismatch_.empty()) return true;
    if (process_->clock().Now() >= deadline && role_ != msg::kRolePlant &&
        Last(msg::kRolePlant) == msg::kCommandNone) {
      // No plant heard at all: that is what to say, with what was heard.
      *error = "timed out waiting for plant." + DescribeHeard(process_->Participants(),
                                                              process_->run_id(), {msg::kRolePlant},
                                                              process_->secured());
      return false;
    }
    if (process_->clock().Now() >= deadline || process_->stop_requested()) {
      *error = process_->stop_requested()
                   ? "stopped while waiting for " + missing
                   : "timed out waiting for " + missing +
                         " to match this process's endpoint on its own side." +
                         DescribeHeard(process_->Participants(), process_->run_id(), {},
                                       process_->secured());
      return false;
    }
    if (binding_ && binding_->PlantUnheard(error)) return false;
    for (const auto& hold : holds_) hold();
    if (!Pump(std::chrono::milliseconds(20), error)) return false;
  }
}

// The plant's own start (Announce) or, for a joiner, its plant's: both are last_[plant].
bool Control::started() const { return Last(msg::kRolePlant) >= msg::kCommandStart; }

msg::Command Control::Last(msg::Role role) const {
  const auto it = last_.find(role);
  return it == last_.end() ? msg::kCommandNone : it->second;
}

WaitOutcome Control::WaitFor(std::initializer_list<msg::Role> roles, msg::Command command,
                             std::chrono::milliseconds timeout, std::string* error) {
  const auto deadline = process_->clock().Now() + timeout;
  for (;;) {
    bool all = true;
    for (const msg::Role r : roles) all = all && Last(r) >= command;
    if (all) return WaitOutcome::kDone;
    const auto left = deadline - process_->clock().Now();
    const bool stopped = process_->stop_requested();
    if (left <= std::chrono::nanoseconds::zero() || stopped) {
      std::string missing;
      std::string waiting;  // heard, but not at `command` yet: it waits for others in turn
      std::vector<msg::Role> unheard;
      for (const msg::Role r : roles) {
        if (Last(r) >= command) continue;
        missing += std::string(missing.empty() ? "" : ", ") + msg::RoleName(r);
        if (Last(r) == msg::kCommandNone) {
          unheard.push_back(r);
        } else {
          waiting += std::string(" The ") + msg::RoleName(r) +
                     " is ready but did not start the run: it waits for another process (its "
                     "log names which).";
        }
      }
      *error = stopped ? "stopped while waiting for " + missing
                       : "timed out waiting for " + missing + "." +
                             (unheard.empty()
                                  ? waiting
                                  : DescribeHeard(process_->Participants(), process_->run_id(),
                                                  unheard, process_->secured()) +
                                        waiting);
      return stopped ? WaitOutcome::kStopped : WaitOutcome::kTimedOut;
    }
    if (!started() && binding_ && binding_->PlantUnheard(error)) return WaitOutcome::kEnded;
    // With readers to hold: often enough that a writer of another run is never held up by
    // them (1024 samples of a KEEP_ALL reader are 0.2 s of a run at 5000 steps/s).
    const bool hold = !holds_.empty() && !started();
    const auto most = hold ? std::chrono::milliseconds(20) : std::chrono::milliseconds(250);
    if (hold) {
      for (const auto& h : holds_) h();
    }
    if (!Pump(std::min(std::chrono::duration_cast<std::chrono::milliseconds>(left), most), error)) {
      return WaitOutcome::kEnded;
    }
  }
}

}  // namespace roadrig::node
