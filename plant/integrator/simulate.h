#pragma once
// In-process simulation of one run: model, input source, integrator, metrics and trace rows.

#include <functional>
#include <string>
#include <vector>

#include "plant/core/metrics.h"
#include "plant/core/model.h"
#include "plant/integrator/cvode.h"
#include "plant/integrator/input_source.h"

namespace roadrig::plant {

enum class IntegratorKind { kRk4, kCvodeAdams, kCvodeBdf };

/// How to integrate a run.
struct SimulationOptions {
  IntegratorKind integrator = IntegratorKind::kRk4;
  double step_s = 0.5e-3;           ///< RK4 step, or the CVODE metric grid
  double output_interval_s = 0.01;  ///< trace row spacing; a multiple of step_s
  plant::CvodeOptions cvode;        ///< CVODE settings (its grid is step_s)
  bool keep_trace = true;           ///< collect the rows in memory
  /// Called with every output row as it is reached (for streaming a trace to a file); may be
  /// empty. The sample's references are valid during the call only.
  std::function<void(const plant::StepSample&)> on_row;
};

/// One trace row (docs/model.md Appendix B): state, inputs and outputs at t.
struct TraceRow {
  double t_s = 0.0;
  plant::StateVector x;
  plant::Inputs inputs;
  plant::Outputs outputs;
};

/// The outcome of a run that was set up: ok, or the failure of its step path (the integrator's
/// message, made once when it failed) with the rows reached so far.
struct SimulationResult {
  bool ok = false;
  std::string error;
  plant::Metrics metrics;       ///< over every grid point from 0 to T_end inclusive
  std::vector<TraceRow> trace;  ///< rows at the output interval, 0 to T_end inclusive
  plant::StateVector final_state;
};

/// Integrates from x0 (zero by default) over [0, duration_s]. Throws IntegratorError when the
/// run cannot be set up (a duration or output interval that is not a whole number of steps, an
/// integrator that cannot be built); a failure while integrating is in the result.
SimulationResult Simulate(const plant::Model& model, const plant::InputSource& inputs,
                          double duration_s, const SimulationOptions& options,
                          const plant::StateVector& x0 = plant::StateVector::Zero());

/// Producer of the exchange-step samples of docs/model.md 10 in an in-process run: what the road
/// and driver processes publish in a distributed one.
class ExchangeSource {
 public:
  virtual ~ExchangeSource() = default;
  /// Sample k at t_k. `latest_state` is the newest plant state a driver can have seen: x_0 for
  /// k = 0 and 1, x_{k-1} after (one exchange step of transport delay; docs/model.md 10).
  virtual plant::InputSample Sample(long long k, double t_k,
                                    const plant::StateVector& latest_state) = 0;
};

/// Samples analytic profiles at the exchange instants (open-loop road and driver).
class ProfileSampler final : public ExchangeSource {
 public:
  explicit ProfileSampler(const plant::InputSource& profiles) : profiles_(profiles) {}
  plant::InputSample Sample(long long k, double t_k, const plant::StateVector& state) override;

 private:
  const plant::InputSource& profiles_;
};

/// Integrates under the exchange contract of docs/model.md 10 (class C): `source` gives one sample
/// per exchange step at t_k = k h_x (h_x a whole multiple of options.step_s), and the plant sees
/// only those samples through plant::ExchangeInputs, as a distributed run does. Throws
/// IntegratorError when the run cannot be set up (ExchangeStepper::Create); a failure while
/// integrating is in the result.
SimulationResult SimulateSampled(const plant::Model& model, ExchangeSource& source,
                                 double duration_s, double exchange_step_s,
                                 const SimulationOptions& options,
                                 const plant::StateVector& x0 = plant::StateVector::Zero());

/// The same with open-loop analytic profiles sampled at the exchange instants.
SimulationResult SimulateSampled(const plant::Model& model, const plant::InputSource& profiles,
                                 double duration_s, double exchange_step_s,
                                 const SimulationOptions& options,
                                 const plant::StateVector& x0 = plant::StateVector::Zero());

/// The integer number of steps of `step_s` in `span_s`, or -1 when it is not a whole number
/// (to 1e-9 relative).
long long WholeSteps(double span_s, double step_s);

}  // namespace roadrig::plant
