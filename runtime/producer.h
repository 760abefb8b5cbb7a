#pragma once
// The lifecycle the road and driver processes share: ready, the plant's start, publish every
// exchange step (blocking on the reader's back-pressure, never spinning), then the plant's end.

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <optional>
#include <string>

#include "runtime/barrier.h"
#include "runtime/control.h"
#include "runtime/lifecycle.h"
#include "runtime/log.h"
#include "runtime/node_common.h"
#include "runtime/status.h"

namespace roadrig::node {

/// The exchange grid of a run, as the plant computes it: step k at GridTime(k * m, h).
struct ExchangeGrid {
  std::uint64_t steps = 0;                 ///< N
  long long integration_per_exchange = 0;  ///< m
  double integration_step_s = 0.0;         ///< h
  std::int64_t exchange_step_ns = 0;
  double Time(std::uint64_t k) const {
    return static_cast<double>(static_cast<long long>(k) * integration_per_exchange) *
           integration_step_s;
  }
};

/// Keeps an open-loop producer inside a bounded window ahead of the plant: step j is published
/// only once the plant has reported progress to step j - window. The plant takes its inputs
/// by step and leaves the rest in the DDS history, so this window, not the history size, is what
/// bounds how far a producer runs ahead (docs/model.md 10: "open-loop producers may run ahead
/// inside a bounded window"). Reads the progress topic (every kProgressEvery steps), not the state
/// topic: a state sample per step to each producer costs more than the plant's work, and leaving
/// the bound to the DDS history (a full reader) is slower still. Blocks on a WaitSet.
class Pacer {
 public:
  /// Throws runtime::Error. `realtime`: the peers' vanish grace of --clock realtime. `control`
  /// (when given) tells this process's plant from another run's: only its progress counts, and
  /// the reader is held while the process waits at its barrier.
  static std::unique_ptr<Pacer> Create(runtime::Bus* bus, runtime::ProcessContext* process,
                                       std::uint64_t window, bool realtime,
                                       Control* control = nullptr) {
    std::unique_ptr<Pacer> p(new Pacer(process, realtime));
    p->window_ = window;
    p->progress_ = std::make_unique<runtime::Reader<msg::Progress>>(bus);
    if (control != nullptr) {
      p->progress_->AcceptOnly(
          [control](std::uint64_t participant) {
            return control->binding().FromOurPlant(participant);
          },
          &process->clock());
      control->WhileWaiting([reader = p->progress_.get()] { reader->Hold(); });
    }
    return p;
  }
  /// Blocks until the plant's progress is heard (its last value is kept for late joiners) and
  /// returns it: where a producer restarted mid-run (--rejoin) takes up. False with `error`.
  bool Latest(std::uint64_t* step, double timeout_s, std::string* error) {
    Drain();
    const runtime::Waited waited =
        runtime::WaitWithin(*process_,
                            std::chrono::duration_cast<std::chrono::nanoseconds>(
                                std::chrono::duration<double>(timeout_s)),
                            [this](std::chrono::nanoseconds slice) {
                              msg::Progress s;
                              if (!seen_ && progress_->Take(&s, slice)) Note(s);
                              return seen_;
                            });
    if (waited == runtime::Waited::kStopped) *error = "stopped";
    if (waited == runtime::Waited::kTimedOut) {
      *error = "no progress of the plant heard within " + std::to_string(timeout_s) +
               " s: is the run under way?";
    }
    *step = latest_;
    return waited == runtime::Waited::kDone;
  }
  /// The first step a producer publishes: 0, or with --rejoin kRejoinMargin steps after the
  /// plant's progress (said in the log). False with `error`.
  bool FirstStep(const NodeOptions& options, std::uint64_t last_step, std::uint64_t* first,
                 std::string* error);
  /// The pacing of a producer's step j: nothing when step j may be published; else, unless the
  /// plant vanished (kFailed with `error`: PlantThere, before every take), a wait of up to
  /// `period` for its progress, and what the step returns: kProgress when progress came (not yet
  /// far enough), kWaiting when none did.
  template <class W>
  std::optional<runtime::Role::StepResult> Wait(std::uint64_t j, std::chrono::nanoseconds period,
                                                runtime::Writer<W>* watched, std::string* error) {
    using StepResult = runtime::Role::StepResult;
    Drain();
    if (Allows(j)) return std::nullopt;
    if (!PlantThere(watched, error)) return StepResult::kFailed;
    msg::Progress s;
    if (!progress_->Take(&s, period)) return StepResult::kWaiting;
    Note(s);
    Drain();
    if (Allows(j)) return std::nullopt;
    return StepResult::kProgress;
  }
  /// While Wait waits: false with `error` once the plant vanished: its reader of `watched` (a
  /// writer of this process) left with its participant, or its progress writer vanished
  /// (node::VanishWatch).
  template <class W>
  bool PlantThere(runtime::Writer<W>* watched, std::string* error) {
    if (watched->matched() == 0) {
      *error = "the plant vanished (its reader is gone)";
      return false;
    }
    if (plant_watch_.Vanished(progress_->alive_writers(), progress_->matched())) {
      *error = std::string("the plant vanished (progress: ") + plant_watch_.why() + ")";
      return false;
    }
    return true;
  }
  /// What Wait waits for at step j, for the timeout's message (runtime::Role::Awaited).
  static std::string Awaited(std::uint64_t j) {
    return "progress of the plant for step " + std::to_string(j);
  }

