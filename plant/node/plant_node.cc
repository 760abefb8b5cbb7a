#include "plant/node/plant_node.h"

#include "plant/node/plant_role.h"
#include "runtime/lifecycle.h"

namespace roadrig::plant_node {

int RunPlant(runtime::Joined* bus, const node::NodeOptions& options, const PlantRun& run) {
  PlantRole role(options, run);
  return runtime::RunRole(&role, bus);
}

runtime::RoleMaker PlantRoleMaker(const node::NodeOptions& options, const PlantRun& run) {
  return runtime::MakerOf<PlantRole>(options, run);
}

}  // namespace roadrig::plant_node
