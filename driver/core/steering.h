#pragma once
// Open-loop steering profiles of docs/model.md 8.4: road-wheel angle delta(t) [rad], left positive.
// Pure functions of time.

#include <string>
#include <vector>

namespace roadrig::driver {

/// Step steer (ISO 7401 style): a linear ramp from 0 to delta0 on [t0, t0 + ramp], then held.
struct StepSteer {
  double delta0_rad = 0.0;
  double t0_s = 0.0;
  double ramp_s = 0.0;
};
double StepSteerAngle(const StepSteer& p, double t_s);
/// The next ramp corner after t, or +inf.
double NextBreakpoint(const StepSteer& p, double t_s);

/// One full period of a sine (ISO 7401 single lane change): amplitude sin(2 pi (t - t0)/period)
/// on [t0, t0 + period], 0 elsewhere.
struct SineSteer {
  double amplitude_rad = 0.0;
  double t0_s = 0.0;
  double period_s = 0.0;
};
double SineSteerAngle(const SineSteer& p, double t_s);
double NextBreakpoint(const SineSteer& p, double t_s);

/// Double lane change (open loop): the sine, a hold, then the mirrored sine:
/// delta(t) = S(t - t0) - S(t - t0 - period - hold).
struct DoubleSineSteer {
  SineSteer sine;
  double hold_s = 0.0;
};
double DoubleSineSteerAngle(const DoubleSineSteer& p, double t_s);
double NextBreakpoint(const DoubleSineSteer& p, double t_s);

/// A steering trace (t, delta) from a file: linear between samples, held before the first and
/// after the last. Times strictly increasing.
struct TraceSteer {
  std::vector<double> t_s;
  std::vector<double> delta_rad;
};
/// Checks a trace: two samples or more, finite, times strictly increasing. Empty when usable.
std::string CheckTrace(const TraceSteer& p);
double TraceSteerAngle(const TraceSteer& p, double t_s);
/// The next sample time after t (every sample is a kink), or +inf.
double NextBreakpoint(const TraceSteer& p, double t_s);

}  // namespace roadrig::driver
