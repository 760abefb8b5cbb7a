#pragma once
// What a process of a run is beside the endpoints of its bus (runtime/bus.h): the clock every loop
// of it reads and sleeps on, its run id, its stop request, and what its participant discovered on
// the domain. A role gets both, apart (runtime::Role::Configure); a join gives one object that is
// both (Joined), since a Fast DDS participant or a process of the in-memory world is.

#include <string>
#include <vector>

#include "runtime/bus.h"
#include "runtime/clock.h"

namespace roadrig::runtime {

/// Another participant this process discovered on its domain, whatever its run (for the
/// diagnosis of a start that found nobody: node::DescribeHeard).
struct Participant {
  /// "roadrig plant run t1" for a process of the project (ParticipantName), or
  /// another program's participant name.
  std::string name;
  /// Its first unicast IPv4 address, or "" when it announced none (shared memory only).
  std::string address;
  /// Every unicast IPv4 address it announced (a host with several interfaces).
  std::vector<std::string> addresses;
  /// It has left since (its process ended, or its lease expired).
  bool left = false;
  /// It left because its lease expired (it did not say it was leaving).
  bool lease_ended = false;
  /// DDS Security refused it: it failed authentication (`name` then says its GUID prefix).
  bool refused = false;
  /// What its participant's user data says: "roadrig 0.1.0+abc1234" for a process of the
  /// project (kVersionPrefix), "" for most other programs.
  std::string version;
};

/// The start of the user data every process of the project announces, followed by its version.
inline constexpr const char* kVersionPrefix = "roadrig ";

/// The participant name of a process of the project: "roadrig plant run t1" for `base`
/// "roadrig plant" on run t1, so that a process of another run tells what it heard.
inline std::string ParticipantName(const std::string& base, const std::string& run_id) {
  return base + " run " + run_id;
}

/// The role and run id in a participant name of the project ("roadrig ROLE run RUN"); false
/// for another program's participant.
inline bool ParseParticipantName(const std::string& name, std::string* role, std::string* run) {
  static constexpr char kPrefix[] = "roadrig ";
  constexpr std::size_t kPrefixSize = sizeof kPrefix - 1;
  const std::size_t at = name.find(" run ");
  if (name.rfind(kPrefix, 0) != 0 || at == std::string::npos || at < kPrefixSize) return false;
  *role = name.substr(kPrefixSize, at - kPrefixSize);
  *run = name.substr(at + 5);
  return true;
}

/// A process's clock, run, stop request and discovery.
class ProcessContext {
 public:
  virtual ~ProcessContext() = default;
  /// The clock every loop of this process reads and sleeps on.
  virtual Clock& clock() = 0;
  virtual const std::string& run_id() const = 0;
  /// Whether this process was asked to stop (SIGINT/SIGTERM, or a test's stop).
  virtual bool stop_requested() const = 0;
  /// The participants of other processes discovered so far, of every run, those that left
  /// since included (a peer that gave up first is still worth naming).
  virtual std::vector<Participant> Participants() const = 0;
  /// Whether the participant authenticates its peers (DDS Security): a peer discovered but
  /// never heard may then be a handshake that stalled (node::Control, kUnheardPlantRejoin).
  virtual bool secured() const { return false; }
};

/// What joining a run gives a process: its bus and its process context, in one object.
class Joined : public Bus, public ProcessContext {};

}  // namespace roadrig::runtime
