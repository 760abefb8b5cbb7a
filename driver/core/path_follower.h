#pragma once
// Closed-loop driver: a pure-pursuit path follower with understeer feed-forward, and the ISO
// 3888-1 double-lane-change track of docs/model.md 8.4 as its built-in path. Pure functions.

#include <string>
#include <vector>

namespace roadrig::driver {

/// A target path as lateral position Y(X) in the earth frame [m], X strictly increasing.
struct Path {
  std::vector<double> x_m;
  std::vector<double> y_m;
};
/// Checks a path: two points or more, finite, X strictly increasing. Empty when usable.
std::string CheckPath(const Path& path);
/// Y at X, linear between the points, held beyond the ends.
double PathY(const Path& path, double x_m);

/// One gated section of a track: the vehicle must stay between y_min and y_max while any part of
/// it is between x_begin and x_end.
struct LaneGate {
  double x_begin_m;
  double x_end_m;
  double y_centre_m;
  double width_m;
};

/// A track: its gates and its target path (through the lane centres).
struct Track {
  std::vector<LaneGate> gates;
  Path centre_path;
  double length_m = 0.0;
};

/// The ISO 3888-1 double lane change of docs/model.md 8.4 for a vehicle of width b: sections of
/// 15 / 30 / 25 / 25 / 15 / 15 m, lane widths 1.1 b + 0.25 (section 1), 1.2 b + 0.25 (section 3),
/// 1.3 b + 0.25 (sections 5 and 6), the lane of section 3 offset by 3.5 m to the left
/// (centre to centre). The target path runs through the lane centres and is joined by
/// half-cosine transitions filling the 30 m and 25 m sections. Starts at X = 0.
Track Iso3888Track(double vehicle_width_m);

/// The rectangle a vehicle occupies, relative to O: from rear_m behind to front_m ahead, and
/// half_width_m to each side.
struct Footprint {
  double front_m;
  double rear_m;
  double half_width_m;
};

/// How far [m] the footprint at (X, Y, psi) reaches outside the gates it is in: positive outside,
/// negative (the margin) inside, -inf in no gate. Corners are checked, which is exact for the
/// straight lanes of a track.
double GateViolation(const Track& track, const Footprint& footprint, double x_m, double y_m,
                     double psi_rad);

/// What the driver sees of the vehicle: position and heading of O in the earth frame.
struct VehicleObservation {
  double x_m = 0.0;
  double y_m = 0.0;
  double psi_rad = 0.0;
};

/// Tuning of the path follower.
struct PathFollowerParams {
  double speed_mps = 0.0;             ///< the (constant) forward speed
  double preview_s = 0.0;             ///< the path's curvature is taken V*preview ahead
  double bandwidth_rad_per_s = 0.0;   ///< natural frequency of the lateral-error loop
  double damping = 0.0;               ///< damping ratio of the lateral-error loop
  double wheelbase_m = 0.0;           ///< L of the bicycle model
  double understeer_rad_per_g = 0.0;  ///< K_us of the bicycle model (docs/model.md 3.2)
  double g_m_per_s2 = 9.81;
  double max_delta_rad = 0.0;  ///< road-wheel angle limit (> 0)
};

/// Curvature of the path at X [1/m], from its slope and second derivative (central differences
/// over 0.5 m of the sampled path).
double PathCurvature(const Path& path, double x_m);

/// Road-wheel angle [rad]: a preview driver. The curvature it asks for is the path's curvature
/// V*preview ahead (feed-forward, which makes up for the lag of the yaw response) plus a
/// second-order correction of the lateral and heading errors,
///   kappa = kappa_path(X + V tp) + (w^2/V^2) e_y + (2 zeta w / V) e_psi,
/// turned into a steer angle by the bicycle model's steady-state gain L + K_us V^2/g.
double PathFollowerCommand(const PathFollowerParams& params, const Path& path,
                           const VehicleObservation& vehicle);

}  // namespace roadrig::driver
