#pragma once
// The start-up barrier of a run, both sides, in one place (docs: the distributed protocol).
//
//   every process           announces ready (with the run's parameter hash, N, h_x, what it
//                            reads) and keeps announcing it while it waits
//   the plant (it leads)     waits until road and driver (and a required monitor) are ready,
//                            then until every reader of its state and progress topics is
//                            matched, then announces start
//   the others (they join)   wait for the plant's start, then (a producer) until every reader
//                            of its own topic is matched, then run
//
// Every wait is bounded by the barrier timeout (--barrier-timeout, 30 s by default); a timeout,
// a stop, an abort or another run's hash is the error text, which names what was missing.

#include <chrono>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <string>

#include "runtime/control.h"
#include "runtime/node_common.h"
#include "runtime/status.h"

namespace roadrig::node {

/// The barrier's bound on every wait of the start.
inline std::chrono::milliseconds BarrierTimeout(const NodeOptions& options) {
  return std::chrono::milliseconds(std::llround(options.barrier_timeout_s * 1000));
}

/// The leader's first half: ready, then every role of `roles` ready with our hash. False with
/// `error`.
inline bool LeadReady(const NodeOptions& options, Control* control, StatusReporter* status,
                      std::initializer_list<msg::Role> roles, std::string* error) {
  control->Announce(msg::kCommandReady);
  status->Set(kStatusReady);
  if (control->WaitFor(roles, msg::kCommandReady, BarrierTimeout(options), error) !=
      WaitOutcome::kDone) {
    return false;
  }
  // One run per run id: a plant that holds it is heard before this one starts.
  if (!control->admission().HearOtherPlants(std::chrono::seconds(2), error)) return false;
  // Every driver of the run id that discovery found, ready too (at most 2 s more).
  if (!control->admission().HearDiscoveredDrivers(std::chrono::seconds(2), error)) return false;
  // Its readers matched the producers' writers on its own side (Control::NeedsWriter).
  if (!control->AwaitWriters(BarrierTimeout(options), error)) return false;
  control->admission().Admit();  // who is part of the run: its start names them
  return true;
}

/// Every process that said (in its ready) that it reads `mask` matched as a reader of `writer`
/// (by its participant: a reader of anyone else does not count), so that none misses the first
/// samples. False with `error` naming `topic` and the counts.
template <class T>
bool AwaitReaders(const NodeOptions& options, Control* control, runtime::Writer<T>* writer,
                  std::uint32_t mask, const char* topic, std::string* error) {
  const std::vector<std::uint64_t> readers = control->ReaderParticipants(mask);
  if (writer->WaitForReadersOf(readers, BarrierTimeout(options))) return true;
  *error = std::to_string(writer->matched()) + " readers of " + topic + " matched, not one of " +
           "each of the " + std::to_string(readers.size()) + " processes that read it";
  return false;
}

/// The leader's second half, once its readers are matched: start, running.
inline void LeadStart(Control* control, StatusReporter* status) {
  control->Announce(msg::kCommandStart);
  status->Set(kStatusRunning);
}

/// A joiner: ready, then the plant's start; the status stays at ready (the caller says running
/// once it is: a producer first awaits its readers). False with `error`.
inline bool JoinStart(const NodeOptions& options, Control* control, StatusReporter* status,
                      std::string* error) {
  // Ready once its readers matched their writers on its own side (Control::NeedsWriter), so
  // that the plant's start finds them taking the first samples.
  if (!control->AwaitWriters(BarrierTimeout(options), error)) return false;
  control->Announce(msg::kCommandReady);
  status->Set(kStatusReady);
  if (control->WaitFor({msg::kRolePlant}, msg::kCommandStart, BarrierTimeout(options), error) !=
      WaitOutcome::kDone) {
    return false;
  }
  return true;
}

}  // namespace roadrig::node
