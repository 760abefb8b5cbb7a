#include "scenario/cases.h"

#include <numbers>

namespace roadrig::scenario {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kKph = 1.0 / 3.6;
}  // namespace

// The numbers below are docs/model.md 12.1, quoted as data of the built-in cases.
std::optional<CaseDefinition> PaperCase(const std::string& name, double wheelbase_m) {
  const driver::SineSteer lane_change{2.0 * kDeg, 0.5, 2.0};
  if (name == "step") {
    return CaseDefinition{name, 108.0 * kKph, 6.0, driver::StepSteer{1.0 * kDeg, 0.5, 0.15},
                          SmoothRoad{}};
  }
  if (name == "lc") return CaseDefinition{name, 90.0 * kKph, 8.0, lane_change, SmoothRoad{}};
  if (name == "dlc") {
    return CaseDefinition{name, 90.0 * kKph, 10.0, driver::DoubleSineSteer{lane_change, 1.0},
                          SmoothRoad{}};
  }
  if (name == "pit") {
    const double speed = 54.0 * kKph;
    road::PitRoad pit{{0.05, 1.5, 4.5}, road::PitSide::kRight, 0.50037, speed, wheelbase_m};
    return CaseDefinition{name, speed, 5.0, NoSteer{}, pit};
  }
  if (name == "none") return CaseDefinition{name, 30.0, 10.0, NoSteer{}, SmoothRoad{}};
  return std::nullopt;
}

std::vector<std::string> PaperCaseNames() { return {"step", "lc", "dlc", "pit", "none"}; }

}  // namespace roadrig::scenario
