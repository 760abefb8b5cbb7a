// `roadrig doctor`: a preflight of a lab (docs/lab.md, "roadrig doctor"). It joins the domain as
// the roles would (the same --peers or --qos), listens for a bounded time to every run's control
// announcements and to the other doctors, and reports the roadrig processes and hosts it found,
// the round trip and clock offset to each host where another doctor runs, and what is missing
// with its likely cause. Exit 0 when nothing is missing, 1 otherwise; it never waits longer than
// --seconds plus the teardown bound.

#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <memory>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "cli/data_files.h"
#include "config/config_error.h"
#include "runtime/header.h"
#include "runtime/lifecycle.h"
#include "runtime/log.h"
#include "runtime/node_common.h"
#include "runtime/security.h"
#include "runtime/transport.h"

namespace roadrig::cli {
namespace {

struct DoctorArgs {
  int domain = 0;
  std::vector<std::string> peers;
  std::vector<std::string> discovery_servers;
  std::string qos;
  double seconds = 3.0;
  std::string security;  // --security DIR: as its identity "doctor"
};

// CLOCK_REALTIME in ns: the clock whose offset between hosts the monitor's latency figures
// depend on.
std::int64_t WallNs() {
  timespec ts{};
  ::clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000 + ts.tv_nsec;
}

std::string Text(const char* chars, std::size_t size) {
  return std::string(chars, strnlen(chars, size));
}

// The value at quantile q of sorted `v`.
double Quantile(const std::vector<double>& v, double q) {
  const auto i = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size())));
  return v[std::min(v.size() - 1, i == 0 ? 0 : i - 1)];
}

// A process heard on a control topic, by its control writer.
struct Process {
  msg::Role role = msg::kRoleNone;
  std::string run_id;
  std::string hash;
  msg::Clock clock = msg::kClockLockstep;
  msg::Command command = msg::kCommandNone;
};

// Another doctor, by its id.
struct Doctor {
  std::string host;
  std::vector<double> rtt_ms;
  std::vector<double> offset_ms;
};

const char* CommandName(msg::Command c) {
  switch (c) {
    case msg::kCommandReady:
      return "ready";
    case msg::kCommandStart:
      return "running";
    case msg::kCommandEnd:
      return "ended";
    case msg::kCommandAbort:
      return "aborted";
    default:
      return "?";
  }
}

