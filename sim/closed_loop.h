#pragma once
// The closed-loop driver in process: road samples from the profiles, the steering angle from the
// path follower acting on the plant state one exchange step late (docs/model.md 10).

#include "driver/core/path_follower.h"
#include "plant/core/model.h"
#include "plant/integrator/simulate.h"

namespace roadrig::sim {

/// The follower's tuning for `model`: its speed, wheelbase and understeer gradient, with the
/// given preview, error loop and steering limit.
driver::PathFollowerParams FollowerFor(const plant::Model& model, double preview_s,
                                       double bandwidth_rad_per_s, double damping,
                                       double max_delta_rad);

/// What the driver sees of a plant state.
driver::VehicleObservation Observe(const plant::StateVector& x);

/// ExchangeSource of a closed-loop run: delta_k = g(x_{k-1}) (and delta_0 = delta_1 = g(x_0)).
class ClosedLoopSource final : public plant::ExchangeSource {
 public:
  /// `road` supplies u and ud (its delta is ignored); both arguments must outlive the source.
  ClosedLoopSource(const plant::InputSource& road, driver::PathFollowerParams params,
                   const driver::Path& path);
  plant::InputSample Sample(long long k, double t_k, const plant::StateVector& state) override;

 private:
  const plant::InputSource& road_;
  driver::PathFollowerParams params_;
  const driver::Path& path_;
};

}  // namespace roadrig::sim
