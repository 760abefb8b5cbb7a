#pragma once
// What a process of a run is beside the endpoints of its bus (runtime/bus.h): the clock every loop
// of it reads and sleeps on, its run id, its stop request, and what its participant discovered on
// the domain. A role gets both, apart (runtime::Role::Configure); a join gives one object that is
// both (Joined), since a Fast DDS participant or a process of the in-memory world is.

#include <string>
#include <vector>

#include "idl/roadrig.h"
#include "runtime/bus.h"
#include "runtime/clock.h"
#include "runtime/header.h"

namespace roadrig::runtime {

/// Another participant this process discovered on its domain, whatever its run (for the
/// diagnosis of a start that found nobody: node::DescribeHeard). What its name tells of a process
/// of the project is read once, where the bus learns of it (ParticipantNamed).
struct Participant {
  /// "roadrig plant run t1" for a process of the project (ParticipantName), or
  /// another program's participant name.
  std::string name;
  /// A process of the project: a participant named "roadrig WHAT run RUN".
  bool roadrig = false;
  /// What a process of the project is, as its name says, for messages: "plant", "doctor";
  /// empty for another program's participant.
  std::string process;
  /// Its role in its run: kRoleNone for another program's participant and for a process of the
  /// project that takes none (roadrig doctor).
  msg::Role role = msg::kRoleNone;
  /// The run it is of (its --run-id; "*" for roadrig doctor); empty for another program's.
  std::string run_id;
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

/// A participant discovered under `name`, with what the name tells of a process of the project
/// ("roadrig ROLE run RUN": Participant::roadrig, process, role, run_id); for another program's
/// participant the name alone. The buses make every Participant with it.
inline Participant ParticipantNamed(std::string name) {
  static constexpr char kPrefix[] = "roadrig ";
  constexpr std::size_t kPrefixSize = sizeof kPrefix - 1;
  Participant p;
  const std::size_t at = name.find(" run ");
  if (name.rfind(kPrefix, 0) == 0 && at != std::string::npos && at >= kPrefixSize) {
    p.roadrig = true;
    p.process = name.substr(kPrefixSize, at - kPrefixSize);
    p.role = msg::RoleNamed(p.process);
    p.run_id = name.substr(at + 5);
  }
  p.name = std::move(name);
  return p;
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
