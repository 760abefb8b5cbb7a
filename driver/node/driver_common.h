#pragma once
// What the two driver roles (open_loop_driver.h, answering_driver.h) share: the endpoints a
// driver makes, as it makes them, and the command it sends for one exchange step.

#include <cstdint>
#include <memory>
#include <string>

#include "driver/node/driver_node.h"
#include "runtime/bus.h"
#include "runtime/control.h"
#include "runtime/lifecycle.h"
#include "runtime/node_common.h"
#include "runtime/status.h"

namespace roadrig::driver_node {

/// The control topic of a driver of `run`, with the run-id rules of `options` (Control::Apply).
/// `reads`: msg::kReadsState (a driver that answers the states) or msg::kReadsProgress (one that
/// runs ahead). Announces nothing. Throws runtime::Error.
std::unique_ptr<node::Control> MakeDriverControl(runtime::Bus* bus,
                                                 runtime::ProcessContext* process,
                                                 const node::NodeOptions& options,
                                                 const DriverRun& run, std::uint32_t reads);

/// A writer of the driver topic with the run's ownership strength (DriverSetup::strength). The
/// topic's ownership is exclusive: from the moment it exists, the strongest alive writer steers.
/// Throws runtime::Error.
std::unique_ptr<runtime::Writer<msg::DriverCommand>> MakeCommandWriter(runtime::Bus* bus,
                                                                       const DriverRun& run);

/// The status of a driver process (publishes nothing yet). Throws runtime::Error.
std::unique_ptr<node::StatusReporter> MakeDriverStatus(runtime::Bus* bus,
                                                       runtime::ProcessContext* process,
                                                       const DriverRun& run);

/// The command of exchange step `k`: the road-wheel angle `delta_rad` (and i_s * delta for
/// reporting), with the run's header and this process's ownership strength.
msg::DriverCommand CommandOf(const node::NodeOptions& options, const DriverRun& run,
                             std::uint64_t k, double delta_rad);

/// A step that failed with `what`: kFailed, and `what` in `error`.
runtime::Role::StepResult Failed(const std::string& what, std::string* error);

}  // namespace roadrig::driver_node
