#pragma once
// ISO 8608 random road by harmonic superposition (docs/model.md 8.3, D22), with the SplitMix64
// generator of docs/model.md Appendix C so that every implementation draws the same phases.

#include <cstdint>
#include <optional>
#include <vector>

#include "road/core/pit.h"

namespace roadrig::road {

/// SplitMix64 (Steele, Lea and Flood 2014), exactly as docs/model.md Appendix C.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : s_(seed) {}
  std::uint64_t Next() {
    std::uint64_t z = (s_ += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  /// Uniform on [0, 1): the top 53 bits.
  double Uniform() { return static_cast<double>(Next() >> 11) * 0x1.0p-53; }

 private:
  std::uint64_t s_;
};

/// Gd(n0) of an ISO 8608 class, the geometric mean of the class limits [m^3] (docs/model.md 8.3):
/// 'A' 16e-6 ... 'H' 262144e-6. nullopt for a letter that is not a class.
std::optional<double> Iso8608Gd0(char road_class);

/// Definition of a random road (docs/model.md 8.3). The normative discretization is 100 log-spaced
/// bands on [0.01, 10] cycles/m.
struct RandomRoadSpec {
  char road_class = 'C';
  std::uint64_t seed = 1;
  int bands = 100;
  double n_min_per_m = 0.01;
  double n_max_per_m = 10.0;
  double n0_per_m = 0.1;  ///< reference spatial frequency of the PSD
  double waviness = 2.0;  ///< w of Gd(n) = Gd(n0) (n/n0)^-w
};

/// One harmonic: spatial frequency [cycles/m], amplitude [m].
struct Band {
  double n_per_m;
  double amplitude_m;
};

/// Two independent tracks (right: wheels 1, 3; left: wheels 2, 4) of one random road.
class RandomRoad {
 public:
  /// Builds the bands and draws the phases: N uniforms for the right track, then N for the left.
  /// `spec.road_class` must be a class (see Iso8608Gd0).
  RandomRoad(const RandomRoadSpec& spec, double speed_mps, double wheelbase_m);

  /// Elevation h(s) [m] and slope h'(s) [-] of a track at distance s.
  double Height(bool left, double s_m) const;
  double Slope(bool left, double s_m) const;
  /// Both at once (one sincos per band): what At uses.
  void HeightAndSlope(bool left, double s_m, double* height_m, double* slope) const;
  /// u and ud of every wheel at t: front at s = V t, rear at s - L; ud = V h'.
  WheelRoad At(double t_s) const;

  const std::vector<Band>& bands() const { return bands_; }
  const std::vector<double>& phases(bool left) const { return left ? left_ : right_; }
  /// sum A_k^2 / 2: the variance of a track [m^2].
  double Variance() const;

 private:
  std::vector<Band> bands_;
  std::vector<double> right_, left_;
  double speed_mps_;
  double wheelbase_m_;
};

}  // namespace roadrig::road
