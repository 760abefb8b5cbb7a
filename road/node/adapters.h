#pragma once
// The road process's adapter: a road sample of the core into the road topic.

#include "idl/roadrig.h"
#include "road/core/pit.h"

namespace roadrig::road_node {

/// The road topic of one exchange step.
msg::RoadSample ToRoadSample(const road::WheelRoad& road, const msg::CommonHeader& header);

}  // namespace roadrig::road_node
