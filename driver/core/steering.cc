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

std::string CheckTrace(const TraceSteer& p) {
  if (p.t_s.size() < 2) return "a steering trace needs at least two samples";
  if (p.delta_rad.size() != p.t_s.size()) return "time and angle columns differ in length";
  for (std::size_t i = 0; i < p.t_s.size(); ++i) {
    if (!std::isfinite(p.t_s[i]) || !std::isfinite(p.delta_rad[i])) {
      return "sample " + std::to_string(i + 1) + " is not finite";
    }
    if (i > 0 && !(p.t_s[i] > p.t_s[i - 1])) {
      return "sample " + std::to_string(i + 1) + ": time must increase strictly";
    }
  }
  return {};
}

double TraceSteerAngle(const TraceSteer& p, double t) {
  if (t <= p.t_s.front()) return p.delta_rad.front();
  if (t >= p.t_s.back()) return p.delta_rad.back();
  const auto upper = std::upper_bound(p.t_s.begin(), p.t_s.end(), t);
  const auto i = static_cast<std::size_t>(upper - p.t_s.begin()) - 1;
  const double w = (t - p.t_s[i]) / (p.t_s[i + 1] - p.t_s[i]);
  return (1.0 - w) * p.delta_rad[i] + w * p.delta_rad[i + 1];
}

double NextBreakpoint(const TraceSteer& p, double t) {
  const auto upper = std::upper_bound(p.t_s.begin(), p.t_s.end(), t);
  return upper == p.t_s.end() ? kInf : *upper;
}

}  // namespace roadrig::driver
