#include "road/core/pit.h"

#include <limits>

namespace roadrig::road {

double PitProfile(const PitGeometry& pit, double s) {
  const double end_flat = pit.ramp_m + pit.flat_m;
  if (s < 0.0) return 0.0;
  if (s < pit.ramp_m) return -pit.depth_m * s / pit.ramp_m;
  if (s < end_flat) return -pit.depth_m;
  if (s < end_flat + pit.ramp_m) return -pit.depth_m * (1.0 - (s - end_flat) / pit.ramp_m);
  return 0.0;
}

double PitSlope(const PitGeometry& pit, double s) {
  const double end_flat = pit.ramp_m + pit.flat_m;
  if (s < 0.0) return 0.0;
  if (s < pit.ramp_m) return -pit.depth_m / pit.ramp_m;
  if (s < end_flat) return 0.0;
  if (s < end_flat + pit.ramp_m) return pit.depth_m / pit.ramp_m;
  return 0.0;
}

WheelRoad EvaluatePitRoad(const PitRoad& road, double t) {
  WheelRoad out;
  double u_front = 0.0, ud_front = 0.0, u_rear = 0.0, ud_rear = 0.0;
  if (road.time_literal) {
    // The profile in time: U(t - t_p), the rear delayed by L/V.
    const double tau = t - road.entry_time_s;
    const double tau_rear = tau - road.wheelbase_m / road.speed_mps;
    u_front = PitProfile(road.geometry, tau);
    ud_front = PitSlope(road.geometry, tau);
    u_rear = PitProfile(road.geometry, tau_rear);
    ud_rear = PitSlope(road.geometry, tau_rear);
  } else {
    const double s = road.speed_mps * (t - road.entry_time_s);
    const double s_rear = s - road.wheelbase_m;
    u_front = PitProfile(road.geometry, s);
    ud_front = road.speed_mps * PitSlope(road.geometry, s);
    u_rear = PitProfile(road.geometry, s_rear);
    ud_rear = road.speed_mps * PitSlope(road.geometry, s_rear);
  }
  const bool right = road.side != PitSide::kLeft;
  const bool left = road.side != PitSide::kRight;
  if (right) {
    out.u_m[0] = u_front;
    out.ud_m_per_s[0] = ud_front;
    out.u_m[2] = u_rear;
    out.ud_m_per_s[2] = ud_rear;
  }
  if (left) {
    out.u_m[1] = u_front;
    out.ud_m_per_s[1] = ud_front;
    out.u_m[3] = u_rear;
    out.ud_m_per_s[3] = ud_rear;
  }
  return out;
}

double NextPitBreakpoint(const PitRoad& road, double t) {
  const PitGeometry& g = road.geometry;
  const double points[] = {0.0, g.ramp_m, g.ramp_m + g.flat_m, 2.0 * g.ramp_m + g.flat_m};
  double next = std::numeric_limits<double>::infinity();
  if (!(road.speed_mps > 0.0)) return next;
  for (const double offset : {0.0, road.wheelbase_m}) {
    for (const double s : points) {
      const double tb = road.time_literal ? road.entry_time_s + s + offset / road.speed_mps
                                          : road.entry_time_s + (s + offset) / road.speed_mps;
      if (tb > t && tb < next) next = tb;
    }
  }
  return next;
}

}  // namespace roadrig::road
