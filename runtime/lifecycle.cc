#include "runtime/lifecycle.h"

#include "runtime/log.h"

namespace roadrig::runtime {

namespace {
int Failed(Role* role, const std::string& what, bool tell_peers) {
  log::Error("failed: {}", what);
  if (tell_peers) role->OnFailure(what);
  return 1;
}
}  // namespace

int RunRole(Role* role, Bus* bus) {
  // Shutdown on every way out, a simulated kill's unwinding included.
  struct Shutdown {
    Role* role;
    ~Shutdown() { role->Shutdown(); }
  } shutdown{role};
  try {
    role->Configure(bus);
  } catch (const Error& e) {
    return Failed(role, e.what(), false);
  }
  std::string error;
  if (!role->Activate(&error)) return Failed(role, error, true);
  for (;;) {
    const Role::StepResult r = role->Step(&error);
    if (r == Role::StepResult::kFailed) return Failed(role, error, true);
    if (r == Role::StepResult::kDone) break;
  }
  if (!role->Finish(&error)) return Failed(role, error, true);
  return 0;
}

int RunRoleProcess(Role* role, const node::NodeOptions& options,
                   const std::string& participant_name) {
  node::InstallStopHandlers();
  std::unique_ptr<Bus> bus;
  try {
    bus = node::JoinBus(options, participant_name);
  } catch (const Error& e) {
    log::Error("failed: {}", e.what());
    return 1;
  }
  return RunRole(role, bus.get());
}

}  // namespace roadrig::runtime
