#include "scenario/profile_inputs.h"

#include <algorithm>
#include <limits>
#include <utility>

namespace roadrig::scenario {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

template <class... Ts>
struct Overloaded : Ts... {
  using Ts::operator()...;
};
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;
}  // namespace

double SteeringAngle(const Steering& steering, double t) {
  return std::visit(
      Overloaded{
          [](const NoSteer&) { return 0.0; },
          [t](const driver::StepSteer& p) { return driver::StepSteerAngle(p, t); },
          [t](const driver::SineSteer& p) { return driver::SineSteerAngle(p, t); },
          [t](const driver::DoubleSineSteer& p) { return driver::DoubleSineSteerAngle(p, t); },
          [t](const driver::TraceSteer& p) { return driver::TraceSteerAngle(p, t); }},
      steering);
}

road::WheelRoad RoadAt(const Road& road, double t) {
  return std::visit(
      Overloaded{[](const SmoothRoad&) { return road::WheelRoad{}; },
                 [t](const road::PitRoad& p) { return road::EvaluatePitRoad(p, t); },
                 [t](const std::shared_ptr<const road::RandomRoad>& p) { return p->At(t); },
                 [t](const std::shared_ptr<const road::ProfileRoad>& p) { return p->At(t); }},
      road);
}

ProfileInputs::ProfileInputs(Steering steering, Road road)
    : steering_(std::move(steering)), road_(std::move(road)) {}

void ProfileInputs::Evaluate(double t, plant::Inputs* out) const {
  out->delta_rad = SteeringAngle(steering_, t);
  const road::WheelRoad r = RoadAt(road_, t);
  out->u_m = r.u_m;
  out->ud_m_per_s = r.ud_m_per_s;
}

double ProfileInputs::NextBreakpoint(double t) const {
  const double steer =
      std::visit(Overloaded{[](const NoSteer&) { return kInf; },
                            [t](const auto& p) { return driver::NextBreakpoint(p, t); }},
                 steering_);
  const double road =
      std::visit(Overloaded{[](const SmoothRoad&) { return kInf; },
                            [t](const road::PitRoad& p) { return road::NextPitBreakpoint(p, t); },
                            // Smooth (random) or C1 (Hermite) in time: no jump of ud to stop at.
                            [](const std::shared_ptr<const road::RandomRoad>&) { return kInf; },
                            [](const std::shared_ptr<const road::ProfileRoad>&) { return kInf; }},
                 road_);
  return std::min(steer, road);
}

}  // namespace roadrig::scenario
