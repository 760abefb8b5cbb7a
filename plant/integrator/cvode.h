#pragma once
// SUNDIALS CVODE behind the Integrator interface (docs/model.md 10, agreement class B), in RAII
// form.

#include <memory>
#include <string>

#include "plant/integrator/integrator.h"

namespace roadrig::plant {

/// CVODE settings. The defaults meet agreement class B of docs/model.md 10 (rtol <= 1e-10,
/// atol <= 1e-12 in SI, stop times at the input breakpoints).
struct CvodeOptions {
  enum class Method { kAdams, kBdf };
  /// Adams-Moulton with fixed-point iteration (the model is not stiff: fastest eigenvalue about
  /// -24 +- 68i 1/s), or BDF with Newton iteration and a dense linear solver.
  Method method = Method::kAdams;
  double rtol = 1e-10;
  double atol = 1e-12;
  /// Output grid [s]: the metrics of docs/model.md 9 are taken on it.
  double grid_step_s = 0.5e-3;
  /// Upper bound on internal steps between two grid points.
  long max_steps = 100000;  // NOLINT(google-runtime-int): CVODE's type
  /// Largest internal step [s]; 0 for no limit.
  double max_step_s = 0.0;
};

/// CVODE integrator. Every return code is checked; the solver is given a stop time at the end of
/// every AdvanceTo (an exchange step) and at every known input breakpoint, and restarted at a
/// breakpoint, so it never evaluates the inputs past a point where they are not yet known or not
/// smooth. At a breakpoint the piece that ends there is evaluated by its left limit.
class CvodeIntegrator final : public Integrator {
 public:
  /// `model` and `inputs` must outlive the integrator. Throws IntegratorError, naming the
  /// SUNDIALS call, when the solver's objects cannot be created.
  CvodeIntegrator(const Model& model, const InputSource& inputs, const CvodeOptions& options);
  ~CvodeIntegrator() override;
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  double grid_step_s() const override;
  StepStatus Reset(const StateVector& x0) override;
  StepStatus AdvanceTo(std::int64_t index, StepObserver* observer) override;
  void Observe(StepObserver* observer) override;
  std::int64_t index() const override;
  const StateVector& state() const override;
  const std::string& error() const override;

  /// Internal steps and RHS evaluations so far (CVodeGetNumSteps, CVodeGetNumRhsEvals); -1 when
  /// the solver cannot say.
  long num_steps() const;      // NOLINT(google-runtime-int)
  long num_rhs_evals() const;  // NOLINT(google-runtime-int)

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace roadrig::plant
