#pragma once
// The driver as a process (`roadrig driver`): the driver role on the Fast DDS bus.

#include "driver/node/driver_node.h"

namespace roadrig::driver_node {

/// The driver process: joins the Fast DDS bus of `options` and runs the driver role on it; a
/// driver that answers states in real time takes the plant's scheduling first.
int RunDriverNode(const node::NodeOptions& options, const DriverRun& run);

}  // namespace roadrig::driver_node
