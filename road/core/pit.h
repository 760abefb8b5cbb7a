#pragma once
// Pit (depression) road input of docs/model.md 8.2 (D21): a pure function of time.

#include <array>

namespace roadrig::road {

/// Road elevation u_i [m] and its time derivative ud_i [m/s] under the four wheels, in the order
/// of docs/model.md 2.2 (FR, FL, RR, RL).
struct WheelRoad {
  std::array<double, 4> u_m{};
  std::array<double, 4> ud_m_per_s{};
};

/// Pit geometry in distance (docs/model.md 8.2): depth H, ramp length L_r, flat bottom L_f.
struct PitGeometry {
  double depth_m = 0.0;
  double ramp_m = 0.0;
  double flat_m = 0.0;
};

/// Pit profile U(s) [m] at distance s [m] past the pit start. Pieces closed on the left.
double PitProfile(const PitGeometry& pit, double s_m);
/// Slope dU/ds [-] at s, on the same pieces.
double PitSlope(const PitGeometry& pit, double s_m);

/// Which wheels drive through the pit.
enum class PitSide { kRight, kLeft, kBoth };

/// A pit under one side (or both) of a vehicle at constant speed (docs/model.md 8.2).
struct PitRoad {
  PitGeometry geometry;
  PitSide side = PitSide::kRight;
  double entry_time_s = 0.0;  ///< t_p: the front wheels reach the pit start
  double speed_mps = 0.0;     ///< V
  double wheelbase_m = 0.0;   ///< L = lf + lr: the rear wheels follow the front track by L
  /// The time-literal variant of [P-Eq 29] (docs/model.md 8.2): the geometry is read in seconds
  /// (ramp_m as a ramp duration, flat_m as a flat duration), u = U(t - t_p) at every speed, the
  /// rear wheels delayed by L/V. Not used for any reference value.
  bool time_literal = false;
};

/// u and ud of every wheel at time t. s = V (t - t_p) (subtract, then multiply; normative), the
/// rear wheels at s - L. Real-time safe.
WheelRoad EvaluatePitRoad(const PitRoad& road, double t_s);

/// The earliest slope change (a jump of ud) after t, front or rear, or +inf.
double NextPitBreakpoint(const PitRoad& road, double t_s);

}  // namespace roadrig::road
