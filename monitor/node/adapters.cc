#include "monitor/node/adapters.h"

namespace roadrig::monitor_node {

monitor::TraceValues ToTraceValues(const msg::VehicleState& v, double t_s) {
  const std::array<double, 19>& x = v.state();
  // Appendix B order: t, X, then the 18 states, the inputs, the outputs.
  monitor::TraceValues row{};
  std::size_t c = 0;
  row[c++] = t_s;
  row[c++] = x[18];
  for (std::size_t i = 0; i < 18; ++i) row[c++] = x[i];
  row[c++] = v.delta_rad();
  for (const double u : v.u_m()) row[c++] = u;
  row[c++] = v.ay_m_per_s2();
  row[c++] = v.ay_s_m_per_s2();
  row[c++] = v.az_m_per_s2();
  for (const auto* group : {&v.fz_n(), &v.fy_n(), &v.alpha_rad(), &v.mz_n_m()}) {
    for (const double value : *group) row[c++] = value;
  }
  row[c++] = v.s1_m();
  row[c++] = v.s2_m();
  return row;
}

monitor::InputsRow ToInputsRow(const msg::VehicleState& state, double t_s) {
  monitor::InputsRow r;
  r.step = state.header().step();
  r.t_s = t_s;
  r.u_m = state.u_m();
  r.ud_m_per_s = state.ud_m_per_s();
  r.delta_rad = state.delta_rad();
  return r;
}

}  // namespace roadrig::monitor_node
