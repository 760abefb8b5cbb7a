#include "road/node/road_process.h"

#include "runtime/process.h"

namespace roadrig::road_node {

int RunRoadNode(const node::NodeOptions& options, const node::ExchangeGrid& grid,
                const std::string& parameter_hash, const RoadProfile& profile,
                const RoadIdentity& identity) {
  return runtime::RunRoleProcess(RoadRoleMaker(options, grid, parameter_hash, profile, identity),
                                 options, "roadrig road");
}

}  // namespace roadrig::road_node
