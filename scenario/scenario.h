#pragma once
// Scenario files (scenarios/README.md): one run's vehicle, speed, duration, inputs and
// integration, with units in the key names, resolved (file references inlined, defaults filled,
// --set overrides applied) and validated once at load.

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "driver/core/path_follower.h"
#include "plant/config/run_settings.h"
#include "plant/core/model.h"
#include "plant/integrator/simulate.h"
#include "scenario/expect.h"
#include "scenario/profile_inputs.h"

namespace roadrig::scenario {

/// How the plant sees its inputs (docs/model.md 10).
enum class InputMode {
  kSampled,   ///< the exchange contract: samples per exchange step (class C); the default
  kAnalytic,  ///< profiles evaluated at the integrator's stage times (class A with RK4)
};

/// The closed-loop driver of a scenario.
struct ClosedLoopSpec {
  driver::Path path;
  std::string path_name;         ///< "iso3888" or the path file
  double vehicle_width_m = 0.0;  ///< for the ISO 3888-1 lane widths and the lane check
  double preview_s = 0.0;
  double bandwidth_rad_per_s = 0.0;
  double damping = 0.0;
  double max_delta_rad = 0.0;
  std::optional<driver::Track> track;  ///< the gates, for the built-in ISO 3888-1 path
};

/// A resolved, validated scenario.
struct Scenario {
  std::string name;
  std::string file;     ///< where it was read from
  YAML::Node resolved;  ///< the whole scenario as run (vehicle inlined, defaults in)
  plant::VehicleParams vehicle;
  double speed_mps = 0.0;
  double duration_s = 0.0;
  plant::IntegratorKind integrator = plant::IntegratorKind::kRk4;
  double integration_step_s = 0.0;
  double exchange_step_s = 0.0;
  double output_interval_s = 0.0;
  InputMode inputs = InputMode::kSampled;
  std::uint64_t seed = 1;
  /// A distributed run starts only once a monitor is ready (the default), or without one, which
  /// may then join late ("monitor: optional").
  bool monitor_required = true;
  Steering steering;  ///< open-loop steering (NoSteer when closed loop)
  std::optional<ClosedLoopSpec> closed_loop;
  Road road;
  config::InputPolicy input_policy;   ///< scenario key input_policy
  config::RealtimeSettings realtime;  ///< scenario key realtime
  /// Scenario key expect (scenario/expect.h): judged at the end of a run. Not part of `resolved`
  /// (nor so of the parameter hash); summary.json records it as "expect".
  Expectations expect;

  long long steps() const;           ///< integration steps in the run
  long long exchange_steps() const;  ///< exchange steps N = T_end / h_x
};

/// Loads SCENARIO, applies `overrides` ("KEY=VALUE", KEY a dotted path of the resolved scenario,
/// VALUE in YAML), and validates. Throws config::ConfigError naming the file (or the --set) and
/// the key for a missing or broken file, an unknown key, a wrong type, a value out of range, or
/// steps that do not divide each other.
Scenario LoadScenario(const std::string& path, const std::vector<std::string>& overrides = {});

/// The same from a parsed tree; relative file names are resolved against `base_dir`.
Scenario ResolveScenario(YAML::Node root, const std::string& source, const std::string& base_dir,
                         const std::vector<std::string>& overrides = {});

/// The model of a scenario (its vehicle at its speed).
plant::Model MakeModel(const Scenario& scenario);

/// A resolved scenario (or any YAML tree) as JSON: mappings as objects, sequences as arrays, and
/// plain (unquoted) scalars that read as true/false, a whole number of up to 64 bits or a finite
/// number as booleans and numbers; every other scalar is a string and an empty node null.
nlohmann::json ScenarioJson(const YAML::Node& node);

/// The inverse of ScenarioJson, as YAML reads the JSON text: strings quoted (tag "!"), numbers
/// (floating point as %.17g, exact), booleans and null plain. How a recorded scenario (the
/// "scenario" of summary.json) is resolved again.
YAML::Node ScenarioYaml(const nlohmann::json& value);

/// The canonical text of a JSON value: compact, keys sorted, floating-point numbers as %.17g
/// (17 significant digits: exact), strings escaped as nlohmann writes them (invalid UTF-8
/// replaced by U+FFFD). Its SHA-256 is the parameter hash of a run.
std::string CanonicalJson(const nlohmann::json& value);
/// CanonicalJson(ScenarioJson(node)).
std::string CanonicalJson(const YAML::Node& node);
std::string Sha256Hex(const std::string& bytes);
/// SHA-256 of a file's bytes, hex, read in pieces (flat memory for any size); empty when it
/// cannot be read.
std::string Sha256OfFile(const std::string& path);

}  // namespace roadrig::scenario
