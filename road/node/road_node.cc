#include "road/node/road_node.h"

#include "road/node/road_role.h"
#include "runtime/lifecycle.h"

namespace roadrig::road_node {

int RunRoad(runtime::Joined* bus, const node::NodeOptions& options, const node::ExchangeGrid& grid,
            const std::string& parameter_hash, const RoadProfile& profile) {
  RoadRole role(options, grid, parameter_hash, profile);
  return runtime::RunRole(&role, bus);
}

int RunRoad(const runtime::BusJoiner& join, const node::NodeOptions& options,
            const node::ExchangeGrid& grid, const std::string& parameter_hash,
            const RoadProfile& profile) {
  return runtime::RunRejoiningRole(
      runtime::MakerOf<RoadRole>(options, grid, parameter_hash, profile), join);
}

runtime::RoleMaker RoadRoleMaker(const node::NodeOptions& options, const node::ExchangeGrid& grid,
                                 const std::string& parameter_hash, const RoadProfile& profile,
                                 const RoadIdentity& identity) {
  return runtime::MakerOf<RoadRole>(options, grid, parameter_hash, profile, identity);
}

}  // namespace roadrig::road_node
