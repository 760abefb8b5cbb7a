#pragma once
// Analytic plant inputs from the road and driver profile libraries (docs/model.md 8): the adapter
// that lets an integrator evaluate the profiles at its own stage times (agreement class A).

#include <memory>
#include <variant>

#include "driver/core/steering.h"
#include "plant/integrator/input_source.h"
#include "road/core/pit.h"
#include "road/core/profile_road.h"
#include "road/core/random_road.h"

namespace roadrig::scenario {

/// No steering input: delta = 0.
struct NoSteer {};
using Steering = std::variant<NoSteer, driver::StepSteer, driver::SineSteer,
                              driver::DoubleSineSteer, driver::TraceSteer>;

/// Smooth road: u = ud = 0 (docs/model.md 8.1).
struct SmoothRoad {};
/// Roads; the random and measured ones hold precomputed tables and are shared, not copied.
using Road = std::variant<SmoothRoad, road::PitRoad, std::shared_ptr<const road::RandomRoad>,
                          std::shared_ptr<const road::ProfileRoad>>;

/// Steering angle of a profile at t.
double SteeringAngle(const Steering& steering, double t_s);
/// Road under the four wheels at t.
road::WheelRoad RoadAt(const Road& road, double t_s);

/// InputSource evaluating the analytic profiles; breakpoints are those of both profiles.
class ProfileInputs final : public plant::InputSource {
 public:
  ProfileInputs(Steering steering, Road road);
  void Evaluate(double t, plant::Inputs* out) const override;
  double NextBreakpoint(double t) const override;

 private:
  Steering steering_;
  Road road_;
};

}  // namespace roadrig::scenario
