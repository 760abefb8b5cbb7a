// docs/model.md 8.4: steering profiles.

#include "driver/core/steering.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace roadrig::driver {
namespace {

TEST(StepSteer, RampThenHold) {
  const StepSteer p{0.02, 0.5, 0.15};
  EXPECT_EQ(StepSteerAngle(p, 0.0), 0.0);
  EXPECT_EQ(StepSteerAngle(p, 0.5), 0.0);
  EXPECT_DOUBLE_EQ(StepSteerAngle(p, 0.575), 0.01);
  EXPECT_EQ(StepSteerAngle(p, 0.65), 0.02);
  EXPECT_EQ(StepSteerAngle(p, 5.0), 0.02);
  EXPECT_DOUBLE_EQ(NextBreakpoint(p, 0.0), 0.5);
  EXPECT_DOUBLE_EQ(NextBreakpoint(p, 0.5), 0.65);
  EXPECT_TRUE(std::isinf(NextBreakpoint(p, 0.65)));
}

TEST(SineSteer, OnePeriod) {
  const SineSteer p{0.035, 0.5, 2.0};
  EXPECT_EQ(SineSteerAngle(p, 0.4), 0.0);
  EXPECT_DOUBLE_EQ(SineSteerAngle(p, 1.0), 0.035);
  EXPECT_DOUBLE_EQ(SineSteerAngle(p, 2.0), -0.035);
  EXPECT_NEAR(SineSteerAngle(p, 2.5), 0.0, 1e-17);
  EXPECT_EQ(SineSteerAngle(p, 2.6), 0.0);
}

TEST(DoubleSineSteer, SineHoldMirroredSine) {
  const DoubleSineSteer p{{0.035, 0.5, 2.0}, 1.0};
  EXPECT_DOUBLE_EQ(DoubleSineSteerAngle(p, 1.0), 0.035);
  EXPECT_NEAR(DoubleSineSteerAngle(p, 3.0), 0.0, 1e-17);   // the hold
  EXPECT_DOUBLE_EQ(DoubleSineSteerAngle(p, 4.0), -0.035);  // mirrored: starts to the right
  EXPECT_DOUBLE_EQ(DoubleSineSteerAngle(p, 5.0), 0.035);
  EXPECT_EQ(DoubleSineSteerAngle(p, 6.0), 0.0);
  EXPECT_DOUBLE_EQ(NextBreakpoint(p, 2.5), 3.5);
}

}  // namespace
}  // namespace roadrig::driver

namespace roadrig::driver {
namespace {

TEST(TraceSteer, LinearBetweenSamplesHeldOutside) {
  const TraceSteer p{{0.0, 1.0, 3.0}, {0.0, 0.1, -0.1}};
  ASSERT_EQ(CheckTrace(p), "");
  EXPECT_EQ(TraceSteerAngle(p, -1.0), 0.0);
  EXPECT_DOUBLE_EQ(TraceSteerAngle(p, 0.5), 0.05);
  EXPECT_DOUBLE_EQ(TraceSteerAngle(p, 2.0), 0.0);
  EXPECT_EQ(TraceSteerAngle(p, 9.0), -0.1);
  EXPECT_EQ(NextBreakpoint(p, 0.5), 1.0);
  EXPECT_TRUE(std::isinf(NextBreakpoint(p, 3.0)));
  EXPECT_NE(CheckTrace({{0.0, 0.0}, {0.0, 1.0}}).find("increase"), std::string::npos);
}

}  // namespace
}  // namespace roadrig::driver
