#include "road/node/adapters.h"

namespace roadrig::road_node {

msg::RoadSample ToRoadSample(const road::WheelRoad& road, const msg::CommonHeader& header) {
  msg::RoadSample s;
  s.header(header);
  s.u_m(road.u_m);
  s.ud_m_per_s(road.ud_m_per_s);
  return s;
}

}  // namespace roadrig::road_node