int RunDoctor(const DoctorArgs& a) {
  transport::BusOptions o;
  o.domain_id = a.domain;
  o.run_id = "*";  // the partition "roadrig.*": every run's topics
  o.qos_file = a.qos.empty() ? DefaultQosFile() : a.qos;
  o.participant_name = "roadrig doctor";
  o.peers = a.peers;
  o.discovery_servers = a.discovery_servers;
  if (!a.security.empty()) {
    const std::string why = security::Check(a.security, "doctor", "doctor", &o.security);
    if (!why.empty()) throw config::ConfigError("--security", "", why);
  }
  // Its own participant, not a process's bus: the probe is no topic of a run.
  std::unique_ptr<transport::DdsParticipant> bus;
  std::unique_ptr<runtime::Reader<msg::RunControl>> controls;
  std::unique_ptr<runtime::Reader<msg::DoctorProbe>> probes_in;
  std::unique_ptr<runtime::Writer<msg::DoctorProbe>> probes_out;
  try {
    bus = transport::DdsParticipant::Create(o);
    controls = std::make_unique<runtime::Reader<msg::RunControl>>(
        transport::DdsReader<msg::RunControl>::Create(bus.get()));
    probes_in = std::make_unique<runtime::Reader<msg::DoctorProbe>>(
        transport::DdsReader<msg::DoctorProbe>::Create(bus.get()));
    probes_out = std::make_unique<runtime::Writer<msg::DoctorProbe>>(
        transport::DdsWriter<msg::DoctorProbe>::Create(bus.get()));
  } catch (const runtime::Error& e) {
    log::Error("failed: {}", e.what());
    return kExitFailed;
  }
  std::printf("roadrig doctor on domain %d: %s; listening %.1f s\n", a.domain,
              transport::DescribeTransports(o).c_str(), a.seconds);
  std::fflush(stdout);

  std::random_device random;
  const std::uint64_t me = (static_cast<std::uint64_t>(random()) << 32) | random() | 1;
  char host[64] = {};
  ::gethostname(host, sizeof host - 1);
  std::map<std::uint64_t, Process> processes;       // by control writer
  std::map<std::uint64_t, std::string> unreadable;  // by control writer: why (InvalidControl)
  std::map<std::uint64_t, Doctor> doctors;          // by doctor id
  using Clock = std::chrono::steady_clock;
  const auto end = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                      std::chrono::duration<double>(a.seconds));
  auto next_probe = Clock::now();
  std::uint32_t seq = 0;
  while (Clock::now() < end) {
    if (Clock::now() >= next_probe) {
      msg::DoctorProbe p;
      p.header(msg::MakeHeader("doctor", 0, 0, msg::kRoleNone));
      p.sender(me);
      p.seq(++seq);
      p.t1_ns(WallNs());
      std::copy(host, host + sizeof host, p.host().begin());
      probes_out->Write(p);
      next_probe += std::chrono::milliseconds(100);
    }
    const auto wait = std::max(Clock::duration::zero(), std::min(next_probe, end) - Clock::now());
    msg::DoctorProbe p;
    if (probes_in->Take(&p, std::chrono::duration_cast<std::chrono::milliseconds>(wait) +
                                std::chrono::milliseconds(1))) {
      const std::int64_t received = WallNs();
      if (p.sender() != me) {
        doctors[p.sender()].host = Text(p.host().data(), p.host().size());
        if (p.echo_of() == 0) {  // another doctor's probe: answered
          msg::DoctorProbe answer = p;
          answer.sender(me);
          answer.echo_of(p.sender());
          answer.t2_ns(received);
          std::copy(host, host + sizeof host, answer.host().begin());
          answer.t3_ns(WallNs());
          probes_out->Write(answer);
        } else if (p.echo_of() == me) {  // the answer to one of ours
          const double t1 = static_cast<double>(p.t1_ns());
          const double t2 = static_cast<double>(p.t2_ns());
          const double t3 = static_cast<double>(p.t3_ns());
          const double t4 = static_cast<double>(received);
          Doctor& d = doctors[p.sender()];
          d.rtt_ms.push_back(((t4 - t1) - (t3 - t2)) / 1e6);
          d.offset_ms.push_back(((t2 - t1) + (t3 - t4)) / 2e6);
        }
      }
    }
    msg::RunControl c;
    runtime::SampleInfo info;
    while (controls->TryTake(&c, &info)) {
      if (std::string why = node::InvalidControl(c); !why.empty()) {
        unreadable[info.writer] = "a control message of run " + msg::RunId(c.header()) + ": " + why;
        continue;
      }
      Process& process = processes[info.writer];
      process.role = c.header().source_id();
      process.run_id = msg::RunId(c.header());
      process.hash = Text(c.parameter_hash_sha256().data(), c.parameter_hash_sha256().size());
      process.clock = node::ClockOf(c);
      process.command = c.command();
    }
  }
  const std::vector<runtime::Participant> seen = bus->Participants();

  // Hosts: every participant by its first address.
  std::map<std::string, std::vector<std::string>> hosts;
  int others = 0;
  for (const runtime::Participant& p : seen) {
    if (p.refused) continue;  // under problems
    if (!p.roadrig) ++others;
    const std::string version =
        p.version.rfind(runtime::kVersionPrefix, 0) == 0 ? " (" + p.version + ")" : "";
    hosts[p.address.empty() ? "(this machine, shared memory)" : p.address].push_back(
        p.roadrig ? p.process + " run " + p.run_id + version + (p.left ? " (left)" : "")
                  : "another program's participant");
  }
  std::printf("hosts (%zu participants discovered):\n", seen.size());
  if (hosts.empty()) std::printf("  none\n");
  for (const auto& [address, names] : hosts) {
    std::string line;
    for (const std::string& n : names) line += (line.empty() ? "" : ", ") + n;
    std::printf("  %s: %s\n", address.c_str(), line.c_str());
  }
  std::printf("processes (their control messages):\n");
  if (processes.empty()) std::printf("  none\n");
  for (const auto& [writer, p] : processes) {
    std::printf("  %-7s run %-12s clock %-8s hash %.12s  %s\n", msg::RoleName(p.role),
                p.run_id.c_str(), node::ClockName(p.clock), p.hash.c_str(), CommandName(p.command));
  }
  std::printf("doctors (round trip and clock offset to their hosts):\n");
  if (doctors.empty()) std::printf("  none (run roadrig doctor on the other hosts meanwhile)\n");
  for (auto& [id, d] : doctors) {
    if (d.rtt_ms.empty()) {
      std::printf("  %s: heard, no answer to our probes\n", d.host.c_str());
      continue;
    }
    std::sort(d.rtt_ms.begin(), d.rtt_ms.end());
    std::sort(d.offset_ms.begin(), d.offset_ms.end());
    std::printf("  %s: round trip p50 %.3f ms, p99 %.3f ms (%zu probes); its clock %+.3f ms\n",
                d.host.c_str(), Quantile(d.rtt_ms, 0.5), Quantile(d.rtt_ms, 0.99), d.rtt_ms.size(),
                Quantile(d.offset_ms, 0.5));
  }

  // What is missing, with its likely cause.
  std::vector<std::string> problems;
  for (const std::string& peer : a.peers) {
    // Loopback: this machine's processes, which may announce shared memory only.
    const bool loopback = peer.rfind("127.", 0) == 0;
    bool answered = false;
    for (const runtime::Participant& p : seen) {
      answered = answered ||
                 std::find(p.addresses.begin(), p.addresses.end(), peer) != p.addresses.end() ||
                 (loopback && p.addresses.empty());
    }
    if (!answered) {
      problems.push_back(
          "no answer from " + peer + ": no roadrig process or doctor runs there on domain " +
          std::to_string(a.domain) + ", its firewall drops UDP, or the address is mistyped");
    }
  }
  std::map<std::string, std::vector<const Process*>> by_run;
  for (const auto& [writer, p] : processes) by_run[p.run_id].push_back(&p);
  for (const auto& [run, list] : by_run) {
    int plants = 0;
    std::set<std::string> hashes;
    std::set<msg::Clock> clocks;
    for (const Process* p : list) {
      plants += p->role == msg::kRolePlant ? 1 : 0;
      hashes.insert(p->hash);
      clocks.insert(p->clock);
    }
    if (plants > 1) {
      problems.push_back(std::to_string(plants) + " plants on run " + run +
                         ": two runs on one run id (give each its own --run-id)");
    }
    if (hashes.size() > 1) {
      problems.push_back("run " + run + ": processes of different scenarios (" +
                         std::to_string(hashes.size()) + " parameter hashes)");
    }
    if (clocks.size() > 1) problems.push_back("run " + run + ": lockstep and realtime processes");
  }
  for (const auto& [writer, why] : unreadable) {
    problems.push_back(why + " (another program's, or of another protocol version)");
  }
  // DDS Security: participants Fast DDS refused (docs/security.md).
  for (const runtime::Participant& p : seen) {
    if (p.refused) {
      problems.push_back(p.name +
                         " was refused: it failed authentication (no certificate of this lab's "
                         "authority, an expired or tampered one, or permissions that do not "
                         "match)");
    }
  }
  // Versions: every process of the project announces its own; one that differs from this
  // doctor's may not match its peers' topics or numbers.
  const std::string own = std::string(runtime::kVersionPrefix) + ROADRIG_VERSION;
  std::map<std::string, std::set<std::string>> versions;  // version -> "role of run R"
  for (const runtime::Participant& p : seen) {
    if (p.left || !p.roadrig) continue;
    versions[p.version.empty() ? "(none announced)" : p.version].insert(p.process + " of run " +
                                                                        p.run_id);
  }
  for (const auto& [version, who] : versions) {
    if (version == own) continue;
    std::string list;
    for (const std::string& w : who) list += (list.empty() ? "" : ", ") + w;
    problems.push_back(version + " (this doctor: " + own + "): " + list +
                       "; every machine of a rig needs the same build (docs/lab.md)");
  }
  for (const runtime::Participant& p : seen) {
    // A role of a run that sent no control message here: its topics do not match. A process
    // of the project of no role (a doctor) sends none.
    if (p.left || p.role == msg::kRoleNone || by_run.count(p.run_id) != 0) continue;
    problems.push_back(
        "the " + p.process + " of run " + p.run_id + (p.address.empty() ? "" : " at " + p.address) +
        " was discovered but none of its control messages arrived: another QoS file or "
        "version, it is still starting, or it runs with DDS Security" +
        (a.security.empty() ? " (give this doctor --security DIR)"
                            : " of another lab (this doctor's authority is not its)"));
  }
  if (others > 0) {
    std::printf("(%d participants of other programs on this domain)\n", others);
  }
  for (const std::string& p : problems) std::printf("problem: %s\n", p.c_str());
  std::printf("roadrig doctor: %s\n",
              problems.empty() ? "nothing missing" : "something is missing (above)");
  std::fflush(stdout);
  const int code = problems.empty() ? kExitDone : kExitFailed;
  runtime::ArmTeardownWatchdog(code);
  return code;
}

}  // namespace

