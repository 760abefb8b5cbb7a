#pragma once
// The plant process (`roadrig plant`): owns the clock, advances step k only with the road and
// driver samples the exchange contract needs for it (MODEL.md 10), publishes the state of every
// exchange step and, at the end, the section-9 metrics.

#include <string>

#include "idl/node_common.h"
#include "plant/core/model.h"
#include "plant/integrator/simulate.h"

namespace roadrig::plant_node {

/// What the plant process needs of a scenario: the model and the integration, nothing of the
/// inputs (they come from the topics alone).
struct PlantRun {
  const plant::Model* model = nullptr;
  double duration_s = 0.0;
  double exchange_step_s = 0.0;
  plant::SimulationOptions integration;  ///< integrator, step, output interval
  std::string parameter_hash;
  bool wait_for_monitor = true;
};

/// Runs the plant process. Exit codes: 0 done, 1 failed (a peer vanished, a sample was bad or
/// late beyond the peer timeout, the integrator failed).
int RunPlantNode(const node::NodeOptions& options, const PlantRun& run);

}  // namespace roadrig::plant_node
