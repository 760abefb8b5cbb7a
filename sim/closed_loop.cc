#include "sim/closed_loop.h"

#include <utility>

namespace roadrig::sim {

driver::PathFollowerParams FollowerFor(const plant::Model& model, double preview_s,
                                       double bandwidth_rad_per_s, double damping,
                                       double max_delta_rad) {
  driver::PathFollowerParams p;
  p.speed_mps = model.speed_mps();
  p.preview_s = preview_s;
  p.bandwidth_rad_per_s = bandwidth_rad_per_s;
  p.damping = damping;
  p.wheelbase_m = model.derived().wheelbase_m;
  p.understeer_rad_per_g = model.derived().understeer_rad_per_g;
  p.g_m_per_s2 = model.params().g_m_per_s2;
  p.max_delta_rad = max_delta_rad;
  return p;
}

driver::VehicleObservation Observe(const plant::StateVector& x) {
  return {x[plant::kX], x[plant::kY], x[plant::kPsi]};
}

ClosedLoopSource::ClosedLoopSource(const plant::InputSource& road,
                                   driver::PathFollowerParams params, const driver::Path& path)
    : road_(road), params_(std::move(params)), path_(path) {}

plant::InputSample ClosedLoopSource::Sample(long long /*k*/, double t_k,
                                            const plant::StateVector& state) {
  plant::Inputs in;
  road_.Evaluate(t_k, &in);
  const double delta = driver::PathFollowerCommand(params_, path_, Observe(state));
  return plant::InputSample{delta, in.u_m, in.ud_m_per_s};
}

}  // namespace roadrig::sim
