#include "road/core/random_road.h"

#include <cmath>
#include <numbers>

namespace roadrig::road {

std::optional<double> Iso8608Gd0(char road_class) {
  if (road_class < 'A' || road_class > 'H') return std::nullopt;
  // 16e-6 m^3 for class A, a factor of 4 per class (docs/model.md 8.3).
  return 16e-6 * std::pow(4.0, road_class - 'A');
}

RandomRoad::RandomRoad(const RandomRoadSpec& spec, double speed_mps, double wheelbase_m)
    : speed_mps_(speed_mps), wheelbase_m_(wheelbase_m) {
  const double gd0 = Iso8608Gd0(spec.road_class).value_or(0.0);
  const double q = std::pow(spec.n_max_per_m / spec.n_min_per_m, 1.0 / spec.bands);
  bands_.reserve(static_cast<std::size_t>(spec.bands));
  for (int k = 1; k <= spec.bands; ++k) {
    const double lo = spec.n_min_per_m * std::pow(q, k - 1);
    const double hi = spec.n_min_per_m * std::pow(q, k);
    const double n = std::sqrt(lo * hi);
    const double gd = gd0 * std::pow(n / spec.n0_per_m, -spec.waviness);
    bands_.push_back({n, std::sqrt(2.0 * gd * (hi - lo))});
  }
  SplitMix64 rng(spec.seed);
  for (auto* track : {&right_, &left_}) {
    track->reserve(bands_.size());
    for (std::size_t k = 0; k < bands_.size(); ++k) {
      track->push_back(2.0 * std::numbers::pi * (rng.Uniform() - 0.5));
    }
  }
}

double RandomRoad::Height(bool left, double s) const {
  const std::vector<double>& phase = left ? left_ : right_;
  double h = 0.0;
  for (std::size_t k = 0; k < bands_.size(); ++k) {
    const double omega = 2.0 * std::numbers::pi * bands_[k].n_per_m;
    h += bands_[k].amplitude_m * std::sin(omega * s + phase[k]);
  }
  return h;
}

double RandomRoad::Slope(bool left, double s) const {
  const std::vector<double>& phase = left ? left_ : right_;
  double slope = 0.0;
  for (std::size_t k = 0; k < bands_.size(); ++k) {
    const double omega = 2.0 * std::numbers::pi * bands_[k].n_per_m;
    slope += bands_[k].amplitude_m * omega * std::cos(omega * s + phase[k]);
  }
  return slope;
}

void RandomRoad::HeightAndSlope(bool left, double s, double* height, double* slope) const {
  const std::vector<double>& phase = left ? left_ : right_;
  double h = 0.0, d = 0.0;
  for (std::size_t k = 0; k < bands_.size(); ++k) {
    const double omega = 2.0 * std::numbers::pi * bands_[k].n_per_m;
    double sin_arg = 0.0, cos_arg = 1.0;
    ::sincos(omega * s + phase[k], &sin_arg, &cos_arg);  // the same argument as Height, Slope
    h += bands_[k].amplitude_m * sin_arg;
    d += bands_[k].amplitude_m * omega * cos_arg;
  }
  *height = h;
  *slope = d;
}

WheelRoad RandomRoad::At(double t) const {
  const double s = speed_mps_ * t;
  const double s_rear = s - wheelbase_m_;
  WheelRoad out;
  const double where[4] = {s, s, s_rear, s_rear};
  for (int i = 0; i < 4; ++i) {
    double slope = 0.0;
    HeightAndSlope(i % 2 == 1, where[i], &out.u_m[i], &slope);
    out.ud_m_per_s[i] = speed_mps_ * slope;
  }
  return out;
}

double RandomRoad::Variance() const {
  double v = 0.0;
  for (const Band& b : bands_) v += b.amplitude_m * b.amplitude_m / 2.0;
  return v;
}

}  // namespace roadrig::road
