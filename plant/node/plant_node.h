#pragma once
// The plant process (`roadrig plant`): owns the clock, advances step k only with the road and
// driver samples the exchange contract needs for it (docs/model.md 10), publishes the state of
// every exchange step and, at the end, the section-9 metrics.

#include <string>

#include "plant/config/run_settings.h"
#include "plant/core/model.h"
#include "plant/integrator/simulate.h"
#include "plant/node/adapters.h"
#include "plant/node/input_gate.h"
#include "plant/node/realtime.h"
#include "runtime/lifecycle.h"
#include "runtime/node_common.h"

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
  /// For a step whose sample is missing (real time) or refused, and the declared input ranges.
  config::InputPolicy policy;
  config::RealtimeSettings realtime;  ///< used with NodeOptions::realtime
};

/// The plant role on `bus` (the process's Fast DDS bus, or an in-memory one in a test); the
/// process's own settings (scheduling, signal handlers) are RunPlantNode's.
int RunPlant(runtime::Joined* bus, const node::NodeOptions& options, const PlantRun& run);

/// The plant role, made anew for each participant a process joins with
/// (runtime::RunRejoiningRole); the arguments must outlive the maker. A process runs it
/// with plant/node/plant_process.h.
runtime::RoleMaker PlantRoleMaker(const node::NodeOptions& options, const PlantRun& run);

}  // namespace roadrig::plant_node
