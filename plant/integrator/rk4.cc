#include "plant/integrator/rk4.h"

namespace roadrig::plant {

Rk4Integrator::Rk4Integrator(const Model& model, const InputSource& inputs, double step_s)
    : model_(model), inputs_(inputs), h_(step_s) {
  error_.reserve(128);  // so that a failure message never allocates in the loop
}

StepStatus Rk4Integrator::Reset(const StateVector& x0) {
  n_ = 0;
  x_ = x0;
  error_.clear();
  return StepStatus::kOk;
}

void Rk4Integrator::Step(StepObserver* observer) {
  const double t0 = GridTime(n_, h_);
  const double t_mid = (static_cast<double>(n_) + 0.5) * h_;
  const double t1 = GridTime(n_ + 1, h_);
  const double half = 0.5 * h_;

  inputs_.Evaluate(t0, &in_);
  if (observer != nullptr) {
    CalcTimeDerivativesAndOutputs(model_, x_, in_, &k1_, &out_, observer->NeedsSlipAngles(n_),
                                  &trig_);
    observer->OnSample(StepSample{n_, t0, x_, in_, out_});
  } else {
    CalcTimeDerivatives(model_, x_, in_, &k1_, &trig_);
  }
  inputs_.Evaluate(t_mid, &in_);
  stage_ = x_ + half * k1_;
  CalcTimeDerivatives(model_, stage_, in_, &k2_, &trig_);
  stage_ = x_ + half * k2_;
  CalcTimeDerivatives(model_, stage_, in_, &k3_, &trig_);
  inputs_.Evaluate(t1, &in_);
  stage_ = x_ + h_ * k3_;
  CalcTimeDerivatives(model_, stage_, in_, &k4_, &trig_);
  x_ += (h_ / 6.0) * (k1_ + 2.0 * k2_ + 2.0 * k3_ + k4_);
  ++n_;
}

StepStatus Rk4Integrator::AdvanceTo(std::int64_t index, StepObserver* observer) {
  while (n_ < index) Step(observer);
  if (!x_.allFinite()) {
    error_.assign("RK4: state is not finite at t = ");
    error_.append(std::to_string(GridTime(n_, h_)));
    error_.append(" s");
    return StepStatus::kIntegratorFailed;
  }
  return StepStatus::kOk;
}

void Rk4Integrator::Observe(StepObserver* observer) {
  if (observer == nullptr) return;
  inputs_.Evaluate(GridTime(n_, h_), &in_);
  CalcTimeDerivativesAndOutputs(model_, x_, in_, &k1_, &out_, observer->NeedsSlipAngles(n_));
  observer->OnSample(StepSample{n_, GridTime(n_, h_), x_, in_, out_});
}

}  // namespace roadrig::plant
