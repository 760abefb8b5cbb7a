#pragma once
// A measured road profile (distance, left and right elevation), interpolated by C1 cubic Hermite
// so that ud is exactly the time derivative of u (docs/model.md 8: ud is never a finite difference
// of the samples taken by the plant).

#include <string>
#include <vector>

#include "road/core/pit.h"

namespace roadrig::road {

/// Samples of a measured profile: strictly increasing distance [m], elevations [m].
struct ProfileSamples {
  std::vector<double> s_m;
  std::vector<double> left_m;
  std::vector<double> right_m;
};

/// Checks the samples: at least two, finite, distance strictly increasing, equal lengths.
/// Returns an empty string when usable, else the reason (with the 1-based sample index).
std::string CheckProfile(const ProfileSamples& samples);

/// The interpolated profile under a vehicle at constant speed: front wheels at s = V t + s0,
/// rear wheels at s - L. Beyond the first and last sample the road holds the end elevation.
class ProfileRoad {
 public:
  /// `samples` must pass CheckProfile.
  ProfileRoad(ProfileSamples samples, double speed_mps, double wheelbase_m, double start_m);
  /// Elevation and slope of one track at distance s.
  void HeightAndSlope(bool left, double s_m, double* height_m, double* slope) const;
  WheelRoad At(double t_s) const;
  double length_m() const { return samples_.s_m.back() - samples_.s_m.front(); }

 private:
  ProfileSamples samples_;
  std::vector<double> slope_left_, slope_right_;  // knot slopes dh/ds
  double speed_mps_;
  double wheelbase_m_;
  double start_m_;
};

}  // namespace roadrig::road
