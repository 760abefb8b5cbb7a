#pragma once
// The in-memory bus and simulated clock of the runtime's tests: the four roles run in one
// process, each on a thread of its own, over a bus that keeps the QoS contract of runtime/bus.h
// (back-pressure, transient local, liveliness, exclusive ownership, partitions), on a clock that
// advances only when every role waits. Time is therefore never lost to a busy machine: a
// protocol case that ends with a timeout ends with it at the same simulated time on any load,
// and a run in lockstep takes no simulated time at all unless something stalls it.
//
// Quiescence: a thread spawned here is an actor of the world. Every blocking call of an actor
// (a take, a wait for readers, a flush, a sleep) registers its deadline; when every actor is
// blocked, the clock jumps to the earliest deadline. Any change (a sample, a match, a kill)
// wakes every waiter to check its condition again. Actors woken at the same simulated instant
// run in any order: a case whose outcome hangs on such a tie (a producer returning exactly at
// one of the plant's deadlines) is a race in a real process too; a test offsets its times.

#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <string>

#include "runtime/bus.h"
#include "runtime/process_context.h"

namespace roadrig::runtime {

/// How the simulated network behaves.
struct SimSettings {
  /// A killed process's endpoints leave their peers after this (the participant lease of
  /// deploy/qos).
  std::chrono::nanoseconds participant_lease = std::chrono::milliseconds(600);
  /// Liveliness leases of the writers of the lockstep topics: lockstep and --clock realtime.
  std::chrono::nanoseconds lockstep_lease = std::chrono::milliseconds(200);
  std::chrono::nanoseconds realtime_lease = std::chrono::milliseconds(100);
  /// Every process authenticates its peers (DDS Security: ProcessContext::secured).
  bool secured = false;
};

/// A simulated network and clock shared by the processes of one test.
class SimWorld {
 public:
  explicit SimWorld(SimSettings settings = {});
  ~SimWorld();
  SimWorld(const SimWorld&) = delete;
  SimWorld& operator=(const SimWorld&) = delete;

  /// The bus of process `process` (a name unique in the world) in the partition of `run_id`;
  /// `realtime`: the short liveliness lease and never-blocking writers of --clock realtime.
  /// Joining again under a name whose bus is gone is a new participant of that process (its
  /// peers see the old one leave).
  std::unique_ptr<Joined> Join(const std::string& process, const std::string& run_id,
                               bool realtime = false);
  /// Runs `body` on a thread of its own, an actor of the clock; its return value is the
  /// process's exit code (137 when it was killed).
  void Spawn(const std::string& process, std::function<int()> body);
  /// While held, the clock does not move: a test holds it while it spawns the actors of a run,
  /// so that the first one cannot run the clock on alone (to its timeouts) before the others
  /// exist. Hold and Release nest.
  void Hold();
  void Release();
  /// Waits for every spawned thread; exit codes by process.
  std::map<std::string, int> JoinAll();
  /// Kills `process` as SIGKILL would: every later bus call of it throws ProcessKilled; its
  /// writers stop asserting liveliness (lost after their lease) and its endpoints leave their
  /// peers after the participant lease. Callable from any thread.
  void Kill(const std::string& process);
  /// As a DDS Security handshake that stalled leaves two participants: the buses of `a` and
  /// `b` joined so far list each other (discovery) but match no endpoint of each other, so
  /// neither hears the other. A bus joined later under either name is not severed, unless
  /// `later_joins_too`.
  void Sever(const std::string& a, const std::string& b, bool later_joins_too = false);
  /// Asks `process` to stop (SIGTERM): its stop_requested() turns true.
  void Stop(const std::string& process);
  /// Simulated now.
  TimePoint Now() const;
  /// From an actor: blocks until simulated time `t`.
  void SleepUntil(TimePoint t);

  class Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace roadrig::runtime
