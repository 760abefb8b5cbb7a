#include "driver/node/adapters.h"

namespace roadrig::driver_node {

msg::DriverCommand ToDriverCommand(double delta_rad, double steering_ratio,
                                   const msg::CommonHeader& header) {
  msg::DriverCommand c;
  c.header(header);
  c.delta_rad(delta_rad);
  c.steering_wheel_angle_rad(steering_ratio * delta_rad);
  c.reserved({0.0, 0.0, 0.0, 0.0});
  return c;
}

}  // namespace roadrig::driver_node
