#pragma once
// The road as a process (`roadrig road`): the road role on the Fast DDS bus.

#include <string>

#include "road/node/road_node.h"

namespace roadrig::road_node {

/// The road process: joins the Fast DDS bus of `options` and runs the road role on it.
int RunRoadNode(const node::NodeOptions& options, const node::ExchangeGrid& grid,
                const std::string& parameter_hash, const RoadProfile& profile,
                const RoadIdentity& identity = {});

}  // namespace roadrig::road_node
