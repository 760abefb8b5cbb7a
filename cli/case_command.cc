// `roadrig case NAME`: runs one of the paper's cases (docs/model.md 12.1) in process and prints the
// section-9 metrics.

#include <chrono>
#include <cstdio>
#include <map>
#include <memory>
#include <string>

#include "cli/commands.h"
#include "cli/data_files.h"
#include "cli/progress.h"
#include "plant/config/vehicle_params.h"
#include "plant/core/model.h"
#include "plant/integrator/simulate.h"
#include "runtime/log.h"
#include "scenario/cases.h"

namespace roadrig::cli {

namespace {

struct CaseArgs {
  std::string name = "step";
  std::string vehicle;
  std::string integrator = "rk4";
  double step_ms = 0.5;
};

int RunCase(const CaseArgs& args) {
  const std::string vehicle_file = args.vehicle.empty() ? DefaultVehicleFile() : args.vehicle;
  const plant::VehicleParams params = plant::LoadVehicleParams(vehicle_file);
  const auto definition = scenario::PaperCase(args.name, params.lf_m + params.lr_m);
  if (!definition) {
    log::Error("case: unknown case '{}'", args.name);
    return kExitUsage;
  }
  plant::ModelError model_error;
  const auto model = plant::Model::Create(params, definition->speed_mps, &model_error);
  if (!model) {
    log::Error("{}: {}: {}", vehicle_file, model_error.key, model_error.reason);
    return kExitUsage;
  }
  const std::map<std::string, plant::IntegratorKind> kinds = {
      {"rk4", plant::IntegratorKind::kRk4},
      {"cvode-adams", plant::IntegratorKind::kCvodeAdams},
      {"cvode-bdf", plant::IntegratorKind::kCvodeBdf}};
  plant::SimulationOptions options;
  options.integrator = kinds.at(args.integrator);
  options.step_s = args.step_ms * 1e-3;
  options.keep_trace = false;
  const scenario::ProfileInputs inputs(definition->steering, definition->road);

  const auto start = std::chrono::steady_clock::now();
  plant::SimulationResult result;
  try {
    result = plant::Simulate(*model, inputs, definition->duration_s, options);
  } catch (const plant::IntegratorError& e) {  // a --step-ms that does not divide the grids
    log::Error("failed: case {}: {}", args.name, e.what());
    return kExitFailed;
  }
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!result.ok) {
    log::Error("failed: case {}: {}", args.name, result.error);
    return kExitFailed;
  }
  std::printf("case %s: %.3f s at %.4g m/s, %s, step %.4g ms, vehicle %s\n", args.name.c_str(),
              definition->duration_s, definition->speed_mps, args.integrator.c_str(), args.step_ms,
              vehicle_file.c_str());
  PrintMetricsTable(result.metrics);
  std::printf("wall time %.4f s (%.0fx real time)\n", wall_s, definition->duration_s / wall_s);
  return kExitDone;
}

}  // namespace

void RegisterCaseCommand(CLI::App& app, CommandRegistry* registry) {
  auto args = std::make_shared<CaseArgs>();
  CLI::App* sub = app.add_subcommand(
      "case",
      "Run one of the paper's cases of docs/model.md 12.1 in process and print its metrics");
  sub->add_option("name", args->name, "case id")
      ->check(CLI::IsMember(scenario::PaperCaseNames()))
      ->capture_default_str();
  sub->add_option("--vehicle", args->vehicle, "vehicle parameter file (YAML)")
      ->check(CLI::ExistingFile);
  sub->add_option("--integrator", args->integrator, "rk4, cvode-adams or cvode-bdf")
      ->check(CLI::IsMember({"rk4", "cvode-adams", "cvode-bdf"}))
      ->capture_default_str();
  sub->add_option("--step-ms", args->step_ms, "RK4 step / CVODE metric grid [ms]")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  registry->Add(sub, [args] { return RunCase(*args); });
}

}  // namespace roadrig::cli
