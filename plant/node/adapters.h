#pragma once
// The plant process's adapters between the topic types (idl/) and the plant core.

#include <string>

#include "idl/roadrig.h"
#include "plant/config/run_settings.h"
#include "plant/core/metrics.h"
#include "plant/integrator/input_source.h"
#include "plant/integrator/integrator.h"

namespace roadrig::plant_node {

/// The state topic of an observed sample: the state, the inputs it used and the outputs of
/// docs/model.md Appendix B, copied bit for bit.
msg::VehicleState ToVehicleState(const plant::StepSample& sample, const msg::CommonHeader& header);

/// The end-of-run metrics topic.
msg::RunMetrics ToRunMetrics(const plant::Metrics& metrics, const msg::CommonHeader& header);

/// The metrics of the end-of-run topic (the inverse of ToRunMetrics), for the monitor's summary.
plant::Metrics FromRunMetrics(const msg::RunMetrics& metrics);

/// Why a sample is refused: `kind` a msg::kBad* value (-1 when it is fine), the field, its index
/// (-1: none), the value and the limit it broke (kBadRange). Plain data: the real-time loop
/// checks samples without making text; RefusalText makes it where the line is written.
struct Refusal {
  int kind = -1;
  const char* field = "";
  int index = -1;
  double value = 0.0;
  double limit = 0.0;
};

/// What a refusal says, as "u_m[2] = nan is not a finite number" or "delta_rad = 1.2 beyond the
/// limit 0.785" (empty when `r.kind` is -1).
std::string RefusalText(const Refusal& r);

/// The checks of a sample's values (not a number, infinite, outside the declared ranges
/// `policy.max_abs_delta_rad` and `policy.max_abs_road_m`); the run id and the step are the
/// plant's to check.
Refusal CheckValues(const msg::RoadSample& road, const config::InputPolicy& policy);
Refusal CheckValues(const msg::DriverCommand& driver, const config::InputPolicy& policy);

/// The exchange sample of step k from the road and driver topics of step k (docs/model.md 10).
plant::InputSample ToInputSample(const msg::RoadSample& road, const msg::DriverCommand& driver);

}  // namespace roadrig::plant_node
