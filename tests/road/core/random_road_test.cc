// docs/model.md 11.8: SplitMix64 vectors, the ISO 8608 class C road (bands, phases, heights,
// variance); and the measured-profile interpolation.

#include "road/core/random_road.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "road/core/profile_road.h"

namespace roadrig::road {
namespace {

TEST(SplitMix64, TestVectorsOfModel11_8) {
  SplitMix64 zero(0);
  EXPECT_EQ(zero.Next(), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(zero.Next(), 0x6e789e6aa1b965f4ULL);
  EXPECT_EQ(zero.Next(), 0x06c45d188009454fULL);
  SplitMix64 one(1);
  EXPECT_EQ(one.Uniform(), 0.5665615751722809);
  EXPECT_EQ(one.Uniform(), 0.7457817572627011);
  EXPECT_EQ(one.Uniform(), 0.9710027535867962);
}

TEST(Iso8608, ClassesAreGeometricMeans) {
  EXPECT_DOUBLE_EQ(*Iso8608Gd0('A'), 16e-6);
  EXPECT_DOUBLE_EQ(*Iso8608Gd0('C'), 256e-6);
  EXPECT_DOUBLE_EQ(*Iso8608Gd0('H'), 262144e-6);
  EXPECT_FALSE(Iso8608Gd0('I').has_value());
  EXPECT_FALSE(Iso8608Gd0('c').has_value());
}

TEST(RandomRoad, ClassCSeed1AsModel11_8) {
  const RandomRoad road(RandomRoadSpec{}, 25.0, 2.8);  // class C, seed 1, N = 100
  ASSERT_EQ(road.bands().size(), 100u);
  EXPECT_NEAR(road.bands()[0].n_per_m, 0.010351422, 5e-10);
  EXPECT_NEAR(road.bands()[0].amplitude_m, 5.845836e-3, 5e-10);
  const double right[3] = {0.418218711, 1.544292326, 2.959397581};
  const double left[3] = {1.483647512, 0.558308056, 1.036769247};
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(road.phases(false)[static_cast<std::size_t>(k)], right[k], 5e-10);
    EXPECT_NEAR(road.phases(true)[static_cast<std::size_t>(k)], left[k], 5e-10);
  }
  const double s[4] = {0, 10, 25, 100};
  const double h[4] = {0.021036256, 0.034159932, 0.011144553, -0.001435958};
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(road.Height(false, s[i]), h[i], 5e-10) << s[i];
  // sum A^2/2 equals the PSD integral Gd(n0) n0^2 (1/n_min - 1/n_max) exactly (docs/model.md 8.3).
  EXPECT_NEAR(road.Variance(), 256e-6 * 0.01 * (100.0 - 0.1), 1e-15);
  EXPECT_NEAR(road.Variance(), 2.55744e-4, 5e-10);
}

TEST(RandomRoad, SampleVarianceOver10kmWithinOnePercent) {
  const RandomRoad road(RandomRoadSpec{}, 25.0, 2.8);
  double sum = 0.0, sum2 = 0.0;
  const int n = 100000;  // every 0.1 m over 10 km
  for (int i = 0; i < n; ++i) {
    const double h = road.Height(false, 0.1 * i);
    sum += h;
    sum2 += h * h;
  }
  const double variance = sum2 / n - (sum / n) * (sum / n);
  EXPECT_NEAR(variance / 2.546e-4, 1.0, 0.01);  // docs/model.md 11.8: 2.546e-4
  EXPECT_NEAR(variance / road.Variance(), 1.0, 0.01);
}

TEST(RandomRoad, SlopeIsTheDerivativeAndTheRearFollowsByTheWheelbase) {
  const RandomRoad road(RandomRoadSpec{}, 25.0, 2.8);
  for (const double s : {3.0, 17.5, 40.0}) {
    const double e = 1e-6;
    EXPECT_NEAR(road.Slope(true, s),
                (road.Height(true, s + e) - road.Height(true, s - e)) / (2 * e), 1e-6);
    double h = 0.0, d = 0.0;
    road.HeightAndSlope(true, s, &h, &d);
    EXPECT_NEAR(h, road.Height(true, s), 1e-15);
    EXPECT_NEAR(d, road.Slope(true, s), 1e-12);
  }
  const WheelRoad at = road.At(1.0);
  EXPECT_NEAR(at.u_m[0], road.Height(false, 25.0), 1e-15);
  EXPECT_NEAR(at.u_m[3], road.Height(true, 25.0 - 2.8), 1e-15);
  EXPECT_NEAR(at.ud_m_per_s[1], 25.0 * road.Slope(true, 25.0), 1e-12);
  EXPECT_NE(at.u_m[0], at.u_m[1]);  // independent tracks
}

TEST(ProfileRoad, HermiteInterpolationIsConsistent) {
  // A parabola on uneven spacing: reproduced, and ud is the time derivative of u.
  ProfileSamples p;
  for (const double s : {0.0, 0.7, 1.5, 2.0, 3.1, 4.0, 6.0}) {
    p.s_m.push_back(s);
    p.left_m.push_back(0.01 * s * s);
    p.right_m.push_back(-0.02 * s);
  }
  ASSERT_EQ(CheckProfile(p), "");
  const ProfileRoad road(p, 10.0, 1.0, 0.0);
  double h = 0.0, d = 0.0;
  road.HeightAndSlope(true, 2.5, &h, &d);
  // Between interior knots the three-point slopes are exact for a parabola, so the cubic
  // Hermite reproduces it to rounding.
  EXPECT_NEAR(h, 0.01 * 2.5 * 2.5, 1e-15);
  EXPECT_NEAR(d, 0.02 * 2.5, 1e-14);
  road.HeightAndSlope(false, 2.5, &h, &d);
  EXPECT_NEAR(h, -0.05, 1e-15);  // a straight line is exact
  EXPECT_NEAR(d, -0.02, 1e-15);
  // ud is the derivative of u in time: V dh/ds.
  const double t = 0.25, e = 1e-7;
  const WheelRoad a = road.At(t), b = road.At(t + e), c = road.At(t - e);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(a.ud_m_per_s[i], (b.u_m[i] - c.u_m[i]) / (2 * e), 1e-6);
  // Beyond the ends: held.
  road.HeightAndSlope(true, 10.0, &h, &d);
  EXPECT_EQ(h, 0.36);
  EXPECT_EQ(d, 0.0);
}

TEST(ProfileRoad, BadSamplesAreNamed) {
  EXPECT_NE(CheckProfile({{0.0}, {0.0}, {0.0}}), "");
  EXPECT_NE(CheckProfile({{0.0, 1.0, 1.0}, {0, 0, 0}, {0, 0, 0}}).find("sample 3"),
            std::string::npos);
  EXPECT_NE(CheckProfile({{0.0, 1.0}, {0, std::numeric_limits<double>::quiet_NaN()}, {0, 0}})
                .find("not finite"),
            std::string::npos);
}

}  // namespace
}  // namespace roadrig::road
