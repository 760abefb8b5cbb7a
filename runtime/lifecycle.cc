#include "runtime/lifecycle.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <thread>

#include "runtime/log.h"

namespace roadrig::runtime {

namespace {
int Failed(Role* role, const std::string& what, bool tell_peers) {
  log::Error("failed: {}", what);
  if (tell_peers) role->OnFailure(what);
  return role->Refused() ? 2 : 1;
}

}  // namespace

namespace {
std::atomic<int> g_run_over{-1};
}  // namespace

int RunOverCode() { return g_run_over.load(); }

// From the end of a run on, the process has kTeardownBound to go (endpoints, participant, the
// log's flush, exit): past it, it says so on stderr and exits with the run's exit code (the
// run's files are complete or not whatever the teardown does). Detached: a normal exit ends it.
// It writes with write(2), not through the log, which may already be gone at exit.
void ArmTeardownWatchdog(int code) {
  g_run_over.store(code);
  std::thread([code] {
    std::this_thread::sleep_for(kTeardownBound);
    static constexpr char kText[] =
        "roadrig: warning: the process did not shut down within 3 s of the end of its run "
        "(Fast DDS teardown); exiting with the run's exit code\n";
    static_assert(kTeardownBound == std::chrono::seconds(3), "the text names the bound");
    [[maybe_unused]] const ssize_t n = ::write(2, kText, sizeof kText - 1);
    std::_Exit(code);
  }).detach();
}

namespace {

// Steps `role` until it is done: false with `error` when a step failed or RunRole found a failure
// between two steps (a stop, a vanished peer, the patience's end).
bool RunSteps(Role* role, ProcessContext* process, std::string* error) {
  Clock& clock = process->clock();
  TimePoint progress = clock.Now();  // the role's patience counts from here
  const auto stopped = [&] {
    if (!process->stop_requested()) return false;
    *error = role->Failure("stopped");
    return true;
  };
  for (;;) {
    StepTime time;
    if (const std::optional<TimePoint> deadline = role->Deadline()) {
      time.missed = clock.Now() > *deadline;
      if (!time.missed) clock.SleepUntil(*deadline);
      time.now = clock.Now();
      time.late = time.now - *deadline;
    } else {
      time.now = clock.Now();
    }
    const Role::StepResult r = role->Step(time, error);
    if (r == Role::StepResult::kDone) return true;  // done before a stop that came after it
    if (r == Role::StepResult::kFailed) return false;
    // Between every two steps, not only while waiting; and before the peers: the peers of a
    // process asked to stop are likely stopping too.
    if (stopped()) return false;
    if (r == Role::StepResult::kProgress) {
      progress = clock.Now();
      continue;
    }
    if (!role->PeersThere(error)) return false;
    const double patience_s = role->patience_s();
    if (clock.Now() - progress > std::chrono::duration<double>(patience_s)) {
      *error =
          role->Failure("no " + role->Awaited() + " within " + std::to_string(patience_s) + " s");
      return false;
    }
  }
}

// RunRole's body. With `rejoin` (RunRejoiningRole may join again): an Activate that fails with
// Role::Rejoin sets *rejoin and returns at once, the failure neither logged nor told, and the
// teardown not armed (the process goes on).
int RunRoleOnce(Role* role, Joined* joined, const std::function<void(int)>& on_teardown,
                bool* rejoin) {
  // Shutdown on every way out, a simulated kill's unwinding included; `code` is the run's.
  struct Shutdown {
    Role* role;
    const std::function<void(int)>& on_teardown;
    int code = 1;
    bool rejoin = false;
    bool final = false;
    void Final() {  // the outcome is `code`, whatever follows
      if (on_teardown && !rejoin && !final) on_teardown(code);
      final = true;
    }
    ~Shutdown() {
      Final();
      role->Shutdown();
    }
  } shutdown{role, on_teardown};
  try {
    role->Configure(joined, joined);
  } catch (const Error& e) {
    return shutdown.code = Failed(role, e.what(), false);
  }
  std::string error;
  if (!role->Activate(&error)) {
    if (rejoin != nullptr && role->Rejoin()) {
      log::Warn("{}", error);
      *rejoin = shutdown.rejoin = true;
      return shutdown.code = 1;
    }
    return shutdown.code = Failed(role, error, true);
  }
  if (!RunSteps(role, joined, &error)) return shutdown.code = Failed(role, error, true);
  if (!role->Finish(&error)) return shutdown.code = Failed(role, error, true);
  shutdown.code = 0;
  shutdown.Final();
  role->AfterEnd();
  return 0;
}

}  // namespace

Waited WaitWithin(ProcessContext& process, std::chrono::nanoseconds timeout,
                  const std::function<bool(std::chrono::nanoseconds slice)>& attempt) {
  const TimePoint deadline = process.clock().Now() + timeout;
  for (;;) {
    if (process.stop_requested()) return Waited::kStopped;
    const TimePoint now = process.clock().Now();
    const std::chrono::nanoseconds left =
        now < deadline ? std::chrono::duration_cast<std::chrono::nanoseconds>(deadline - now)
                       : std::chrono::nanoseconds::zero();
    if (attempt(std::min<std::chrono::nanoseconds>(left, kWaitSlice))) return Waited::kDone;
    if (process.clock().Now() >= deadline) return Waited::kTimedOut;
  }
}

int RunRole(Role* role, Joined* joined, const std::function<void(int)>& on_teardown) {
  return RunRoleOnce(role, joined, on_teardown, nullptr);
}

int RunRejoiningRole(const RoleMaker& make_role, const BusJoiner& join,
                     const std::function<void(int)>& on_teardown) {
  for (int rejoins = 0;; ++rejoins) {
    std::unique_ptr<Joined> bus;
    try {
      bus = join();
    } catch (const Error& e) {
      log::Error("failed: {}", e.what());
      return 1;
    }
    const bool may_rejoin = rejoins < kMaxRejoins;
    const std::unique_ptr<Role> role = make_role(may_rejoin);
    bool rejoin = false;
    const int code =
        RunRoleOnce(role.get(), bus.get(), on_teardown, may_rejoin ? &rejoin : nullptr);
    if (!rejoin) return code;
    log::Info("joining again with a new participant ({} of {})", rejoins + 1, kMaxRejoins);
  }
}

}  // namespace roadrig::runtime
