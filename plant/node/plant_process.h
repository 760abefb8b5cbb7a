#pragma once
// The plant as a process (`roadrig plant`): the plant role on the Fast DDS bus.

#include "plant/node/plant_node.h"

namespace roadrig::plant_node {

/// Runs the plant process. Lockstep (the default): every step waits for its samples; real time
/// (NodeOptions::realtime): every step runs at its absolute deadline with what has arrived, the
/// input policy covering the rest. Exit codes: 0 done, 1 failed (a peer vanished in lockstep, the
/// input policy stopped the run, a step waited beyond the peer timeout, the integrator failed).
int RunPlantNode(const node::NodeOptions& options, const PlantRun& run);

}  // namespace roadrig::plant_node
