#pragma once
// The road process (`roadrig road`): publishes u and ud of the four wheels for every exchange
// step k = 0..N, running ahead of the plant as far as the reliable history lets it.

#include <functional>
#include <string>

#include "road/core/pit.h"
#include "runtime/producer.h"

namespace roadrig::road_node {

/// Runs the road process with `profile` (the road at time t). Exit codes: 0 done, 1 failed.
int RunRoadNode(const node::NodeOptions& options, const node::ExchangeGrid& grid,
                const std::string& parameter_hash,
                const std::function<road::WheelRoad(double t_s)>& profile);

}  // namespace roadrig::road_node
