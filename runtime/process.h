#pragma once
// A role as an operating-system process over Fast DDS: the only part of the runtime that joins
// a DDS domain. Everything else of the runtime (the bus interface, the clock, the lifecycle, the
// control channel, status) is in roadrig_runtime and compiles and links without Fast DDS, so
// that the roles run in one process over the in-memory bus with no DDS library linked
// (docs/architecture.md, "Libraries").

#include <memory>
#include <string>

#include "runtime/bus.h"
#include "runtime/lifecycle.h"
#include "runtime/node_common.h"
#include "runtime/process_context.h"

namespace roadrig::runtime {

/// The Fast DDS bus of the run in `options`, joined as `participant_name`; throws Error naming
/// what failed.
std::unique_ptr<Joined> JoinBus(const node::NodeOptions& options,
                                const std::string& participant_name);

/// A role as a process: the stop handlers of SIGINT/SIGTERM, the Fast DDS bus of `options`
/// (joined as `participant_name`), then RunRejoiningRole with the teardown watchdog
/// (ArmTeardownWatchdog, kTeardownBound). Exit codes as RunRole's.
int RunRoleProcess(const RoleMaker& make_role, const node::NodeOptions& options,
                   const std::string& participant_name);

}  // namespace roadrig::runtime
