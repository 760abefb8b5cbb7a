// docs/model.md 11.8: the Calspan tyre table and the properties of its curves.

#include "plant/core/tyre.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "tests/support/test_support.h"

namespace roadrig::plant {
namespace {

using testing::kRadPerDeg;
using testing::ParsePrinted;

struct TyreCase {
  const char* fz;
  double alpha_deg;
  double eps_deg;
  const char* c;
  const char* abar;
  const char* fy;
  const char* mz;
};

// docs/model.md 11.8, baseline coefficients (mu = 0.85, cgam = 1.0, tp0 = 0.03).
const TyreCase kTable[] = {
    {"3000", 2, 0, "29897.306980", "0.409426261", "908.033499", "-20.167926"},
    {"3000", -2, 0, "29897.306980", "-0.409426261", "-908.033499", "20.167926"},
    {"2000", 5, 0, "24146.449503", "1.242670939", "1358.300431", "-12.738604"},
    {"3000", 10, 0, "29897.306980", "2.067334067", "2473.377775", "-4.752112"},
    {"2625.926786", 1, 1, "28080.848780", "0.219598900", "500.980528", "-11.706082"},
    {"3000", 2, -3, "29897.306980", "0.409426261", "750.953867", "-20.167926"},
};

TEST(CalspanTyre, MatchesTheTableOfModel11_8) {
  const TyreParams tyre = testing::PaperParams().tyre;
  for (const TyreCase& row : kTable) {
    SCOPED_TRACE(std::string("Fz ") + row.fz + " alpha " + std::to_string(row.alpha_deg));
    // The row printed as 2625.926786 is the static front load itself: use its exact value (C
    // changes by 5.4 N/rad per N, so the printed rounding of Fz alone would move C by 3e-6).
    const double fz = std::string(row.fz) == "2625.926786"
                          ? testing::MakeModel(testing::PaperParams(), 30.0).derived().fz0_front_n
                          : std::stod(row.fz);
    const TyreForces f =
        CalspanTyre(tyre, fz, std::tan(row.alpha_deg * kRadPerDeg), row.eps_deg * kRadPerDeg);
    // Tolerance: half a unit of the last printed digit (the table is rounding-limited).
    for (const auto& [got, text] : {std::pair{f.c_n_per_rad, row.c}, std::pair{f.abar, row.abar},
                                    std::pair{f.fy_n, row.fy}, std::pair{f.mz_n_m, row.mz}}) {
      const testing::Printed want = ParsePrinted(text);
      EXPECT_NEAR(got, want.value, want.rounding + 1e-12 * std::abs(want.value)) << text;
    }
  }
}

TEST(CalspanTyre, AirborneWheelCarriesNothing) {
  const TyreParams tyre = testing::PaperParams().tyre;
  for (const double fz : {0.0, -100.0}) {
    const TyreForces f = CalspanTyre(tyre, fz, std::tan(2.0 * kRadPerDeg), 0.05);
    EXPECT_EQ(f.fy_n, 0.0);
    EXPECT_EQ(f.mz_n_m, 0.0);
  }
}

TEST(CalspanTyre, NoFrictionMeansNoLateralForce) {
  TyreParams tyre = testing::PaperParams().tyre;
  tyre.mu0 = 0.0;  // the guard of docs/model.md 7.4 (used by the energy test 11.5)
  const TyreForces f = CalspanTyre(tyre, 3000.0, std::tan(5.0 * kRadPerDeg), 0.02);
  EXPECT_EQ(f.fy_n, 0.0);
  EXPECT_EQ(f.mz_n_m, 0.0);
}

TEST(CalspanTyre, LateralForceIsClampedToMuFz) {
  const TyreParams tyre = testing::PaperParams().tyre;
  // Full sliding plus a large inclination: slip force mu Fz, camber thrust on top, clamped.
  const TyreForces f = CalspanTyre(tyre, 3000.0, std::tan(30.0 * kRadPerDeg), 0.1);
  EXPECT_DOUBLE_EQ(f.fy_n, 0.85 * 3000.0);
  EXPECT_EQ(f.mz_n_m, 0.0);  // |lambda| >= 1
}

TEST(SaturationCurve, IsOddAndReachesOneWithZeroSlopeAtThree) {
  EXPECT_DOUBLE_EQ(SaturationCurve(3.0), 1.0);
  EXPECT_DOUBLE_EQ(SaturationCurve(-3.0), -1.0);
  EXPECT_DOUBLE_EQ(SaturationCurve(7.0), 1.0);
  // f'(3) = 0, by central difference (exact slope is 1 - 2|a|/3 + a^2/9 = 0 at 3).
  const double h = 1e-5;
  EXPECT_NEAR((SaturationCurve(3.0 - h) - SaturationCurve(3.0 - 3 * h)) / (2 * h), 0.0, 1e-9);
  // Slope 1 at the origin: Fy = C tan(alpha) for small slip.
  EXPECT_NEAR(SaturationCurve(1e-6) / 1e-6, 1.0, 1e-6);
  for (const double a : {0.1, 0.7, 1.9, 2.99, 4.0})
    EXPECT_EQ(SaturationCurve(-a), -SaturationCurve(a));
}

TEST(CorneringStiffness, PeakAndZeroAsModel11_8) {
  const TyreParams tyre = testing::PaperParams().tyre;
  // Peak at Fz = A2/2 = 4511.03 N with C = 33161.91 N/rad; zero at 9326.93 N.
  const double peak_fz = tyre.a2_n / 2.0;
  EXPECT_NEAR(peak_fz, 4511.03, 0.005);
  EXPECT_NEAR(CorneringStiffness(tyre, peak_fz), 33161.91, 0.005);
  EXPECT_LT(CorneringStiffness(tyre, peak_fz + 1.0), CorneringStiffness(tyre, peak_fz));
  EXPECT_LT(CorneringStiffness(tyre, peak_fz - 1.0), CorneringStiffness(tyre, peak_fz));
  EXPECT_GT(CorneringStiffness(tyre, 9326.92), 0.0);
  EXPECT_EQ(CorneringStiffness(tyre, 9326.94), 0.0);
  EXPECT_EQ(CorneringStiffness(tyre, 20000.0), 0.0);  // clamped at 0
}

TEST(CalspanTyre, FullSlidingSlipAngleAtStaticLoads) {
  const VehicleParams p = testing::PaperParams();
  const Model model = testing::MakeModel(p, 30.0);
  // tan(alpha_sl) = 3 mu Fz / C: 13.41 deg front, 12.59 deg rear (docs/model.md 11.8).
  for (const auto& [fz, want] : {std::pair{model.derived().fz0_front_n, 13.41},
                                 std::pair{model.derived().fz0_rear_n, 12.59}}) {
    const double c = CorneringStiffness(p.tyre, fz);
    const double alpha_sl = std::atan(3.0 * 0.85 * fz / c) * testing::kDegPerRad;
    EXPECT_NEAR(alpha_sl, want, 0.005);
    // And the curve saturates exactly there.
    const TyreForces at = CalspanTyre(p.tyre, fz, 3.0 * 0.85 * fz / c, 0.0);
    EXPECT_NEAR(at.abar, 3.0, 1e-12);
    EXPECT_NEAR(at.fy_n, 0.85 * fz, 1e-9);
  }
}

// CalspanTyres (four at once, the RHS's) gives CalspanTyre's bits on every lane: loads from
// airborne to far past the peak, slips from none to saturated and beyond the trail's end, both
// signs, signed zeros, NaN and infinities. A NaN is held to be a NaN, not to its sign: which of
// two NaN operands propagates depends on the operand order the compiler picks for a commutative
// operation, in scalar code as well (and a NaN ends the run either way).
TEST(CalspanTyres, EveryLaneHasTheBitsOfCalspanTyre) {
  auto bits = [](double v) {
    if (std::isnan(v)) return std::uint64_t{0x7ff8000000000000};
    std::uint64_t b = 0;
    std::memcpy(&b, &v, sizeof b);
    return b;
  };
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<double> loads = {0.0,    -0.0,   -5.0,  1e-300, 1.0, 800.0,
                                     3000.0, 7000.0, 4.2e4, 1e6,    nan, inf};
  const std::vector<double> slips = {0.0, -0.0, 1e-9, -1e-9, 0.03, -0.03, 0.2, -0.2,
                                     0.7, -0.7, 3.0,  -40.0, nan,  inf,   -inf};
  const std::vector<double> cambers = {0.0, -0.0, 0.02, -0.05, nan};
  std::mt19937_64 random(17);
  std::uniform_real_distribution<double> load(-500.0, 9000.0), slip(-1.5, 1.5), camber(-0.1, 0.1);
  for (const TyreParams& tyre : {testing::PaperParams().tyre, [] {
                                   TyreParams t = testing::PaperParams().tyre;
                                   t.sn = 0.0;  // no friction: the scalar path
                                   return t;
                                 }()}) {
    for (int n = 0; n < 20000; ++n) {
      WheelArray fz, tan, eps;
      for (int i = 0; i < kNumWheels; ++i) {
        const bool pick = n < 4000;
        fz[i] = pick ? loads[(n + 3 * i) % loads.size()] : load(random);
        tan[i] = pick ? slips[(n / 3 + 5 * i) % slips.size()] : slip(random);
        eps[i] = pick ? cambers[(n / 7 + i) % cambers.size()] : camber(random);
      }
      WheelArray fy, mz, abar;
      CalspanTyres(tyre, fz, tan, eps, &fy, &mz, &abar);
      for (int i = 0; i < kNumWheels; ++i) {
        const TyreForces t = CalspanTyre(tyre, fz[i], tan[i], eps[i]);
        ASSERT_EQ(bits(fy[i]), bits(t.fy_n))
            << "fz " << fz[i] << " tan " << tan[i] << " eps " << eps[i];
        ASSERT_EQ(bits(mz[i]), bits(t.mz_n_m)) << "fz " << fz[i] << " tan " << tan[i];
        ASSERT_EQ(bits(abar[i]), bits(t.abar)) << "fz " << fz[i] << " tan " << tan[i];
      }
    }
  }
}

}  // namespace
}  // namespace roadrig::plant