void RegisterDoctorCommand(CLI::App& app, CommandRegistry* registry) {
  auto a = std::make_shared<DoctorArgs>();
  CLI::App* sub = app.add_subcommand(
      "doctor",
      "Preflight of a lab: the roadrig processes, hosts and other doctors on a domain, the "
      "round trip and clock offset between hosts, and what is missing (exit 0 or 1)");
  sub->add_option("--domain", a->domain, "DDS domain id (0-232)")
      ->check(CLI::Range(0, 232))
      ->capture_default_str();
  sub->add_option("--peers", a->peers,
                  "the IPv4 addresses of the rig's hosts, ADDR[,ADDR...], as the roles get them; "
                  "each must answer")
      ->delimiter(',')
      ->check(Ipv4Check());
  sub->add_option("--discovery-server", a->discovery_servers,
                  "Fast DDS discovery servers, IPV4:PORT[,IPV4:PORT...], as the roles get them")
      ->delimiter(',');
  sub->add_option("--qos", a->qos, "QoS profile file (default deploy/qos/local.xml)");
  sub->add_option("--security", a->security,
                  "DDS Security: the lab's folder (its identity 'doctor'); a secured lab is "
                  "invisible without it");
  sub->add_option("--seconds", a->seconds, "how long to listen")
      ->check(FiniteIn(0.5, 60.0))
      ->capture_default_str();
  registry->Add(sub, [a] { return RunDoctor(*a); });
}

}  // namespace roadrig::cli
