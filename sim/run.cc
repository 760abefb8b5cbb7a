#include "sim/run.h"

#include <cstdio>
#include <fstream>
#include <sstream>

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
                        const std::string& trace_sha256, const std::string& recording_json,
                        const std::string& plant_json) {
  const std::string scenario = scenario::CanonicalJson(s.resolved);
  std::ostringstream out;
  out << "{\n";
  out << "  \"code_version\": \"" << CodeVersion() << "\",\n";
  out << "  \"inputs\": \""
      << (s.closed_loop                               ? "closed_loop"
          : s.inputs == scenario::InputMode::kSampled ? "sampled"
                                                      : "analytic")
      << "\",\n";
  out << "  \"metrics\": {\n";
  for (const auto& [name, value] : MetricRows(m)) {
    out << "    \"" << name << "\": " << monitor::FormatDouble(value) << ",\n";
  }
  out << "    \"samples\": " << m.samples << "\n  },\n";
  out << "  \"name\": \"" << s.name << "\",\n";
  out << "  \"parameter_hash_sha256\": \"" << scenario::Sha256Hex(scenario) << "\",\n";
  if (!plant_json.empty()) out << "  \"plant\": " << plant_json << ",\n";
  if (!recording_json.empty()) out << "  \"recording\": " << recording_json << ",\n";
  out << "  \"scenario\": " << scenario << ",\n";
  out << "  \"seed\": " << s.seed;
  if (!trace_sha256.empty()) out << ",\n  \"trace_csv_sha256\": \"" << trace_sha256 << "\"";
  out << "\n}\n";
  return out.str();
}

std::string CodeVersion() { return ROADRIG_VERSION; }

}  // namespace roadrig::sim
