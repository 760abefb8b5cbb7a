#pragma once
// Where an integrator gets the plant inputs (delta, u, ud) at any time t, so that analytic
// profiles and the sampled exchange contract of docs/model.md 10 plug in alike.

#include <limits>

#include "plant/core/state.h"

namespace roadrig::plant {

/// Source of plant inputs. Implementations must be real-time safe in Evaluate.
class InputSource {
 public:
  virtual ~InputSource() = default;
  /// Inputs at time t [s].
  virtual void Evaluate(double t, Inputs* out) const = 0;
  /// The earliest time > t at which the inputs are not smooth (a kink or a jump), or +inf.
  /// Adaptive integrators stop there and restart (docs/model.md 10). Pieces are closed on the left:
  /// at a breakpoint, Evaluate gives the value of the piece that starts there.
  virtual double NextBreakpoint(double /*t*/) const {
    return std::numeric_limits<double>::infinity();
  }
};

/// One exchange-step sample of every input (docs/model.md 10): what the road and driver publish for
/// step k at t_k = k h_x, the plant inputs at that instant (one type: plant::Inputs).
using InputSample = Inputs;

/// The plant side of the exchange contract (docs/model.md 10, class C): on [t_k, t_k+1] the road is
/// the cubic Hermite interpolant of (u, ud) at both ends, ud its derivative, and the steering angle
/// is linear between delta_k and delta_k+1. The ends are reproduced exactly: at t_k the inputs are
/// sample k, at t_k+1 sample k+1, bit for bit.
class ExchangeInputs final : public InputSource {
 public:
  /// Sets the interval [t_k, t_k1] (t_k < t_k1) and its end samples.
  void SetInterval(double t_k, double t_k1, const InputSample& at_k, const InputSample& at_k1);
  void Evaluate(double t, Inputs* out) const override;

 private:
  double t_k_ = 0.0;
  double t_k1_ = 1.0;
  InputSample a_;
  InputSample b_;
};

}  // namespace roadrig::plant
