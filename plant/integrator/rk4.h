#pragma once
// Classical fixed-step fourth-order Runge-Kutta, exactly as docs/model.md 10 (agreement class A).

#include <string>

#include "plant/integrator/integrator.h"

namespace roadrig::plant {

/// RK4 on the grid t_n = n h with inputs evaluated at t_n, t_n + h/2 and t_n+1. X is integrated
/// as the 19th state in the same step. The observed outputs of step n come from its first stage,
/// so observing costs no extra RHS call. Real-time safe after construction.
class Rk4Integrator final : public Integrator {
 public:
  /// `model` and `inputs` must outlive the integrator. step_s > 0.
  Rk4Integrator(const Model& model, const InputSource& inputs, double step_s);

  double grid_step_s() const override { return h_; }
  StepStatus Reset(const StateVector& x0) override;
  StepStatus AdvanceTo(std::int64_t index, StepObserver* observer) override;
  void Observe(StepObserver* observer) override;
  std::int64_t index() const override { return n_; }
  const StateVector& state() const override { return x_; }
  const std::string& error() const override { return error_; }

  /// One step from the current index (what AdvanceTo repeats).
  void Step(StepObserver* observer);

 private:
  const Model& model_;
  const InputSource& inputs_;
  double h_;
  std::int64_t n_ = 0;
  StateVector x_ = StateVector::Zero();
  StateVector k1_, k2_, k3_, k4_, stage_;
  Inputs in_;
  Outputs out_;
  SteerTrig trig_;  // the memo of the last steering angle's sines (plant/core/model.h)
  std::string error_;
};

}  // namespace roadrig::plant
