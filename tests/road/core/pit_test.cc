// docs/model.md 8.2 and 11.8: the pit profile, its slopes, and the pit under the wheels.

#include "road/core/pit.h"

#include <gtest/gtest.h>

namespace roadrig::road {
namespace {

const PitGeometry kPit{0.05, 1.5, 4.5};

TEST(PitProfile, ValuesOfModel11_8) {
  EXPECT_EQ(PitProfile(kPit, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(PitProfile(kPit, 0.75), -0.025);
  EXPECT_DOUBLE_EQ(PitProfile(kPit, 1.5), -0.05);
  EXPECT_DOUBLE_EQ(PitProfile(kPit, 3.0), -0.05);
  EXPECT_DOUBLE_EQ(PitProfile(kPit, 6.0), -0.05);
  EXPECT_DOUBLE_EQ(PitProfile(kPit, 6.75), -0.025);
  EXPECT_EQ(PitProfile(kPit, 7.5), 0.0);
  EXPECT_EQ(PitProfile(kPit, -1.0), 0.0);
  EXPECT_EQ(PitProfile(kPit, 100.0), 0.0);
}

TEST(PitProfile, SlopesOnPiecesClosedOnTheLeft) {
  EXPECT_EQ(PitSlope(kPit, -1e-9), 0.0);
  EXPECT_DOUBLE_EQ(PitSlope(kPit, 0.0), -1.0 / 30.0);
  EXPECT_DOUBLE_EQ(PitSlope(kPit, 1.4999), -1.0 / 30.0);
  EXPECT_EQ(PitSlope(kPit, 1.5), 0.0);
  EXPECT_EQ(PitSlope(kPit, 5.9999), 0.0);
  EXPECT_DOUBLE_EQ(PitSlope(kPit, 6.0), 1.0 / 30.0);
  EXPECT_EQ(PitSlope(kPit, 7.5), 0.0);
  // The slope is the derivative of the profile inside each piece.
  for (const double s : {0.3, 1.0, 2.0, 6.2, 7.0}) {
    const double h = 1e-6;
    EXPECT_NEAR((PitProfile(kPit, s + h) - PitProfile(kPit, s - h)) / (2 * h), PitSlope(kPit, s),
                1e-9);
  }
}

TEST(PitRoad, RightWheelsOnlyRearDelayedByTheWheelbase) {
  const PitRoad road{kPit, PitSide::kRight, 0.50037, 15.0, 2.8};
  // Front wheel 1.0 m into the pit, rear still 1.8 m before it.
  const double t = 0.50037 + 1.0 / 15.0;
  const WheelRoad r = EvaluatePitRoad(road, t);
  EXPECT_NEAR(r.u_m[0], -0.05 / 1.5, 1e-12);
  EXPECT_NEAR(r.ud_m_per_s[0], -15.0 * 0.05 / 1.5, 1e-12);
  EXPECT_EQ(r.u_m[1], 0.0);
  EXPECT_EQ(r.u_m[2], 0.0);
  EXPECT_EQ(r.u_m[3], 0.0);
  const WheelRoad rear = EvaluatePitRoad(road, 0.50037 + (2.8 + 3.0) / 15.0);
  EXPECT_NEAR(rear.u_m[2], -0.05, 1e-12);
  EXPECT_EQ(rear.ud_m_per_s[2], 0.0);
  EXPECT_EQ(rear.u_m[3], 0.0);
}

TEST(PitRoad, SidesAndBreakpoints) {
  const PitRoad left{kPit, PitSide::kLeft, 0.5, 15.0, 2.8};
  const WheelRoad r = EvaluatePitRoad(left, 0.5 + 3.0 / 15.0);
  EXPECT_EQ(r.u_m[0], 0.0);
  EXPECT_DOUBLE_EQ(r.u_m[1], -0.05);
  const PitRoad both{kPit, PitSide::kBoth, 0.5, 15.0, 2.8};
  const WheelRoad rb = EvaluatePitRoad(both, 0.5 + 3.0 / 15.0);
  EXPECT_EQ(rb.u_m[0], rb.u_m[1]);
  // Eight slope changes: 4 front, 4 rear (docs/model.md 8.2).
  int count = 0;
  for (double t = 0.0; t < 10.0; t = NextPitBreakpoint(both, t)) ++count;
  EXPECT_EQ(count - 1, 8);
  EXPECT_DOUBLE_EQ(NextPitBreakpoint(both, 0.0), 0.5);
  EXPECT_DOUBLE_EQ(NextPitBreakpoint(both, 0.5), 0.5 + 1.5 / 15.0);
}

}  // namespace
}  // namespace roadrig::road
