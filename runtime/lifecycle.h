#pragma once
// The lifecycle every role's process goes through (docs/architecture.md; ros2_control's managed
// nodes):
//   Configure  every endpoint made (an exception names what failed), nothing announced yet
//   Activate   ready, the start-up barrier of the role (the plant's start, the readers matched)
//   Step       one exchange step, until the role says it is done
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
#include <string>

#include "runtime/bus.h"
#include "runtime/node_common.h"

namespace roadrig::runtime {

/// One role of a run, driven by RunRole.
class Role {
 public:
  enum class StepResult { kContinue, kDone, kFailed };
  virtual ~Role() = default;
  /// Makes every endpoint on `bus`; throws runtime::Error.
  virtual void Configure(Bus* bus) = 0;
  /// Ready and the start-up barrier; false with `error`.
  virtual bool Activate(std::string* error) = 0;
  /// One exchange step; kFailed with `error`.
  virtual StepResult Step(std::string* error) = 0;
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

/// Configure, Activate, Step until done, Finish, AfterEnd, and Shutdown on every path. Exit codes:
/// 0 done, 1 failed, 2 refused (Role::Refused: another run holds the run id). `on_teardown`, when
/// given, is called with that code once the outcome is final: before AfterEnd, or before Shutdown
/// on a failure.
int RunRole(Role* role, Bus* bus, const std::function<void(int)>& on_teardown = {});

/// A new role for each time RunRejoiningRole joins, and a new bus (a new participant).
/// `may_rejoin`: whether the role may ask to join again (node::NodeOptions::may_rejoin).
using RoleMaker = std::function<std::unique_ptr<Role>(bool may_rejoin)>;
using BusJoiner = std::function<std::unique_ptr<Bus>()>;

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
