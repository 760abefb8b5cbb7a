#pragma once
// The driver process (`roadrig driver`): open loop, a steering profile published for every
// exchange step; closed loop, delta_k+1 = g(x_k) from the state topic, and delta_0 = delta_1 =
// g(x_0) at the start (MODEL.md 10).

#include <array>
#include <functional>
#include <string>

#include "idl/producer.h"

namespace roadrig::driver_node {

/// An open-loop profile: the road-wheel angle at t.
using OpenLoop = std::function<double(double t_s)>;
/// A closed-loop law: the road-wheel angle for a plant state (19 entries, MODEL.md 4 order).
using ClosedLoop = std::function<double(const std::array<double, 19>& state)>;

/// Runs the driver process with one of the two laws (the other empty). `initial_state` is x_0 of
/// the scenario. Exit codes: 0 done, 1 failed.
int RunDriverNode(const node::NodeOptions& options, const node::ExchangeGrid& grid,
                  const std::string& parameter_hash, double steering_ratio,
                  const OpenLoop& open_loop, const ClosedLoop& closed_loop,
                  const std::array<double, 19>& initial_state);

}  // namespace roadrig::driver_node
