#include "plant/node/adapters.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace roadrig::plant_node {

msg::VehicleState ToVehicleState(const plant::StepSample& s, const msg::CommonHeader& header) {
  msg::VehicleState v;
  v.header(header);
  std::array<double, 19> state{};
  for (int i = 0; i < plant::kNumStates; ++i) state[static_cast<std::size_t>(i)] = s.x[i];
  v.state(state);
  v.delta_rad(s.inputs.delta_rad);
  v.u_m(s.inputs.u_m);
  v.ud_m_per_s(s.inputs.ud_m_per_s);
  v.ay_m_per_s2(s.outputs.ay);
  v.ay_s_m_per_s2(s.outputs.ay_s);
  v.az_m_per_s2(s.outputs.az);
  v.fz_n(s.outputs.fz_n);
  v.fy_n(s.outputs.fy_n);
  v.alpha_rad(s.outputs.alpha_rad);
  v.mz_n_m(s.outputs.mz_n_m);
  v.s1_m(s.outputs.s1_m);
  v.s2_m(s.outputs.s2_m);
  return v;
}

msg::RunMetrics ToRunMetrics(const plant::Metrics& m, const msg::CommonHeader& header) {
  msg::RunMetrics r;
  r.header(header);
  r.max_roll_deg(m.max_roll_deg);
  r.max_pitch_deg(m.max_pitch_deg);
  r.yaw_end_deg(m.yaw_end_deg);
  r.max_abs_yaw_deg(m.max_abs_yaw_deg);
  r.max_yaw_rate_deg_per_s(m.max_yaw_rate_deg_per_s);
  r.max_ay_m_per_s2(m.max_ay_m_per_s2);
  r.max_az_m_per_s2(m.max_az_m_per_s2);
  r.max_v_m_per_s(m.max_v_m_per_s);
  r.max_abs_y_m(m.max_abs_y_m);
  r.y_end_m(m.y_end_m);
  r.min_fz_n(m.min_fz_n);
  r.samples(m.samples);
  return r;
}

plant::Metrics FromRunMetrics(const msg::RunMetrics& r) {
  plant::Metrics m;
  m.max_roll_deg = r.max_roll_deg();
  m.max_pitch_deg = r.max_pitch_deg();
  m.yaw_end_deg = r.yaw_end_deg();
  m.max_abs_yaw_deg = r.max_abs_yaw_deg();
  m.max_yaw_rate_deg_per_s = r.max_yaw_rate_deg_per_s();
  m.max_ay_m_per_s2 = r.max_ay_m_per_s2();
  m.max_az_m_per_s2 = r.max_az_m_per_s2();
  m.max_v_m_per_s = r.max_v_m_per_s();
  m.max_abs_y_m = r.max_abs_y_m();
  m.y_end_m = r.y_end_m();
  m.min_fz_n = r.min_fz_n();
  m.samples = r.samples();
  return m;
}

plant::InputSample ToInputSample(const msg::RoadSample& road, const msg::DriverCommand& driver) {
  return plant::InputSample{driver.delta_rad(), road.u_m(), road.ud_m_per_s()};
}

std::string RefusalText(const Refusal& r) {
  if (r.kind < 0) return "";
  char text[128];
  const int n = r.index < 0
                    ? std::snprintf(text, sizeof text, "%s = %g", r.field, r.value)
                    : std::snprintf(text, sizeof text, "%s[%d] = %g", r.field, r.index, r.value);
  std::string out(text, static_cast<std::size_t>(std::max(n, 0)));
  if (r.kind == static_cast<int>(msg::kBadRange)) {
    std::snprintf(text, sizeof text, " beyond the limit %g", r.limit);
    return out + text;
  }
  return out + " is not a finite number";
}

namespace {
Refusal NotFinite(const char* name, int index, double value) {
  return {std::isnan(value) ? static_cast<int>(msg::kBadNan) : static_cast<int>(msg::kBadInf), name,
          index, value, 0.0};
}
Refusal Beyond(const char* name, int index, double value, double limit) {
  return {static_cast<int>(msg::kBadRange), name, index, value, limit};
}
}  // namespace

Refusal CheckValues(const msg::RoadSample& road, const config::InputPolicy& policy) {
  for (int i = 0; i < 4; ++i) {
    const double u = road.u_m()[static_cast<std::size_t>(i)];
    const double ud = road.ud_m_per_s()[static_cast<std::size_t>(i)];
    if (!std::isfinite(u)) return NotFinite("u_m", i, u);
    if (!std::isfinite(ud)) return NotFinite("ud_m_per_s", i, ud);
  }
  for (int i = 0; i < 4; ++i) {
    const double u = road.u_m()[static_cast<std::size_t>(i)];
    if (std::abs(u) > policy.max_abs_road_m) return Beyond("u_m", i, u, policy.max_abs_road_m);
  }
  return {};
}

Refusal CheckValues(const msg::DriverCommand& driver, const config::InputPolicy& policy) {
  const double d = driver.delta_rad();
  if (!std::isfinite(d)) return NotFinite("delta_rad", -1, d);
  if (std::abs(d) > policy.max_abs_delta_rad) {
    return Beyond("delta_rad", -1, d, policy.max_abs_delta_rad);
  }
  return {};
}

}  // namespace roadrig::plant_node
