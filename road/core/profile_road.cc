#include "road/core/profile_road.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace roadrig::road {

namespace {

// Knot slopes: the weighted three-point derivative inside (exact for parabolas on uneven
// spacing), one-sided at the ends.
std::vector<double> KnotSlopes(const std::vector<double>& s, const std::vector<double>& h) {
  const std::size_t n = s.size();
  std::vector<double> m(n, 0.0);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double secant = (h[i + 1] - h[i]) / (s[i + 1] - s[i]);
    if (i == 0) m[0] = secant;
    if (i + 1 == n - 1) m[n - 1] = secant;
  }
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double d0 = s[i] - s[i - 1], d1 = s[i + 1] - s[i];
    const double g0 = (h[i] - h[i - 1]) / d0, g1 = (h[i + 1] - h[i]) / d1;
    m[i] = (g0 * d1 + g1 * d0) / (d0 + d1);
  }
  return m;
}

}  // namespace

std::string CheckProfile(const ProfileSamples& p) {
  if (p.s_m.size() < 2) return "a profile needs at least two samples";
  if (p.left_m.size() != p.s_m.size() || p.right_m.size() != p.s_m.size()) {
    return "distance, left and right columns differ in length";
  }
  for (std::size_t i = 0; i < p.s_m.size(); ++i) {
    if (!std::isfinite(p.s_m[i]) || !std::isfinite(p.left_m[i]) || !std::isfinite(p.right_m[i])) {
      return "sample " + std::to_string(i + 1) + " is not finite";
    }
    if (i > 0 && !(p.s_m[i] > p.s_m[i - 1])) {
      return "sample " + std::to_string(i + 1) + ": distance must increase strictly";
    }
  }
  return {};
}

ProfileRoad::ProfileRoad(ProfileSamples samples, double speed_mps, double wheelbase_m,
                         double start_m)
    : samples_(std::move(samples)),
      slope_left_(KnotSlopes(samples_.s_m, samples_.left_m)),
      slope_right_(KnotSlopes(samples_.s_m, samples_.right_m)),
      speed_mps_(speed_mps),
      wheelbase_m_(wheelbase_m),
      start_m_(start_m) {}

void ProfileRoad::HeightAndSlope(bool left, double s, double* height, double* slope) const {
  const std::vector<double>& x = samples_.s_m;
  const std::vector<double>& h = left ? samples_.left_m : samples_.right_m;
  const std::vector<double>& m = left ? slope_left_ : slope_right_;
  if (s <= x.front()) {
    *height = h.front();
    *slope = 0.0;
    return;
  }
  if (s >= x.back()) {
    *height = h.back();
    *slope = 0.0;
    return;
  }
  const auto upper = std::upper_bound(x.begin(), x.end(), s);
  const auto i = static_cast<std::size_t>(upper - x.begin()) - 1;
  const double d = x[i + 1] - x[i];
  const double tau = (s - x[i]) / d;
  const double tau2 = tau * tau, tau3 = tau2 * tau;
  *height = (2 * tau3 - 3 * tau2 + 1) * h[i] + (tau3 - 2 * tau2 + tau) * d * m[i] +
            (-2 * tau3 + 3 * tau2) * h[i + 1] + (tau3 - tau2) * d * m[i + 1];
  *slope = ((6 * tau2 - 6 * tau) * (h[i] - h[i + 1])) / d + (3 * tau2 - 4 * tau + 1) * m[i] +
           (3 * tau2 - 2 * tau) * m[i + 1];
}

WheelRoad ProfileRoad::At(double t) const {
  const double s = start_m_ + speed_mps_ * t;
  const double where[4] = {s, s, s - wheelbase_m_, s - wheelbase_m_};
  WheelRoad out;
  for (int i = 0; i < 4; ++i) {
    double slope = 0.0;
    HeightAndSlope(i % 2 == 1, where[i], &out.u_m[i], &slope);
    out.ud_m_per_s[i] = speed_mps_ * slope;
  }
  return out;
}

}  // namespace roadrig::road
