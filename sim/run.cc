#include "sim/run.h"

#include "sim/closed_loop.h"

namespace roadrig::sim {

plant::SimulationResult RunScenario(const scenario::Scenario& s, const plant::Model& model,
                                    const std::function<void(const plant::StepSample&)>& on_row,
                                    bool keep_trace, const InputObserver& on_input) {
  plant::SimulationOptions options;
  options.integrator = s.integrator;
  options.step_s = s.integration_step_s;
  options.output_interval_s = s.output_interval_s;
  options.keep_trace = keep_trace;
  options.on_row = on_row;
  const scenario::ProfileInputs profiles(s.steering, s.road);
  if (s.closed_loop) {
    const scenario::ClosedLoopSpec& c = *s.closed_loop;
    ClosedLoopSource source(
        profiles,
        FollowerFor(model, c.preview_s, c.bandwidth_rad_per_s, c.damping, c.max_delta_rad), c.path);
    ObservedSource observed(source, on_input);
    return plant::SimulateSampled(model, observed, s.duration_s, s.exchange_step_s, options);
  }
  if (s.inputs == scenario::InputMode::kAnalytic)
    return plant::Simulate(model, profiles, s.duration_s, options);
  plant::ProfileSampler sampler(profiles);
  ObservedSource observed(sampler, on_input);
  return plant::SimulateSampled(model, observed, s.duration_s, s.exchange_step_s, options);
}

monitor::TraceValues TraceRowValues(const plant::StepSample& s) {
  using namespace plant;  // NOLINT: the state indices
  const StateVector& x = s.x;
  const Outputs& y = s.outputs;
  const Inputs& in = s.inputs;
  return {s.t_s,          x[kX],          x[kY],          x[kZ],          x[kPhi],     x[kTheta],
          x[kPsi],        x[kZ1],         x[kZ2],         x[kZ3],         x[kGam],     x[kV],
          x[kZd],         x[kPhid],       x[kThetad],     x[kR],          x[kZ1d],     x[kZ2d],
          x[kZ3d],        x[kGamd],       in.delta_rad,   in.u_m[0],      in.u_m[1],   in.u_m[2],
          in.u_m[3],      y.ay,           y.ay_s,         y.az,           y.fz_n[0],   y.fz_n[1],
          y.fz_n[2],      y.fz_n[3],      y.fy_n[0],      y.fy_n[1],      y.fy_n[2],   y.fy_n[3],
          y.alpha_rad[0], y.alpha_rad[1], y.alpha_rad[2], y.alpha_rad[3], y.mz_n_m[0], y.mz_n_m[1],
          y.mz_n_m[2],    y.mz_n_m[3],    y.s1_m,         y.s2_m};
}

std::vector<std::pair<std::string, double>> MetricRows(const plant::Metrics& m) {
  return {{"max_roll_deg", m.max_roll_deg},
          {"max_pitch_deg", m.max_pitch_deg},
          {"yaw_end_deg", m.yaw_end_deg},
          {"max_abs_yaw_deg", m.max_abs_yaw_deg},
          {"max_yaw_rate_deg_per_s", m.max_yaw_rate_deg_per_s},
          {"max_ay_m_per_s2", m.max_ay_m_per_s2},
          {"max_az_m_per_s2", m.max_az_m_per_s2},
          {"max_v_m_per_s", m.max_v_m_per_s},
          {"max_abs_y_m", m.max_abs_y_m},
          {"y_end_m", m.y_end_m},
          {"min_fz_n", m.min_fz_n}};
}

std::string SummaryJson(const scenario::Scenario& s, const plant::Metrics& m,
                        const std::string& trace_sha256, const nlohmann::ordered_json* recording,
                        const nlohmann::ordered_json* plant) {
  const nlohmann::json scenario = scenario::ScenarioJson(s.resolved);
  nlohmann::ordered_json out;
  out["code_version"] = CodeVersion();
  if (!s.expect.empty()) out["expect"] = s.expect.written;
  out["inputs"] = s.closed_loop                               ? "closed_loop"
                  : s.inputs == scenario::InputMode::kSampled ? "sampled"
                                                              : "analytic";
  nlohmann::ordered_json& metrics = out["metrics"];
  for (const auto& [name, value] : MetricRows(m)) metrics[name] = value;
  metrics["samples"] = m.samples;
  out["name"] = s.name;
  out["parameter_hash_sha256"] = scenario::Sha256Hex(scenario::CanonicalJson(scenario));
  if (plant != nullptr) out["plant"] = *plant;
  if (recording != nullptr) out["recording"] = *recording;
  out["scenario"] = scenario;
  out["seed"] = s.seed;
  if (!trace_sha256.empty()) out["trace_csv_sha256"] = trace_sha256;
  return out.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

std::string CodeVersion() { return ROADRIG_VERSION; }

}  // namespace roadrig::sim
