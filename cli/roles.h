#pragma once
// The four roles as a scenario configures them: what `roadrig plant|road|driver|monitor` and
// `roadrig launch` hand to each role's node, and what the in-memory runs of the tests hand to
// the same nodes. One place, so that a test runs exactly the roles a process runs.

#include <memory>
#include <string>
#include <vector>

#include "driver/node/driver_node.h"
#include "monitor/node/monitor_node.h"
#include "plant/node/plant_node.h"
#include "road/node/road_node.h"
#include "scenario/scenario.h"

namespace roadrig::cli {

/// A scenario loaded for a distributed run: its hash and exchange grid.
struct RoleScenario {
  scenario::Scenario scenario;
  std::string hash;
  node::ExchangeGrid grid;
};

/// Loads `path` with `overrides` for a distributed run; sets options->monitor_required from it.
/// Throws config::ConfigError (a scenario a distributed run cannot exchange).
RoleScenario LoadRoleScenario(const std::string& path, const std::vector<std::string>& overrides,
                              node::NodeOptions* options);

/// The plant role's run; owns the model it points to.
struct PlantSetup {
  std::unique_ptr<plant::Model> model;
  plant_node::PlantRun run;
};
PlantSetup PlantSetupOf(const RoleScenario& s);

/// The road role's profile (the scenario's road at time t).
road_node::RoadProfile RoadProfileOf(const RoleScenario& s);

/// The scripted driver role's run: the scenario's steering profile, or its closed-loop driver.
driver_node::DriverRun DriverRunOf(const RoleScenario& s, const driver_node::DriverSetup& setup);

/// The monitor role's run into `out_dir` (created), writing summary.json as `roadrig run` does.
monitor_node::MonitorRun MonitorRunOf(const RoleScenario& s, const std::string& out_dir);

}  // namespace roadrig::cli
