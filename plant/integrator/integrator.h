#pragma once
// One interface for the plant integrators: fixed-step RK4 (docs/model.md 10, class A) and SUNDIALS
// CVODE (class B). Both advance on an integer grid t_n = n h, so that time is always computed
// from an integer step count, and both report every grid point to an observer (the section-9
// metrics are taken there: every RK4 step, or the CVODE sample grid).

#include <cstdint>
#include <stdexcept>
#include <string>

#include "plant/core/model.h"
#include "plant/core/state.h"
#include "plant/integrator/input_source.h"

namespace roadrig::plant {

/// What an observer is shown at grid index n. References are valid during the call only.
struct StepSample {
  std::int64_t index;      ///< grid index n
  double t_s;              ///< n h
  const StateVector& x;    ///< state at t_n
  const Inputs& inputs;    ///< inputs used at t_n
  const Outputs& outputs;  ///< docs/model.md 9 signals from the RHS evaluation at (t_n, x)
};

/// Receives the samples of an integration, in grid order.
class StepObserver {
 public:
  virtual ~StepObserver() = default;
  virtual void OnSample(const StepSample& sample) = 0;
  /// Whether the sample at `index` needs the slip angles and sideslip (Outputs::alpha_rad,
  /// beta_rad). An observer that only takes metrics says no and saves their cost.
  virtual bool NeedsSlipAngles(std::int64_t /*index*/) const { return true; }
};

/// An integration that cannot be set up: grids that do not fit one another, or a solver whose
/// objects cannot be built. Thrown by the constructors and factories of plant/integrator and by
/// Simulate and SimulateSampled before their first step, never on the step path; `what()` is
/// the reason.
class IntegratorError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// What a call on the step path did: an integrator's Reset or AdvanceTo, an ExchangeStepper's
/// Reset, Advance or Finish. Carries no text: the error() of the object that failed gives the
/// message, made once, when the failure happens.
enum class StepStatus {
  kOk,                ///< the call succeeded
  kNotReset,          ///< no run in progress: Reset was never called, or the run was finished
  kPastEnd,           ///< Advance at step N: the run has no exchange step left
  kNotAtEnd,          ///< Finish before step N: the run ended early (the rows so far are kept)
  kIntegratorFailed,  ///< the integrator failed in Reset or Advance(To); the run is over
};

/// A plant integrator bound to one model and one input source. A constructed integrator is
/// ready to run: one that cannot be built throws IntegratorError.
class Integrator {
 public:
  virtual ~Integrator() = default;
  /// Grid step h [s]: the RK4 step, or the CVODE output grid.
  virtual double grid_step_s() const = 0;
  /// Restarts at grid index 0 (t = 0) from state x0: kOk, or kIntegratorFailed with error().
  virtual StepStatus Reset(const StateVector& x0) = 0;
  /// Advances from the current index to `index`, showing the observer (if any) every grid point
  /// in [current, index). The state at `index` itself is shown by a later call or by Observe().
  /// Never evaluates the inputs beyond t = index h. kOk, or kIntegratorFailed with error().
  virtual StepStatus AdvanceTo(std::int64_t index, StepObserver* observer) = 0;
  /// Shows the observer the current grid point (the last one of a run).
  virtual void Observe(StepObserver* observer) = 0;
  virtual std::int64_t index() const = 0;
  virtual const StateVector& state() const = 0;
  /// Why the run failed (the Reset or AdvanceTo that gave kIntegratorFailed); empty from a
  /// successful Reset until a failure. Made once, when the step fails.
  virtual const std::string& error() const = 0;
};

/// Time of grid index n on grid h: computed from the integer, never accumulated.
inline double GridTime(std::int64_t index, double h) { return static_cast<double>(index) * h; }

}  // namespace roadrig::plant
