#pragma once
// The monitor process's adapters: the state topic into a trace row and an inputs row.

#include "idl/roadrig.h"
#include "monitor/core/inputs_format.h"
#include "monitor/core/trace_format.h"

namespace roadrig::monitor_node {

/// The trace row (docs/model.md Appendix B) of a state sample; `t_s` is the simulation time of its
/// step as the plant computes it. Bit for bit the row `roadrig run` writes for the same sample.
monitor::TraceValues ToTraceValues(const msg::VehicleState& state, double t_s);

/// The inputs.csv row of one exchange step: the sample the plant integrated, from its state
/// (a held or refused step shows what was used, not what was published).
monitor::InputsRow ToInputsRow(const msg::VehicleState& state, double t_s);

}  // namespace roadrig::monitor_node
