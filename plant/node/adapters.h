#pragma once
// The plant process's adapters between the topic types (idl/) and the plant core.

#include <string>

#include "idl/roadrig.h"
#include "plant/core/metrics.h"
#include "plant/integrator/input_source.h"
#include "plant/integrator/integrator.h"

namespace roadrig::plant_node {

/// The state topic of an observed sample: the state, the inputs it used and the outputs of
/// MODEL.md Appendix B, copied bit for bit.
msg::VehicleState ToVehicleState(const plant::StepSample& sample, const msg::CommonHeader& header);

/// The end-of-run metrics topic.
msg::RunMetrics ToRunMetrics(const plant::Metrics& metrics, const msg::CommonHeader& header);

/// The metrics of the end-of-run topic (the inverse of ToRunMetrics), for the monitor's summary.
plant::Metrics FromRunMetrics(const msg::RunMetrics& metrics);

/// The first field of a sample that is not a finite number, as "u_m[2] = nan"; empty when every
/// field is finite. A sample with one is never integrated.
std::string NonFiniteField(const msg::RoadSample& road);
std::string NonFiniteField(const msg::DriverCommand& driver);

/// The exchange sample of step k from the road and driver topics of step k (MODEL.md 10).
plant::InputSample ToInputSample(const msg::RoadSample& road, const msg::DriverCommand& driver);

}  // namespace roadrig::plant_node
