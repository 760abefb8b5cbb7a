#pragma once
// The plant under the exchange contract of docs/model.md 10 (class C), one exchange step at a time,
// with the caller owning the sequence: the caller exchanges the samples (communicate), then asks
// for the integration over one exchange step (compute). SimulateSampled is a loop over it, and so
// is the distributed plant's node loop.

#include <memory>
#include <string_view>
#include <vector>

#include "plant/core/model.h"
#include "plant/core/state.h"
#include "plant/integrator/input_source.h"
#include "plant/integrator/integrator.h"
#include "plant/integrator/simulate.h"

namespace roadrig::plant {

namespace internal {
class RunObserver;
}  // namespace internal

/// How an ExchangeStepper integrates and on which exchange grid.
struct ExchangeStepperConfig {
  SimulationOptions options;      ///< integrator, grid step h, trace rows (copied)
  double exchange_step_s = 1e-3;  ///< h_x [s]: a whole multiple of options.step_s
  double duration_s = 0.0;        ///< T_end [s]: a whole number of exchange steps (N = T_end / h_x)
};

/// The in-process plant stepped by its caller, one exchange step [t_k, t_k+1] at a time, with
/// t_k = k h_x computed from the integer k. On each step the plant sees only the two end samples,
/// through ExchangeInputs (cubic Hermite road, linear steering), and every grid point of the step
/// is shown to the metrics and trace observer, exactly as SimulateSampled does.
///
/// Lifecycle: Create, then per run Reset, Advance N times, Finish. Reset and Finish are not
/// real-time safe (Reset reserves the trace rows); Advance is, with RK4 and when options.on_row
/// is (no heap allocation; CVODE may allocate inside SUNDIALS). Errors: Create throws; Reset and
/// Advance return a StepStatus (plant/integrator/integrator.h), Finish a SimulationResult (and
/// status()), each failure with error().
class ExchangeStepper {
 public:
  /// Builds a stepper bound to `model` (which must outlive it); never null. Throws
  /// IntegratorError when the grids do not fit (h_x not a whole number of steps h, T_end not a
  /// whole number of exchange steps, an output interval not a whole number of steps) or the
  /// integrator cannot be built.
  static std::unique_ptr<ExchangeStepper> Create(const Model& model,
                                                 const ExchangeStepperConfig& config);

  ExchangeStepper(const ExchangeStepper&) = delete;
  ExchangeStepper& operator=(const ExchangeStepper&) = delete;
  ~ExchangeStepper();

  /// Starts a run at step 0 (t = 0) from state x0, discarding any earlier run. kOk, or
  /// kIntegratorFailed with error() when the integrator cannot restart.
  StepStatus Reset(const StateVector& x0);

  /// Integrates [t_k, t_k+1] (k = step()) with the inputs of `at_k` (sample k) and `at_k1`
  /// (sample k + 1) and moves to step k + 1. The grid points t_k <= t_n < t_k+1 are shown to the
  /// observer; t_k+1 is shown by the next Advance or by Finish. `at_k` must be the `at_k1` of the
  /// previous call for the inputs to be continuous. kOk; before Reset kNotReset, at step N
  /// kPastEnd, and kIntegratorFailed when the integrator fails (which ends the run), each with
  /// error(). Real-time safe with RK4 (see the class comment).
  StepStatus Advance(const InputSample& at_k, const InputSample& at_k1);

  /// Ends the run. At step N: shows the observer the last grid point (t = T_end) and returns
  /// ok with the metrics over 0..T_end, the final state and the trace rows (when kept). Before
  /// step N, or after a failed Advance: returns not ok with error() and the rows kept so far,
  /// without observing. Without a run: not ok, kNotReset. A new run needs Reset.
  SimulationResult Finish();

  /// N, the number of exchange steps of a run.
  long long exchange_steps() const { return exchange_steps_; }
  /// k, the exchange step of state(): 0 after Reset, N after the last Advance.
  long long step() const { return k_; }
  /// t_k [s] of exchange step k, from the integer k (never accumulated). Any k, not only 0..N.
  double time_s(long long k) const { return GridTime(k * per_exchange_, step_s_); }
  /// x_k, the state at step(). Valid after Reset; the reference lives as long as the stepper.
  const StateVector& state() const { return integrator_->state(); }
  /// What the last call of Reset, Advance or Finish did.
  StepStatus status() const { return status_; }
  /// Why the last call failed; empty when status() is kOk. Valid until the next call.
  std::string_view error() const;

 private:
  ExchangeStepper(const ExchangeStepperConfig& config, long long per_exchange,
                  long long exchange_steps, long long stride);
  StepStatus Fail(StepStatus status);

  ExchangeStepperConfig config_;
  long long per_exchange_;    // grid steps h per exchange step h_x
  long long exchange_steps_;  // N
  long long stride_;          // grid steps per trace row
  double step_s_;             // h
  ExchangeInputs exchange_;   // what the integrator reads; set before every Advance
  std::unique_ptr<Integrator> integrator_;
  std::vector<TraceRow> trace_;
  std::unique_ptr<internal::RunObserver> observer_;  // one per run, from Reset
  long long k_ = 0;
  bool running_ = false;  // between a successful Reset and Finish
  bool failed_ = false;   // the run ended in an integrator failure
  StepStatus status_ = StepStatus::kOk;
};

}  // namespace roadrig::plant