 private:
  Pacer(runtime::ProcessContext* process, bool realtime)
      : process_(process), plant_watch_(VanishWatch::For(&process->clock(), realtime)) {}
  void Note(const msg::Progress& s) {
    latest_ = seen_ ? std::max(latest_, s.header().step()) : s.header().step();
    seen_ = true;
    plant_watch_.Heard();  // the plant's progress proves it alive
  }
  void Drain() {
    msg::Progress s;
    while (progress_->TryTake(&s)) Note(s);
  }
  bool Allows(std::uint64_t j) const { return j <= window_ || (seen_ && latest_ + window_ >= j); }
  runtime::ProcessContext* process_;
  std::unique_ptr<runtime::Reader<msg::Progress>> progress_;
  std::uint64_t window_ = 0;
  std::uint64_t latest_ = 0;
  bool seen_ = false;
  VanishWatch plant_watch_;
};

/// Exchange steps an open-loop producer may run ahead of the plant.
inline constexpr std::uint64_t kProducerWindow = 256;
/// Where a producer restarted mid-run (--rejoin) takes up: this many steps after the plant's
/// last reported progress (every 8 steps in real time, where a rejoin matters; 32 ms at 1 kHz of
/// margin for the report's age and the producer's first samples).
inline constexpr std::uint64_t kRejoinMargin = 32;
/// The plant reports its progress every this many steps (a quarter of the window, so that a
/// producer is never held back by the reporting alone).
inline constexpr std::uint64_t kProgressEvery = 64;

/// The start of a producer (road or driver), after its entities exist (runtime/barrier.h): ready,
/// the plant's start, a required monitor's ready (the control topic is transient local, but the
/// plant's start may arrive before it), every process that says it reads its topic (`mask`)
/// matched, running. False with `error`.
template <class T>
bool StartProducing(const NodeOptions& options, Control* control, StatusReporter* status,
                    runtime::Writer<T>* writer, std::uint32_t mask, std::string* error) {
  // Ready once its writer has matched the plant's reader on its own side: with DDS Security that
  // side can come late, and in real time the plant's clock starts soon after the start. Other
  // readers of the topic (a monitor that says it reads it) are awaited by their reads bits below;
  // roadrig's own monitor does not read the input topics (the plant's account covers them).
  control->NeedsWriter([writer] { return writer->matched(); },
                       "the plant's reader of this process's topic");
  if (!JoinStart(options, control, status, error)) return false;
  if (options.monitor_required &&
      control->WaitFor({msg::kRoleMonitor}, msg::kCommandReady, BarrierTimeout(options), error) !=
          WaitOutcome::kDone) {
    return false;
  }
  if (!AwaitReaders(options, control, writer, mask, "this process's topic", error)) return false;
  status->Set(kStatusRunning);
  return true;
}

/// The end of a producer, once it published step N: done, the plant's end, and every sample
/// acknowledged by every reader before the writer goes (the plant has them all by its end; a
/// monitor may still be catching up, and over UDP repairing a lost packet). False with `error`.
template <class T>
bool FinishProducing(const ExchangeGrid& grid, Control* control, StatusReporter* status,
                     runtime::Writer<T>* writer, std::string* error) {
  status->Set(kStatusDone, grid.steps + 1);
  status->Flush();
  if (!AwaitEnd(control, writer, error)) return false;
  if (writer->Flush(std::chrono::seconds(5))) return true;
  *error = "the last samples were not acknowledged";
  return false;
}

/// Publishes `sample` through `writer`, retrying while the plant is alive and no stop was asked;
/// false with `error` when the plant is gone.
template <class T>
bool PublishBlocking(const runtime::ProcessContext& process, runtime::Writer<T>* writer,
                     const T& sample, std::string* error) {
  while (!writer->Write(sample)) {
    if (process.stop_requested()) {
      *error = "stopped";
      return false;
    }
    if (writer->matched() == 0) {
      *error = "the plant vanished (its reader is gone)";
      return false;
    }
  }
  return true;
}

/// Waits for the plant's end of run, watching that it is still there. `watched` is any writer of
/// this process that the plant reads.
template <class T>
bool AwaitEnd(Control* control, runtime::Writer<T>* watched, std::string* error) {
  for (;;) {
    const WaitOutcome waited = control->WaitFor({msg::kRolePlant}, msg::kCommandEnd,
                                                std::chrono::milliseconds(500), error);
    if (waited != WaitOutcome::kDone) {
      if (waited != WaitOutcome::kTimedOut) return false;  // stop, abort or a foreign hash
      if (watched->matched() == 0) {
        *error = "the plant vanished before the end of the run";
        return false;
      }
      continue;
    }
    return true;
  }
}

inline bool Pacer::FirstStep(const NodeOptions& options, std::uint64_t last_step,
                             std::uint64_t* first, std::string* error) {
  *first = 0;
  if (!options.rejoin) return true;
  std::uint64_t progress = 0;
  if (!Latest(&progress, options.barrier_timeout_s, error)) return false;
  // The progress heard is a few steps old and the plant runs on meanwhile: a margin ahead of it
  // that is not yet due (the steps before were held by the plant).
  *first = std::min(progress + kRejoinMargin, last_step);
  log::Info("rejoining at step {} (the plant reported {})", *first, progress);
  return true;
}

}  // namespace roadrig::node
