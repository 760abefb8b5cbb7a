#include "driver/core/steering.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "driver/core/table.h"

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
  return CheckTable(p.t_s, p.delta_rad, "sample", "time");
}

double TraceSteerAngle(const TraceSteer& p, double t) { return Interpolate(p.t_s, p.delta_rad, t); }

double NextBreakpoint(const TraceSteer& p, double t) {
  const auto upper = std::upper_bound(p.t_s.begin(), p.t_s.end(), t);
  return upper == p.t_s.end() ? kInf : *upper;
}

}  // namespace roadrig::driver
