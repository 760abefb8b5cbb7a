#include "runtime/node_common.h"

#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstring>
#include <random>

#include "runtime/header.h"
#include "runtime/log.h"

namespace roadrig::node {

namespace {
std::atomic<bool> g_stop{false};
extern "C" void OnStopSignal(int /*signal*/) { g_stop.store(true); }
}  // namespace

void InstallStopHandlers() {
  struct sigaction action {};
  action.sa_handler = &OnStopSignal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

bool StopRequested() { return g_stop.load(); }

void RequestStop() { g_stop.store(true); }

std::string InvalidControl(const msg::RunControl& m) {
  const auto number = [](auto value) { return std::to_string(static_cast<std::uint32_t>(value)); };
  if (!msg::IsRole(m.header().source_id())) {
    return "RunControl.header.source_id " + number(m.header().source_id()) + " is not a role";
  }
  if (m.command() < msg::kCommandReady || m.command() > msg::kCommandAbort) {
    return "RunControl.command " + number(m.command()) + " is not a command";
  }
  if (m.clock() > msg::kClockRealtime) {
    return "RunControl.clock " + number(m.clock()) + " is not a clock";
  }
  if (m.inputs_source() > msg::kSourceExternal) {
    return "RunControl.inputs_source " + number(m.inputs_source()) + " is not a source";
  }
  return "";
}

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

bool Contains(const std::vector<std::uint64_t>& v, std::uint64_t x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

}  // namespace

std::string Control::InUse(const Sender& plant) const {
  return "run id " + run_id_ + " is in use on domain " + std::to_string(domain_) +
         " by the plant on " + plant.host + " (pid " + std::to_string(plant.pid) + ") since " +
         ClockTime(plant.since_ns) + ": give this run its own --run-id";
}

bool Control::Refuse(const std::string& why, std::string* error) {
  refused_ = true;
  *error = why;
  return false;
}

bool Control::Admitted(std::uint64_t participant, msg::Role role) {
  const auto known = [&] {
    for (const auto& [instance, j] : joiners_) {
      if (j.participant == participant && j.role == role &&
          (Contains(admitted_, instance) || Contains(late_, instance))) {
        return true;
      }
    }
    return false;
  };
  if (known()) return true;
  std::string ignored;
  Pump(std::chrono::milliseconds(0), &ignored);
  return known();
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

bool Control::HearOtherPlants(std::chrono::milliseconds timeout, std::string* error) {
  return PumpUntil(
      [this] {
        int heard = 0;
        for (const auto& [instance, s] : plants_) heard += s.pid != 0 ? 1 : 0;
        return heard >= PlantsDiscovered();  // other plants of this run id
      },
      timeout, error);
}

bool Control::HearDiscoveredDrivers(std::chrono::milliseconds timeout, std::string* error) {
  return PumpUntil(
      [this] {
        std::set<std::uint64_t> heard;  // by participant: a driver's ready arrives again and again
        for (const auto& [instance, s] : joiners_) {
          if (s.role == msg::kRoleDriver) heard.insert(s.participant);
        }
        return static_cast<int>(heard.size()) >= Discovered(msg::kRoleDriver);
      },
      timeout, error);
}

bool Control::PlantUnheard(std::string* error) {
  if (role_ == msg::kRolePlant || !may_rejoin_ || !process_->secured() || !plants_.empty()) {
    return false;
  }
  const runtime::TimePoint now = process_->clock().Now();
  if (PlantsDiscovered() == 0) {
    plant_discovered_at_.reset();
    return false;
  }
  if (!plant_discovered_at_) plant_discovered_at_ = now;
  if (now - *plant_discovered_at_ < kUnheardPlantRejoin) return false;
  rejoin_ = true;
  *error = "the plant of run " + run_id_ + " was discovered " +
           std::to_string(kUnheardPlantRejoin.count()) +
           " s ago but not one of its messages arrived; with DDS Security, most likely the "
           "authentication handshake between the two participants stalled (Fast DDS 2.9; "
           "docs/security.md, \"Known limits\")";
  return true;
}

std::size_t Control::Admit() {
  admitted_.clear();
  bool road = false;
  // This launch's own processes first (so that a road started by hand on its run id is not
  // taken for its road), then those started by hand; none of another launch.
  for (const bool own : {true, false}) {
    for (const std::uint64_t instance : ready_order_) {
      const Sender& s = joiners_.at(instance);
      const bool of_session = session_ != 0 && s.session == session_;
      if (own != (of_session || session_ == 0)) continue;
      if (s.session != 0 && s.session != session_) continue;  // another launch's
      if (s.role == msg::kRoleRoad) {
        if (road) continue;  // one road: a second is told on the start that it is not part of it
        road = true;
      }
      if (admitted_.size() < 16) admitted_.push_back(instance);
    }
  }
  return admitted_.size();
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
  std::copy(admitted_.begin(), admitted_.end(), admitted.begin());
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
  Sender& s = plants_[from];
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
  if (role_ == msg::kRolePlant) {
    // Another plant on this run id. The run id is the one's that started first, else the one's
    // that began first; the other refuses itself (before its start, or as soon as it hears the
    // other after a start that raced: discovery on a busy machine has no bound), and never
    // touches the run that keeps it.
    others_.insert(participant);
    if (m.command() >= msg::kCommandEnd) return true;
    const bool we_started = last_[role_] >= msg::kCommandStart;
    const bool they_started = m.command() >= msg::kCommandStart;
    if (we_started && !they_started) return true;  // it gives way on our start
    const bool earlier = s.since_ns < since_ns_ || (s.since_ns == since_ns_ && from < instance_);
    const bool theirs = they_started && !we_started ? true : earlier;
    return theirs ? Refuse(InUse(s), error) : true;
  }
  if (bound_ == 0 && session_ != 0 && s.session != session_) {
    others_.insert(participant);  // another launch's plant
  }
  if (bound_ != 0 && from != bound_) others_.insert(participant);
  if (bound_ == 0) {
    if (session_ != 0 && s.session != session_) {
      // Another launch's plant. Once it started, it holds the run id: this launch's plant gives
      // way to it (perhaps before this process heard it at all).
      return m.command() == msg::kCommandStart ? Refuse(InUse(s), error) : true;
    }
    if (m.command() == msg::kCommandAbort) return true;
    if (m.command() >= msg::kCommandStart && !Contains(s.admitted, instance_) && !late_ok_) {
      return Refuse(InUse(s) + " (it started the run without this process" +
                        (role_ == msg::kRoleMonitor ? "" : "; --rejoin joins a run under way") +
                        ")",
                    error);
    }
    bound_ = from;  // this process's plant from now on
    plant_participant_ = participant;
    for (const auto& [instance, o] : plants_) {
      if (instance != from && o.participant != 0) others_.insert(o.participant);
    }
  }
  if (from != bound_) return true;  // another plant on this run id: not ours
  reads_of_[from] = m.reads();
  role_of_[from] = msg::kRolePlant;
  if (m.command() == msg::kCommandStart && last_[msg::kRolePlant] < msg::kCommandStart &&
      !Contains(s.admitted, instance_) && !late_ok_) {
    return Refuse(InUse(s) + " (its plant admitted another " + msg::RoleName(role_) +
                      " and started without this one)",
                  error);
  }
  const std::string hash(m.parameter_hash_sha256().data(),
                         strnlen(m.parameter_hash_sha256().data(), 65));
  const msg::Clock their_clock = ClockOf(m);
  if (hash != hash_ || their_clock != clock_) {
    // The plant judges (it sees every peer's ready) and aborts, which then names both here.
    mismatch_ =
        hash != hash_
            ? "the plant runs another scenario: its parameter hash " + hash + ", ours " + hash_
            : std::string("the plant runs with --clock ") + ClockName(their_clock) +
                  ", this process with --clock " + ClockName(clock_);
  }
  if (m.command() == msg::kCommandAbort) {
    // A plant that gave way to another one on this run id: say which holds it (its messages
    // may still be on their way, on a busy machine too: up to 2 s to hear them, while another
    // plant of this run id is discovered).
    // After the start: one that started before ours (ours gave way to it, FromPlant).
    const bool before_start = last_[msg::kRolePlant] < msg::kCommandStart;
    const auto holder = [&]() -> const Sender* {
      for (const auto& [instance, o] : plants_) {
        if (instance == from || o.command >= msg::kCommandEnd || o.pid == 0) continue;
        if (before_start || (o.command >= msg::kCommandStart && o.since_ns <= s.since_ns))
          return &o;
      }
      return nullptr;
    };
    const auto deadline = process_->clock().Now() + std::chrono::seconds(2);
    msg::RunControl other;
    runtime::SampleInfo info;
    while (holder() == nullptr && process_->clock().Now() < deadline &&
           PlantsDiscovered() >= (before_start ? 1 : 2)) {
      if (!reader_->Take(&other, std::chrono::milliseconds(50), &info)) continue;
      if (!Readable(other, info.participant)) continue;
      if (other.header().source_id() != msg::kRolePlant || other.instance() == from) continue;
      Sender& o = plants_[other.instance()];
      o.participant = info.participant;
      others_.insert(o.participant);
      o.command = std::max(o.command, other.command());
      o.host.assign(other.host().data(), strnlen(other.host().data(), other.host().size()));
      o.pid = other.pid();
      o.since_ns = other.since_ns();
    }
    if (const Sender* o = holder())
      return Refuse(InUse(*o) + " (this run's plant gave way to it)", error);
    *error = mismatch_.empty() ? std::string("the plant aborted the run") : mismatch_;
    return false;
  }
  msg::Command& last = last_[msg::kRolePlant];
  last = std::max(last, m.command());
  return true;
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
    const bool started = role_ == msg::kRolePlant && last_[role_] >= msg::kCommandStart;
    const std::string their_hash(m.parameter_hash_sha256().data(),
                                 strnlen(m.parameter_hash_sha256().data(), 65));
    if (started && !Contains(admitted_, sender) && !Contains(late_, sender)) {
      // A process that joins the run under way, of its scenario and clock: a driver (by
      // ownership), a monitor, a road in real time (one restarted). Any other is not of this
      // run and is ignored (it refuses itself on our start).
      const bool joins = their_hash == hash_ && ClockOf(m) == clock_ &&
                         m.command() == msg::kCommandReady &&
                         (from == msg::kRoleDriver || from == msg::kRoleMonitor ||
                          (from == msg::kRoleRoad && clock_ == msg::kClockRealtime));
      if (!joins) continue;
      late_.push_back(sender);
    }
    if (role_ != msg::kRolePlant) {
      // The readers a producer awaits: of this run (its plant's admitted, once it started).
      const auto plant = plants_.find(bound_);
      if (plant != plants_.end() && plant->second.command >= msg::kCommandStart &&
          !Contains(plant->second.admitted, sender)) {
        // Not of this run (a driver may join late: ownership decides among drivers).
        if (from != msg::kRoleDriver) others_.insert(info.participant);
        continue;
      }
    }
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
    if (role_ == msg::kRolePlant && joiners_.count(sender) == 0 &&
        m.command() == msg::kCommandReady) {
      ready_order_.push_back(sender);
    }
    Sender& j = joiners_[sender];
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
  if (role_ == msg::kRolePlant) return admitted_.empty() || Contains(admitted_, sender);
  if (sender == bound_) return true;
  const auto plant = plants_.find(bound_);
  return plant == plants_.end() || plant->second.command < msg::kCommandStart ||
         Contains(plant->second.admitted, sender);
}

bool Control::Identify(std::uint64_t participant, msg::Role role, msg::InputSource* out) const {
  *out = msg::InputSource();
  out->role(role);
  for (const auto& [instance, j] : joiners_) {
    if (j.participant != participant || j.role != role) continue;
    out->name(j.name);
    out->vendor(j.vendor);
    out->version(j.version);
    out->inputs_source(j.inputs_source);
    out->instance(instance);
    return true;
  }
  return false;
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
    if (PlantUnheard(error)) return false;
    for (const auto& hold : holds_) hold();
    if (!Pump(std::chrono::milliseconds(20), error)) return false;
  }
}

// The plant's own start (Announce) or, for a joiner, its plant's: both are last_[plant].
bool Control::started() const { return Last(msg::kRolePlant) >= msg::kCommandStart; }

bool Control::AdmittedAtStart() const {
  const auto plant = plants_.find(bound_);
  return plant != plants_.end() && plant->second.command >= msg::kCommandStart &&
         Contains(plant->second.admitted, instance_);
}

bool Control::FromOurPlant(std::uint64_t participant) const {
  return plant_participant_ != 0 ? participant == plant_participant_
                                 : others_.count(participant) == 0;
}

msg::Command Control::Last(msg::Role role) const {
  const auto it = last_.find(role);
  return it == last_.end() ? msg::kCommandNone : it->second;
}

std::string DescribeHeard(const std::vector<runtime::Participant>& seen, const std::string& run_id,
                          const std::vector<msg::Role>& missing, bool secured) {
  using Heard = runtime::Participant;
  std::vector<Heard> heard;
  int others = 0;
  for (const runtime::Participant& p : seen) {
    if (p.roadrig) {
      heard.push_back(p);
    } else {
      ++others;
    }
  }
  const auto at = [](const Heard& h) {
    return (h.address.empty() ? "" : " at " + h.address) +
           (h.lease_ended ? " (dropped since: its lease ended)"
            : h.left      ? " (left since)"
                          : "");
  };
  const std::string other_programs = others == 0
                                         ? ""
                                         : " (and " + std::to_string(others) + " participant" +
                                               (others == 1 ? "" : "s") + " of other programs)";
  if (heard.empty()) {
    return " No other roadrig process was discovered on this domain" + other_programs +
           ": check that every process has the same --domain, that --peers (or the QoS file's "
           "peer list) names the other hosts' addresses, and that no firewall drops UDP between "
           "them (docs/protocol.md, \"Start-up barrier\").";
  }
  std::string text = " Discovered:";
  for (std::size_t i = 0; i < heard.size(); ++i) {
    text += (i == 0 ? " " : ", ") + heard[i].process + " of run " + heard[i].run_id + at(heard[i]);
  }
  text += other_programs + ".";
  for (const msg::Role missing_role : missing) {
    const std::string role = msg::RoleName(missing_role);
    const Heard* same = nullptr;
    const Heard* other = nullptr;
    for (const Heard& h : heard) {
      if (h.role != missing_role) continue;
      (h.run_id == run_id ? same : other) = &h;
    }
    if (same != nullptr) {
      text += " The " + role + " of run " + run_id + " was discovered" + at(*same) +
              " but none of its start-up messages arrived: its QoS file or version does not "
              "match this one's, or it is still starting" +
              (secured ? ", or the DDS Security handshake between the two stalled (Fast DDS 2.9; "
                         "starting the processes of the run again ends it: docs/security.md)."
                       : ".");
    } else if (other != nullptr) {
      text += " A " + role + " of run " + other->run_id + " was discovered" + at(*other) +
              ": started with another --run-id (this one is " + run_id + ")?";
    } else {
      text += " No " + role + " was discovered: not started, or its host is not among the peers.";
    }
  }
  return text;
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
    if (!started() && PlantUnheard(error)) return WaitOutcome::kEnded;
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
