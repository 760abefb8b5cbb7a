#pragma once
// Scalar metrics of docs/model.md 9, accumulated over every observed integration step.

#include <cstdint>

#include "state.h"

namespace roadrig::plant {

/// The section-9 metrics, named after the paper, in display units (deg, deg/s, m/s^2, m/s, m, N).
struct Metrics {
  double max_roll_deg = 0.0;            ///< max |phi|
  double max_pitch_deg = 0.0;           ///< max |theta|
  double yaw_end_deg = 0.0;             ///< psi(T_end)
  double max_abs_yaw_deg = 0.0;         ///< max |psi|
  double max_yaw_rate_deg_per_s = 0.0;  ///< max |r|
  double max_ay_m_per_s2 = 0.0;         ///< max |a_y|
  double max_az_m_per_s2 = 0.0;         ///< max |a_z|
  double max_v_m_per_s = 0.0;           ///< max |v| (lateral speed)
  double max_abs_y_m = 0.0;             ///< max |Y| (vehicle deviation)
  double y_end_m = 0.0;                 ///< Y(T_end)
  double min_fz_n = 0.0;                ///< min over t and i of Fz_i (lift-off indicator)
  std::int64_t samples = 0;             ///< number of observed steps
};

/// Accumulates Metrics from (state, outputs) samples in time order. Real-time safe.
class MetricsAccumulator {
 public:
  /// Adds the sample of one observed step. The last sample added is taken as T_end.
  void Add(const StateVector& x, const Outputs& y);
  /// The metrics of all samples so far (zeros before the first sample).
  Metrics metrics() const;

 private:
  double max_roll_ = 0.0, max_pitch_ = 0.0, yaw_end_ = 0.0, max_abs_yaw_ = 0.0;
  double max_yaw_rate_ = 0.0, max_ay_ = 0.0, max_az_ = 0.0, max_v_ = 0.0;
  double max_abs_y_ = 0.0, y_end_ = 0.0, min_fz_ = 0.0;
  std::int64_t samples_ = 0;
};

}  // namespace roadrig::plant
