#include "plant/core/metrics.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace roadrig::plant {

void MetricsAccumulator::Add(const StateVector& x, const Outputs& y) {
  const double min_fz = *std::min_element(y.fz_n.begin(), y.fz_n.end());
  if (samples_ == 0) min_fz_ = min_fz;
  max_roll_ = std::max(max_roll_, std::abs(x[kPhi]));
  max_pitch_ = std::max(max_pitch_, std::abs(x[kTheta]));
  max_abs_yaw_ = std::max(max_abs_yaw_, std::abs(x[kPsi]));
  max_yaw_rate_ = std::max(max_yaw_rate_, std::abs(x[kR]));
  max_ay_ = std::max(max_ay_, std::abs(y.ay));
  max_az_ = std::max(max_az_, std::abs(y.az));
  max_v_ = std::max(max_v_, std::abs(x[kV]));
  max_abs_y_ = std::max(max_abs_y_, std::abs(x[kY]));
  min_fz_ = std::min(min_fz_, min_fz);
  yaw_end_ = x[kPsi];
  y_end_ = x[kY];
  ++samples_;
}

Metrics MetricsAccumulator::metrics() const {
  constexpr double kDeg = 180.0 / std::numbers::pi;
  Metrics m;
  m.max_roll_deg = max_roll_ * kDeg;
  m.max_pitch_deg = max_pitch_ * kDeg;
  m.yaw_end_deg = yaw_end_ * kDeg;
  m.max_abs_yaw_deg = max_abs_yaw_ * kDeg;
  m.max_yaw_rate_deg_per_s = max_yaw_rate_ * kDeg;
  m.max_ay_m_per_s2 = max_ay_;
  m.max_az_m_per_s2 = max_az_;
  m.max_v_m_per_s = max_v_;
  m.max_abs_y_m = max_abs_y_;
  m.y_end_m = y_end_;
  m.min_fz_n = min_fz_;
  m.samples = samples_;
  return m;
}

}  // namespace roadrig::plant
