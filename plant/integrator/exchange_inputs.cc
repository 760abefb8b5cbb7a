#include "plant/integrator/input_source.h"

namespace roadrig::plant {

void ExchangeInputs::SetInterval(double t_k, double t_k1, const InputSample& at_k,
                                 const InputSample& at_k1) {
  t_k_ = t_k;
  t_k1_ = t_k1;
  a_ = at_k;
  b_ = at_k1;
}

void ExchangeInputs::Evaluate(double t, Inputs* out) const {
  // tau from the same two times as the denominator, so tau is exactly 0 at t_k and 1 at t_k1.
  const double dt = t_k1_ - t_k_;
  const double tau = (t - t_k_) / dt;
  const double tau2 = tau * tau;
  const double tau3 = tau2 * tau;
  // Cubic Hermite basis and its tau-derivatives. At tau = 0 and 1 each basis value is exactly 0
  // or 1, so the ends reproduce the samples bit for bit.
  const double h00 = 2.0 * tau3 - 3.0 * tau2 + 1.0;
  const double h10 = tau3 - 2.0 * tau2 + tau;
  const double h01 = -2.0 * tau3 + 3.0 * tau2;
  const double h11 = tau3 - tau2;
  const double d00 = 6.0 * tau2 - 6.0 * tau;
  const double d10 = 3.0 * tau2 - 4.0 * tau + 1.0;
  const double d01 = -6.0 * tau2 + 6.0 * tau;
  const double d11 = 3.0 * tau2 - 2.0 * tau;
  for (int i = 0; i < kNumWheels; ++i) {
    const double ua = a_.u_m[i], ub = b_.u_m[i];
    const double va = a_.ud_m_per_s[i], vb = b_.ud_m_per_s[i];
    out->u_m[i] = (h00 * ua + h01 * ub) + dt * (h10 * va + h11 * vb);
    out->ud_m_per_s[i] = (d00 * ua + d01 * ub) / dt + (d10 * va + d11 * vb);
  }
  out->delta_rad = (1.0 - tau) * a_.delta_rad + tau * b_.delta_rad;
}

}  // namespace roadrig::plant
