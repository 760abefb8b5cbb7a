// driver/core path follower alone: the ISO 3888-1 track of docs/model.md 8.4, the gate check, the
// path's curvature and the sign of the command.

#include "driver/core/path_follower.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace roadrig::driver {
namespace {

TEST(Iso3888Track, GeometryOfModel8_4) {
  const double b = 1.70;
  const Track t = Iso3888Track(b);
  EXPECT_DOUBLE_EQ(t.length_m, 125.0);
  ASSERT_EQ(t.gates.size(), 4u);
  EXPECT_DOUBLE_EQ(t.gates[0].x_end_m, 15.0);
  EXPECT_DOUBLE_EQ(t.gates[0].width_m, 1.1 * b + 0.25);
  EXPECT_DOUBLE_EQ(t.gates[1].x_begin_m, 45.0);
  EXPECT_DOUBLE_EQ(t.gates[1].x_end_m, 70.0);
  EXPECT_DOUBLE_EQ(t.gates[1].y_centre_m, 3.5);
  EXPECT_DOUBLE_EQ(t.gates[1].width_m, 1.2 * b + 0.25);
  EXPECT_DOUBLE_EQ(t.gates[2].x_begin_m, 95.0);
  EXPECT_DOUBLE_EQ(t.gates[3].x_end_m, 125.0);
  EXPECT_DOUBLE_EQ(t.gates[3].width_m, 1.3 * b + 0.25);
  // The path runs through the lane centres and back to the original lane.
  EXPECT_EQ(PathY(t.centre_path, 10.0), 0.0);
  EXPECT_DOUBLE_EQ(PathY(t.centre_path, 57.5), 3.5);
  EXPECT_NEAR(PathY(t.centre_path, 30.0), 1.75, 1e-9);  // half way through the first transition
  EXPECT_EQ(PathY(t.centre_path, 110.0), 0.0);
  EXPECT_EQ(CheckPath(t.centre_path), "");
}

TEST(GateViolation, InsideOutsideAndBetweenGates) {
  const Track t = Iso3888Track(1.70);
  const Footprint f{1.3, 1.5, 0.85};
  // Centred in lane 1: the margin is half the lane minus half the car.
  EXPECT_NEAR(GateViolation(t, f, 7.0, 0.0, 0.0), -((1.1 * 1.7 + 0.25) / 2 - 0.85), 1e-12);
  EXPECT_GT(GateViolation(t, f, 7.0, 0.5, 0.0), 0.0);            // too far left
  EXPECT_GT(GateViolation(t, f, 7.0, 0.0, 0.2), 0.0);            // yawed: the corners stick out
  EXPECT_TRUE(std::isinf(GateViolation(t, f, 30.0, 1.5, 0.1)));  // in no gate
  EXPECT_LT(GateViolation(t, f, 57.5, 3.5, 0.0), 0.0);           // centred in lane 3
}

// A circle of `radius` turning left from the origin, sampled every 0.1 m for |x| <= half.
Path Circle(double radius, double half) {
  Path circle;
  const auto n = static_cast<int>(std::lround(2 * half / 0.1));
  for (int i = 0; i <= n; ++i) {
    const double x = -half + 0.1 * i;
    circle.x_m.push_back(x);
    circle.y_m.push_back(radius - std::sqrt(radius * radius - x * x));
  }
  return circle;
}

TEST(PathCurvature, OfACircleAndOfAStraight) {
  const double radius = 50.0;
  const Path circle = Circle(radius, 20.0);
  EXPECT_NEAR(PathCurvature(circle, 0.0), 1.0 / radius, 1e-4);
  EXPECT_NEAR(PathCurvature(Path{{0, 100}, {1, 1}}, 50.0), 0.0, 1e-15);
}

TEST(PathFollower, SteersTowardsThePathAndRespectsTheLimit) {
  const Path straight{{-100.0, 1000.0}, {0.0, 0.0}};
  PathFollowerParams p;
  p.speed_mps = 20.0;
  p.preview_s = 0.15;
  p.bandwidth_rad_per_s = 2.2;
  p.damping = 2.5;
  p.wheelbase_m = 2.8;
  p.understeer_rad_per_g = 0.0059;
  p.max_delta_rad = 0.1;
  EXPECT_EQ(PathFollowerCommand(p, straight, {0.0, 0.0, 0.0}), 0.0);
  EXPECT_GT(PathFollowerCommand(p, straight, {0.0, -0.5, 0.0}), 0.0);   // right of it: steer left
  EXPECT_LT(PathFollowerCommand(p, straight, {0.0, 0.0, 0.05}), 0.0);   // heading left: steer right
  EXPECT_EQ(PathFollowerCommand(p, straight, {0.0, -50.0, 0.0}), 0.1);  // clamped
  // On a circle with no error, the command is the bicycle model's steady-state angle.
  const double radius = 100.0;
  const Path circle = Circle(radius, 50.0);
  const double want = (2.8 + 0.0059 * 400.0 / 9.81) / radius;
  EXPECT_NEAR(PathFollowerCommand(p, circle, {0.0, 0.0, 0.0}), want, 0.02 * want);
}

}  // namespace
}  // namespace roadrig::driver
