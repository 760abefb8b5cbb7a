#pragma once
// The driver process's adapter: a steering command into the driver topic.

#include "idl/roadrig.h"

namespace roadrig::driver_node {

/// The driver topic of one exchange step: the road-wheel angle, the steering-wheel angle for
/// reporting (steering ratio times delta), the reserved fields zero.
msg::DriverCommand ToDriverCommand(double delta_rad, double steering_ratio,
                                   const msg::CommonHeader& header);

}  // namespace roadrig::driver_node
