#include "runtime/node_common.h"

#include <csignal>
#include <cstring>

#include "runtime/dds_bus.h"
#include "runtime/header.h"
#include "runtime/log.h"

namespace roadrig::node {

namespace {
std::atomic<bool> g_stop{false};
extern "C" void OnStopSignal(int /*signal*/) { g_stop.store(true); }
}  // namespace

std::unique_ptr<runtime::Bus> JoinBus(const NodeOptions& options,
                                      const std::string& participant_name) {
  transport::BusOptions bus;
  bus.domain_id = options.domain_id;
  bus.run_id = options.run_id;
  bus.topic_prefix = options.topic_prefix;
  bus.qos_file = options.qos_file;
  bus.participant_name = participant_name;
  if (options.realtime) {
    bus.liveliness_lease = kRealtimeLease;
    bus.never_block = true;
    // Without shared memory in local.xml: a peer SIGKILLed while it held the lock of its
    // shared-memory port leaves it locked, and every send to it then blocks for Fast DDS's 1 s
    // lock timeout, holding the sending endpoint's mutex (seen: the plant stalled 1-5 s after a
    // driver was killed, and its peers took it for dead). A real-time run must survive a kill.
    bus.participant_profile = "roadrig_realtime_participant";
  }
  bus.peers = options.peers;
  bus.discovery_servers = options.discovery_servers;
  auto joined = std::make_unique<runtime::DdsBus>(bus);
  log::Info("{} on domain {}, run {}: {}", participant_name, options.domain_id, options.run_id,
            transport::DescribeTransports(bus));
  return joined;
}

void InstallStopHandlers() {
  struct sigaction action {};
  action.sa_handler = &OnStopSignal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

bool StopRequested() { return g_stop.load(); }

const char* RoleName(std::uint32_t role) {
  switch (role) {
    case msg::kRolePlant:
      return "plant";
    case msg::kRoleRoad:
      return "road";
    case msg::kRoleDriver:
      return "driver";
    case msg::kRoleMonitor:
      return "monitor";
    default:
      return "unknown";
  }
}

std::unique_ptr<Control> Control::Create(runtime::Bus* bus, std::uint32_t role,
                                         const std::string& parameter_hash,
                                         std::uint64_t exchange_steps,
                                         std::int64_t exchange_step_ns, std::uint32_t reads,
                                         bool realtime) {
  std::unique_ptr<Control> c(new Control());
  c->reads_ = reads;
  c->role_ = role;
  c->hash_ = parameter_hash;
  c->steps_ = exchange_steps;
  c->step_ns_ = exchange_step_ns;
  c->run_id_ = bus->run_id();
  c->clock_ = realtime ? 2 : 1;
  c->bus_ = bus;
  c->writer_ = std::make_unique<runtime::Writer<msg::RunControl>>(bus);
  c->reader_ = std::make_unique<runtime::Reader<msg::RunControl>>(bus);
  return c;
}

bool Control::Announce(Command command) {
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
  last_[role_] = command;
  const bool written = writer_->Write(m);
  // The last words of a process must reach the peers before its participant goes. An abort
  // often follows a dead peer, whose reader stays matched (and never acknowledges) until its
  // participant's lease ends: a short flush there, or the exit would wait the whole timeout.
  if (command == kEnd) writer_->Flush(std::chrono::seconds(1));
  if (command == kAbort) writer_->Flush(std::chrono::milliseconds(250));
  return written;
}

bool Control::Pump(std::chrono::milliseconds timeout, std::string* error) {
  msg::RunControl m;
  std::uint64_t sender = 0;  // the control writer of the process that sent m
  bool first = true;
  runtime::SampleInfo info;
  while (reader_->Take(&m, first ? timeout : std::chrono::milliseconds::zero(), &info)) {
    first = false;
    sender = info.writer;
    const std::uint32_t from = m.header().source_id();
    const std::string hash(m.parameter_hash_sha256().data(),
                           strnlen(m.parameter_hash_sha256().data(), 65));
    // A peer of another clock: its liveliness lease differs, and DDS would match nothing
    // between the two, silently. Refused like another scenario.
    const auto clock_name = [](std::uint32_t c) { return c == 2 ? "realtime" : "lockstep"; };
    const std::uint32_t their_clock = m.clock() == 2 ? 2 : 1;  // 0 (a field left out): lockstep
    if (hash != hash_ || their_clock != clock_) {
      const std::string mismatch =
          hash != hash_
              ? std::string("the ") + RoleName(from) +
                    " runs another scenario: its parameter hash " + hash + ", ours " + hash_
              : std::string("the ") + RoleName(from) + " runs with --clock " +
                    clock_name(their_clock) + ", this process with --clock " + clock_name(clock_);
      if (role_ != msg::kRolePlant) {
        // A peer leaves the judgement to the plant (it sees every peer's ready, kept for late
        // joiners) and waits for its abort, which then names both hashes here too.
        if (from == msg::kRolePlant) mismatch_ = mismatch;
        if (from == msg::kRolePlant && m.command() == kAbort) {
          *error = mismatch;
          return false;
        }
        continue;
      }
      // The plant refuses the run. First every process heard so far must match its control
      // writer, or the abort could leave with the plant, unread.
      last_[from] = std::max(last_[from], m.command());
      writer_->WaitForReaders(static_cast<int>(last_.size()) - 1, std::chrono::seconds(2));
      Announce(kAbort);
      *error = mismatch;
      return false;
    }
    if (m.command() == kAbort) {
      *error =
          mismatch_.empty() ? std::string("the ") + RoleName(from) + " aborted the run" : mismatch_;
      return false;
    }
    // Per process, not per role: a second driver (a person who may take over) reads the states
    // too, and the plant must wait for its reader as well as the scripted driver's.
    reads_of_[sender] = m.reads();
    role_of_[sender] = from;
    std::uint32_t& last = last_[from];
    last = std::max(last, m.command());
  }
  return true;
}

int Control::Readers(std::uint32_t mask) const {
  int n = 0;
  for (const auto& [sender, reads] : reads_of_) n += (reads & mask) != 0 ? 1 : 0;
  return n;
}

int Control::Readers(std::uint32_t mask, std::uint32_t role) const {
  int n = 0;
  for (const auto& [sender, reads] : reads_of_) {
    n += (reads & mask) != 0 && role_of_.at(sender) == role ? 1 : 0;
  }
  return n;
}

std::uint32_t Control::Last(std::uint32_t role) const {
  const auto it = last_.find(role);
  return it == last_.end() ? 0 : it->second;
}

std::string DescribeHeard(const std::vector<runtime::Participant>& seen, const std::string& run_id,
                          const std::vector<std::string>& missing) {
  struct Heard {
    std::string role, run, address;
    bool left;
  };
  std::vector<Heard> heard;
  int others = 0;
  for (const runtime::Participant& p : seen) {
    Heard h{"", "", p.address, p.left};
    if (runtime::ParseParticipantName(p.name, &h.role, &h.run)) {
      heard.push_back(h);
    } else {
      ++others;
    }
  }
  const auto at = [](const Heard& h) {
    return (h.address.empty() ? "" : " at " + h.address) + (h.left ? " (left since)" : "");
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
    text += (i == 0 ? " " : ", ") + heard[i].role + " of run " + heard[i].run + at(heard[i]);
  }
  text += other_programs + ".";
  for (const std::string& role : missing) {
    const Heard* same = nullptr;
    const Heard* other = nullptr;
    for (const Heard& h : heard) {
      if (h.role != role) continue;
      (h.run == run_id ? same : other) = &h;
    }
    if (same != nullptr) {
      text += " The " + role + " of run " + run_id + " was discovered" + at(*same) +
              " but none of its start-up messages arrived: its QoS file or version does not "
              "match this one's, or it is still starting.";
    } else if (other != nullptr) {
      text += " A " + role + " of run " + other->run + " was discovered" + at(*other) +
              ": started with another --run-id (this one is " + run_id + ")?";
    } else {
      text += " No " + role + " was discovered: not started, or its host is not among the peers.";
    }
  }
  return text;
}

bool Control::WaitFor(std::initializer_list<std::uint32_t> roles, Command command,
                      std::chrono::milliseconds timeout, std::string* error) {
  const auto deadline = bus_->clock().Now() + timeout;
  for (;;) {
    bool all = true;
    for (const std::uint32_t r : roles) all = all && Last(r) >= command;
    if (all) return true;
    const auto left = deadline - bus_->clock().Now();
    if (left <= std::chrono::nanoseconds::zero() || bus_->stop_requested()) {
      std::string missing;
      std::string waiting;  // heard, but not at `command` yet: it waits for others in turn
      std::vector<std::string> unheard;
      for (const std::uint32_t r : roles) {
        if (Last(r) >= command) continue;
        missing += std::string(missing.empty() ? "" : ", ") + RoleName(r);
        if (Last(r) == 0) {
          unheard.push_back(RoleName(r));
        } else {
          waiting += std::string(" The ") + RoleName(r) +
                     " is ready but did not start the run: it waits for another process (its "
                     "log names which).";
        }
      }
      *error =
          bus_->stop_requested()
              ? "stopped while waiting for " + missing
              : "timed out waiting for " + missing + "." +
                    (unheard.empty()
                         ? waiting
                         : DescribeHeard(bus_->Participants(), bus_->run_id(), unheard) + waiting);
      return false;
    }
    if (!Pump(std::min(std::chrono::duration_cast<std::chrono::milliseconds>(left),
                       std::chrono::milliseconds(250)),
              error)) {
      return false;
    }
  }
}

}  // namespace roadrig::node
