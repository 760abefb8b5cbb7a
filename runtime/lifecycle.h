#pragma once
// The lifecycle every role's process goes through (docs/architecture.md; ros2_control's managed
// nodes):
//   Configure  every endpoint made (an exception names what failed), nothing announced yet
//   Activate   ready, the start-up barrier of the role (the plant's start, the readers matched)
//   Step       one exchange step, until the role says it is done; RunRole owns the time between
//              steps: the sleep to a paced role's deadline, and while a role waits, the stop
//              request, its peers' vanishing and its patience
//   Finish     the last words: flushes, the end of the run, the records
//   AfterEnd   once the outcome is final (exit 0): what changes nothing of it
//   Shutdown   every endpoint deleted, on every path, before the bus goes
// RunRole drives a role through them in one place for all four roles: it logs a failure once,
// as "failed: WHAT", lets the role say so to its peers (OnFailure: status failed, an abort),
// and gives the exit code. runtime/process.h adds what only a process has: the stop signals and
// the Fast DDS bus.

#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "runtime/bus.h"
#include "runtime/node_common.h"
#include "runtime/process_context.h"

namespace roadrig::runtime {

/// How long one Step may block for what its role waits on (a sample, the plant's progress):
/// between two such waits RunRole checks the stop request, the peers and the role's patience.
inline constexpr std::chrono::milliseconds kWaitSlice{100};

/// What RunRole gives each Step (as ros2_control's update(time, period)).
struct StepTime {
  /// The process's clock as the step begins (after a paced role's sleep to its deadline).
  TimePoint now;
  /// How long the step may block for what it waits on (kWaitSlice).
  std::chrono::nanoseconds period{kWaitSlice};
  /// A paced role (Role::Deadline): how long after its deadline the step begins (>= 0), and
  /// whether the deadline had passed before RunRole could sleep to it (the last step overran).
  std::chrono::nanoseconds late{0};
  bool missed = false;
};

/// One role of a run, driven by RunRole.
class Role {
 public:
  enum class StepResult {
    kProgress,  ///< the role moved on (its patience counts from now)
    kWaiting,   ///< what it waits for did not come within the period; RunRole checks, then steps
    kDone,
    kFailed,
  };
  virtual ~Role() = default;
  /// Makes every endpoint on `bus`, in `process`; throws runtime::Error.
  virtual void Configure(Bus* bus, ProcessContext* process) = 0;
  /// Ready and the start-up barrier; false with `error`.
  virtual bool Activate(std::string* error) = 0;
  /// One exchange step, or one wait of at most `time.period` for what the next one needs;
  /// kFailed with `error`.
  virtual StepResult Step(const StepTime& time, std::string* error) = 0;
  /// A role paced on absolute deadlines (the plant in real time): the deadline before which its
  /// next Step may not begin. RunRole sleeps to it.
  virtual std::optional<TimePoint> Deadline() const { return std::nullopt; }
  /// After a Step that waited: whether the peers it waits on are still there; false with `error`
  /// naming the one that vanished.
  virtual bool PeersThere(std::string* error) = 0;
  /// What the role waits for ("state for step 12"), for the error of its patience's end: "no
  /// state for step 12 within 5.000000 s".
  virtual std::string Awaited() const = 0;
  /// How long the role waits without progress (NodeOptions::peer_timeout_s).
  virtual double patience_s() const = 0;
  /// A failure RunRole found (a stop, the patience's end) as the role tells it: by default
  /// `what`; the monitor adds where its trace is.
  virtual std::string Failure(const std::string& what) { return what; }
  /// After the last step; false with `error`.
  virtual bool Finish(std::string* error) = 0;
  /// After a Finish that succeeded, the outcome final (exit 0, `on_teardown` of RunRole called):
  /// what the role still does before Shutdown that cannot change it (the plant lets its peers
  /// hear the end).
  virtual void AfterEnd() {}
  /// After a phase failed (and was logged): tell the peers (status failed; the plant aborts).
  virtual void OnFailure(const std::string& error) = 0;
  /// Deletes every endpoint Configure made (the bus may go after this).
  virtual void Shutdown() = 0;
  /// The failure was a refusal of this process's run id (node::Control::refused): exit 2.
  virtual bool Refused() const { return false; }
  /// Activate failed because a secured peer was discovered but never heard
  /// (node::Control::rejoin): a new participant may fix it (RunRejoiningRole).
  virtual bool Rejoin() const { return false; }
};

/// How a wait outside the steps ended (WaitWithin).
enum class Waited { kDone, kStopped, kTimedOut };

/// The wait of the phases outside the steps (Activate, Finish): `attempt(slice)` blocks at most
/// `slice` (kWaitSlice) for what the caller waits on and says whether it is there; repeated until
/// it is, the process is asked to stop, or `timeout` has passed on its clock.
Waited WaitWithin(ProcessContext& process, std::chrono::nanoseconds timeout,
                  const std::function<bool(std::chrono::nanoseconds slice)>& attempt);

/// Configure, Activate, Step until done, Finish, AfterEnd, and Shutdown on every path. Between
/// the steps: a paced role's sleep to its deadline, the stop request between every two, and after
/// a step that waited, the role's peers and its patience. Exit codes:
/// 0 done, 1 failed, 2 refused (Role::Refused: another run holds the run id). `on_teardown`, when
/// given, is called with that code once the outcome is final: before AfterEnd, or before Shutdown
/// on a failure.
int RunRole(Role* role, Joined* joined, const std::function<void(int)>& on_teardown = {});

/// A new role for each time RunRejoiningRole joins, and a new bus (a new participant).
/// `may_rejoin`: whether the role may ask to join again (node::NodeOptions::may_rejoin).
using RoleMaker = std::function<std::unique_ptr<Role>(bool may_rejoin)>;
using BusJoiner = std::function<std::unique_ptr<Joined>()>;

/// The RoleMaker of a role of type R made as R(options, args...), with the options'
/// NodeOptions::may_rejoin set on each call. `options` and `args` must outlive the maker; R keeps
/// a copy of its NodeOptions, never a reference: the NodeOptions passed to R lives only for the
/// call.
template <class R, class... Args>
RoleMaker MakerOf(const node::NodeOptions& options, const Args&... args) {
  return [&options, &args...](bool may_rejoin) -> std::unique_ptr<Role> {
    node::NodeOptions o = options;
    o.may_rejoin = may_rejoin;
    return std::make_unique<R>(o, args...);
  };
}

/// How many times a process joins again, at most, before its start (RunRejoiningRole).
inline constexpr int kMaxRejoins = 2;

/// RunRole, and when Activate fails with Role::Rejoin (with DDS Security: its plant discovered,
/// never heard; Fast DDS 2.9's handshake between the two stalled), joins again: the role's
/// Shutdown, the bus deleted (its participant leaves), a new bus from `join` and a new role from
/// `make_role`, up to kMaxRejoins times, each logged. A rejoin tells no peer of a failure: none
/// has heard this process's participant. Exit codes as RunRole's.
int RunRejoiningRole(const RoleMaker& make_role, const BusJoiner& join,
                     const std::function<void(int)>& on_teardown = {});

/// Once the run is over, the teardown (endpoints, participant, exit) has this long
/// (ArmTeardownWatchdog): a process whose teardown hangs (a Fast DDS teardown can) says so and
/// exits then with the run's exit code, so that no launch, test or operator waits on a process
/// whose run has ended. runtime/process.h runs a role as such a process.
inline constexpr std::chrono::seconds kTeardownBound{3};

/// From the end of a process's work on: if it has not exited kTeardownBound later (a Fast DDS
/// teardown that hangs), it says so on stderr and exits with `code`. Marks the run over with
/// `code` (RunOverCode).
void ArmTeardownWatchdog(int code);

/// The exit code of this process's run once its outcome is final (ArmTeardownWatchdog), -1 before.
int RunOverCode();

}  // namespace roadrig::runtime
