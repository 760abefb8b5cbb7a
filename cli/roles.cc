#include "cli/roles.h"

#include <cmath>
#include <filesystem>
#include <fstream>

#include "config/config_error.h"
#include "config/whole_file.h"
#include "plant/node/adapters.h"
#include "runtime/log.h"
#include "sim/closed_loop.h"
#include "sim/run.h"

namespace roadrig::cli {

RoleScenario LoadRoleScenario(const std::string& path, const std::vector<std::string>& overrides,
                              node::NodeOptions* options) {
  RoleScenario l{scenario::LoadScenario(path, overrides), "", {}};
  const scenario::Scenario& s = l.scenario;
  if (s.inputs == scenario::InputMode::kAnalytic && !s.closed_loop) {
    throw config::ConfigError(path, "inputs",
                              "a distributed run exchanges samples: only 'sampled' applies");
  }
  l.hash = scenario::Sha256Hex(scenario::CanonicalJson(s.resolved));
  options->monitor_required = s.monitor_required;
  l.grid.steps = static_cast<std::uint64_t>(s.exchange_steps());
  l.grid.integration_per_exchange = plant::WholeSteps(s.exchange_step_s, s.integration_step_s);
  l.grid.integration_step_s = s.integration_step_s;
  l.grid.exchange_step_ns = std::llround(s.exchange_step_s * 1e9);
  return l;
}

PlantSetup PlantSetupOf(const RoleScenario& l) {
  const scenario::Scenario& s = l.scenario;
  PlantSetup p;
  p.model = std::make_unique<plant::Model>(scenario::MakeModel(s));
  plant_node::PlantRun& run = p.run;
  run.model = p.model.get();
  run.duration_s = s.duration_s;
  run.wait_for_monitor = s.monitor_required;
  run.exchange_step_s = s.exchange_step_s;
  run.integration.integrator = s.integrator;
  run.integration.step_s = s.integration_step_s;
  run.integration.output_interval_s = s.output_interval_s;
  run.integration.keep_trace = false;
  run.parameter_hash = l.hash;
  run.policy = s.input_policy;
  run.realtime = s.realtime;
  return p;
}

road_node::RoadProfile RoadProfileOf(const RoleScenario& l) {
  return [road = l.scenario.road](double t) { return scenario::RoadAt(road, t); };
}

driver_node::DriverRun DriverRunOf(const RoleScenario& l, const driver_node::DriverSetup& setup) {
  const scenario::Scenario& s = l.scenario;
  driver_node::DriverRun run;
  run.grid = l.grid;
  run.parameter_hash = l.hash;
  run.steering_ratio = s.vehicle.steering_ratio;
  run.initial_state = {};  // docs/model.md 4: x(0) = 0
  run.setup = setup;
  if (!s.closed_loop) {
    run.law = driver_node::OpenLoop(
        [steering = s.steering](double t) { return scenario::SteeringAngle(steering, t); });
    return run;
  }
  const plant::Model model = scenario::MakeModel(s);
  const scenario::ClosedLoopSpec& c = *s.closed_loop;
  run.law = driver_node::ClosedLoop([params =
                                         sim::FollowerFor(model, c.preview_s, c.bandwidth_rad_per_s,
                                                          c.damping, c.max_delta_rad),
                                     path = c.path](const std::array<double, 19>& x) {
    return driver::PathFollowerCommand(params, path, {x[plant::kX], x[plant::kY], x[plant::kPsi]});
  });
  return run;
}

monitor_node::MonitorRun MonitorRunOf(const RoleScenario& l, const std::string& out_dir) {
  std::filesystem::create_directories(out_dir);
  monitor_node::MonitorRun run;
  run.grid = l.grid;
  run.parameter_hash = l.hash;
  run.exchange_steps_per_row =
      plant::WholeSteps(l.scenario.output_interval_s, l.scenario.exchange_step_s);
  run.out_dir = out_dir;
  run.duration_s = l.scenario.duration_s;
  run.sha256_of_file = scenario::Sha256OfFile;
  run.summary = [scenario = l.scenario, out_dir](const msg::RunMetrics& m, const std::string& sha,
                                                 const nlohmann::ordered_json& recording,
                                                 const nlohmann::ordered_json& plant) {
    std::string why;
    if (config::WriteWholeFile(
            out_dir + "/summary.json",
            sim::SummaryJson(scenario, plant_node::FromRunMetrics(m), sha, &recording, &plant),
            &why)) {
      return true;
    }
    log::Error("{}", why);
    return false;
  };
  return run;
}

}  // namespace roadrig::cli
