#include "driver/core/steering.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace roadrig::driver {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double FirstAfter(double t, std::initializer_list<double> points) {
  double next = kInf;
  for (const double p : points) {
    if (p > t && p < next) next = p;
  }
  return next;
}

// S(tau): one sine period on [0, period], 0 elsewhere.
double OnePeriod(const SineSteer& p, double tau) {
  if (tau < 0.0 || tau > p.period_s) return 0.0;
  return p.amplitude_rad * std::sin(2.0 * std::numbers::pi * tau / p.period_s);
}

}  // namespace

double StepSteerAngle(const StepSteer& p, double t) {
  return p.delta0_rad * std::clamp((t - p.t0_s) / p.ramp_s, 0.0, 1.0);
}

double NextBreakpoint(const StepSteer& p, double t) {
  return FirstAfter(t, {p.t0_s, p.t0_s + p.ramp_s});
}

double SineSteerAngle(const SineSteer& p, double t) { return OnePeriod(p, t - p.t0_s); }

double NextBreakpoint(const SineSteer& p, double t) {
  return FirstAfter(t, {p.t0_s, p.t0_s + p.period_s});
}

double DoubleSineSteerAngle(const DoubleSineSteer& p, double t) {
  const double tau = t - p.sine.t0_s;
  return OnePeriod(p.sine, tau) - OnePeriod(p.sine, tau - p.sine.period_s - p.hold_s);
}

double NextBreakpoint(const DoubleSineSteer& p, double t) {
  const double t0 = p.sine.t0_s;
  const double second = t0 + p.sine.period_s + p.hold_s;
  return FirstAfter(t, {t0, t0 + p.sine.period_s, second, second + p.sine.period_s});
}

}  // namespace roadrig::driver
