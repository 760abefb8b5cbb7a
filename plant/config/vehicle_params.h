#pragma once
// Loading and validation of vehicle parameter files (docs/model.md 3.1, Table P), kept outside
// plant/core so that the core depends on Eigen only.

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "config/config_error.h"
#include "plant/core/params.h"

namespace roadrig::plant {

/// Reads a vehicle parameter file (a flat YAML mapping, units in the key names; see
/// scenarios/vehicles/paper_table1.yaml) and validates it. Throws config::ConfigError naming the
/// file and the key for a missing file, bad YAML, an unknown, missing or non-numeric key, or a
/// value that is not physical.
VehicleParams LoadVehicleParams(const std::string& path);

/// Same, from an already parsed node; `source` names it in errors.
VehicleParams ParseVehicleParams(const YAML::Node& node, const std::string& source);

/// Physical validation (docs/model.md 3.1): positive masses and inertias, a positive definite mass
/// matrix, non-negative stiffness and damping, positive lengths and tracks, mu > 0, and the
/// geometric conditions the model needs. Throws config::ConfigError naming `source` and the key.
void ValidateVehicleParams(const VehicleParams& params, const std::string& source);

/// The keys of a vehicle parameter file, in file order (for documentation and overrides).
std::vector<std::string> VehicleParamKeys();

}  // namespace roadrig::plant
