#pragma once
// The paper's runs of docs/model.md 12.1 as built-in cases, until scenario files replace them.

#include <optional>
#include <string>
#include <vector>

#include "scenario/profile_inputs.h"

namespace roadrig::scenario {

/// One run: speed, duration and analytic inputs (docs/model.md 12.1).
struct CaseDefinition {
  std::string name;
  double speed_mps = 0.0;
  double duration_s = 0.0;
  Steering steering;
  Road road;
};

/// The cases of docs/model.md 12.1 by id: step, lc, dlc, pit, none. `wheelbase_m` (lf + lr of the
/// vehicle) places the rear wheels of the pit. nullopt for an unknown name.
std::optional<CaseDefinition> PaperCase(const std::string& name, double wheelbase_m);

/// The ids PaperCase knows.
std::vector<std::string> PaperCaseNames();

}  // namespace roadrig::scenario
