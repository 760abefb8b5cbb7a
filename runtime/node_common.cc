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

}  // namespace roadrig::node
