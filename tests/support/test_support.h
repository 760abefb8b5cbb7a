#pragma once
// Shared helpers of the plant tests: the paper's parameter file, models, printed-value
// tolerances.

#include <gtest/gtest.h>

#include <cmath>
#include <ostream>
#include <string>

#include "plant/config/vehicle_params.h"
#include "plant/core/model.h"
#include "plant/integrator/integrator.h"

namespace roadrig::plant {

/// A StepStatus in a failed expectation, by its name.
inline void PrintTo(StepStatus status, std::ostream* os) {
  switch (status) {
    case StepStatus::kOk:
      *os << "kOk";
      return;
    case StepStatus::kNotReset:
      *os << "kNotReset";
      return;
    case StepStatus::kPastEnd:
      *os << "kPastEnd";
      return;
    case StepStatus::kNotAtEnd:
      *os << "kNotAtEnd";
      return;
    case StepStatus::kIntegratorFailed:
      *os << "kIntegratorFailed";
      return;
  }
  *os << static_cast<int>(status);
}

}  // namespace roadrig::plant

namespace roadrig::testing {

inline std::string SourcePath(const std::string& relative) {
  return std::string(ROADRIG_SOURCE_DIR) + "/" + relative;
}

/// Table P as shipped in scenarios/vehicles/paper_table1.yaml.
inline plant::VehicleParams PaperParams() {
  return plant::LoadVehicleParams(SourcePath("scenarios/vehicles/paper_table1.yaml"));
}

inline plant::Model MakeModel(const plant::VehicleParams& p, double speed_mps) {
  plant::ModelError error;
  auto model = plant::Model::Create(p, speed_mps, &error);
  if (!model) ADD_FAILURE() << "Model::Create: " << error.key << ": " << error.reason;
  return *model;
}

/// A value as docs/model.md prints it: the number and half a unit of its last printed digit, which
/// is the least tolerance a comparison with the printed value can have.
struct Printed {
  double value;
  double rounding;
};

/// Parses "1.06043", "-2.5", "8.789878915e-02" into the value and its print rounding.
inline Printed ParsePrinted(const std::string& text) {
  const double value = std::stod(text);
  const auto e = text.find_first_of("eE");
  const std::string mantissa = text.substr(0, e);
  const auto dot = mantissa.find('.');
  const int decimals = dot == std::string::npos ? 0 : static_cast<int>(mantissa.size() - dot - 1);
  const int exponent = e == std::string::npos ? 0 : std::stoi(text.substr(e + 1));
  return {value, 0.5 * std::pow(10.0, exponent - decimals)};
}

constexpr double kDegPerRad = 180.0 / 3.14159265358979323846;
constexpr double kRadPerDeg = 3.14159265358979323846 / 180.0;

}  // namespace roadrig::testing
