#include "driver/core/path_follower.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "driver/core/table.h"

namespace roadrig::driver {

std::string CheckPath(const Path& path) { return CheckTable(path.x_m, path.y_m, "point", "X"); }

double PathY(const Path& path, double x) { return Interpolate(path.x_m, path.y_m, x); }

Track Iso3888Track(double b) {
  // docs/model.md 8.4 (ISO 3888-1): section lengths and lane widths.
  const double offset = 3.5;
  const double s1 = 15, s2 = 30, s3 = 25, s4 = 25, s5 = 15, s6 = 15;
  Track track;
  const double x1 = s1, x2 = x1 + s2, x3 = x2 + s3, x4 = x3 + s4, x5 = x4 + s5, x6 = x5 + s6;
  track.gates = {{0.0, x1, 0.0, 1.1 * b + 0.25},
                 {x2, x3, offset, 1.2 * b + 0.25},
                 {x4, x5, 0.0, 1.3 * b + 0.25},
                 {x5, x6, 0.0, 1.3 * b + 0.25}};
  track.length_m = x6;
  // Target path through the lane centres, half-cosine transitions in sections 2 and 4, sampled
  // every 0.05 m (and extended 200 m straight beyond the end).
  const double dx = 0.05;
  const auto n = static_cast<int>(std::lround(x6 / dx));
  for (int i = 0; i <= n; ++i) {
    const double x = i * dx;
    double y = 0.0;
    if (x >= x1 && x < x2) {
      y = offset * 0.5 * (1.0 - std::cos(std::numbers::pi * (x - x1) / s2));
    } else if (x >= x2 && x < x3) {
      y = offset;
    } else if (x >= x3 && x < x4) {
      y = offset * 0.5 * (1.0 + std::cos(std::numbers::pi * (x - x3) / s4));
    }
    track.centre_path.x_m.push_back(x);
    track.centre_path.y_m.push_back(y);
  }
  track.centre_path.x_m.push_back(x6 + 200.0);
  track.centre_path.y_m.push_back(0.0);
  return track;
}

double GateViolation(const Track& track, const Footprint& f, double x, double y, double psi) {
  const double c = std::cos(psi), s = std::sin(psi);
  const double along[2] = {f.front_m, -f.rear_m};
  const double across[2] = {f.half_width_m, -f.half_width_m};
  double worst = -std::numeric_limits<double>::infinity();
  for (const double a : along) {
    for (const double w : across) {
      const double cx = x + a * c - w * s;
      const double cy = y + a * s + w * c;
      for (const LaneGate& g : track.gates) {
        if (cx < g.x_begin_m || cx > g.x_end_m) continue;
        const double half = g.width_m / 2.0;
        worst = std::max(worst, std::abs(cy - g.y_centre_m) - half);
      }
    }
  }
  return worst;
}

double PathCurvature(const Path& path, double x) {
  const double h = 0.5;
  const double y0 = PathY(path, x - h), y1 = PathY(path, x), y2 = PathY(path, x + h);
  const double slope = (y2 - y0) / (2.0 * h);
  const double second = (y2 - 2.0 * y1 + y0) / (h * h);
  return second / std::pow(1.0 + slope * slope, 1.5);
}

double PathFollowerCommand(const PathFollowerParams& p, const Path& path,
                           const VehicleObservation& v) {
  const double speed = p.speed_mps;
  // Errors of O against the path at its own X: lateral (left positive) and heading.
  const double h = 0.25;
  const double path_heading =
      std::atan((PathY(path, v.x_m + h) - PathY(path, v.x_m - h)) / (2 * h));
  const double e_y = (PathY(path, v.x_m) - v.y_m) * std::cos(path_heading);
  const double e_psi = path_heading - v.psi_rad;
  const double w = p.bandwidth_rad_per_s;
  const double curvature = PathCurvature(path, v.x_m + speed * p.preview_s) +
                           (w * w / (speed * speed)) * e_y + (2.0 * p.damping * w / speed) * e_psi;
  const double gain = p.wheelbase_m + p.understeer_rad_per_g * speed * speed / p.g_m_per_s2;
  return std::clamp(curvature * gain, -p.max_delta_rad, p.max_delta_rad);
}

}  // namespace roadrig::driver
