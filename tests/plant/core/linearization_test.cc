// docs/model.md 11.2 (b): the seven ride frequencies of the undamped ride sub-model, and the 18x18
// eigenvalues of the full linearization at 30 m/s, both from the real RHS.

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

#include "plant/core/model.h"
#include "tests/support/test_support.h"

namespace roadrig::plant {
namespace {

// Ride frequencies [Hz] of docs/model.md 11.2, ascending.
const double kRideHz[7] = {1.050963, 1.417167, 1.450284, 8.872250, 10.955778, 11.411232, 11.820104};

TEST(RideFrequencies, MatchModel11_2) {
  VehicleParams p = testing::PaperParams();
  // Tyre lateral forces off (no friction, no camber thrust); v = r = 0 locked by taking only the
  // ride rows and columns.
  p.tyre.mu0 = 0.0;
  p.tyre.cgam_per_rad = 0.0;
  const Model m = testing::MakeModel(p, 0.0);
  const int ride[7] = {kZ, kPhi, kTheta, kZ1, kZ2, kZ3, kGam};
  const int w_index[7] = {1, 2, 3, 5, 6, 7, 8};  // the same coordinates in the order of w
  // K_rr = -d f / d q_r by central differences of the generalized forces (eps = 1e-6).
  const double eps = 1e-6;
  Eigen::Matrix<double, 7, 7> k_rr, m_rr;
  for (int col = 0; col < 7; ++col) {
    StateVector xp = StateVector::Zero(), xm = StateVector::Zero();
    xp[ride[col]] = eps;
    xm[ride[col]] = -eps;
    GeneralizedVector fp, fm;
    CalcGeneralizedForces(m, xp, Inputs{}, &fp);
    CalcGeneralizedForces(m, xm, Inputs{}, &fm);
    for (int row = 0; row < 7; ++row) {
      k_rr(row, col) = -(fp[w_index[row]] - fm[w_index[row]]) / (2.0 * eps);
      m_rr(row, col) = m.mass_matrix()(w_index[row], w_index[col]);
    }
  }
  const Eigen::Matrix<double, 7, 7> k_sym = 0.5 * (k_rr + k_rr.transpose());
  EXPECT_LT((k_rr - k_sym).cwiseAbs().maxCoeff(), 1e-3);  // the stiffness is symmetric
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix<double, 7, 7>> solver(k_sym, m_rr);
  ASSERT_EQ(solver.info(), Eigen::Success);
  std::vector<double> hz;
  for (int i = 0; i < 7; ++i)
    hz.push_back(std::sqrt(solver.eigenvalues()[i]) / (2.0 * std::numbers::pi));
  std::sort(hz.begin(), hz.end());
  for (int i = 0; i < 7; ++i) {
    // 1e-5 relative: the tolerance docs/model.md gives for a central finite-difference Jacobian.
    EXPECT_NEAR(hz[i] / kRideHz[i], 1.0, 1e-5) << "mode " << i + 1 << ": " << hz[i] << " Hz";
  }
  // Textbook estimates of docs/model.md 11.2 for the wheel modes, within 1 % (an independent check
  // of the wheel-referred rates).
  const DerivedQuantities& d = m.derived();
  const double two_pi = 2.0 * std::numbers::pi;
  EXPECT_NEAR(std::sqrt((p.kt_n_per_m + d.k_wf_n_per_m) / p.m1_kg) / two_pi / hz[4], 1.0, 0.01);
  EXPECT_NEAR(std::sqrt(2.0 * (p.kt_n_per_m + p.kr_n_per_m) / p.m3_kg) / two_pi / hz[6], 1.0, 0.01);
}

TEST(FullLinearization, EigenvaluesAt30mpsMatchModel11_2) {
  const Model m = testing::MakeModel(testing::PaperParams(), 30.0);
  constexpr int n = kNumDynamicStates;  // X is an output state and is left out
  Eigen::Matrix<double, n, n> a;
  const double eps = 1e-7;
  for (int col = 0; col < n; ++col) {
    StateVector xp = StateVector::Zero(), xm = StateVector::Zero();
    xp[col] = eps;
    xm[col] = -eps;
    StateVector dp, dm;
    CalcTimeDerivatives(m, xp, Inputs{}, &dp);
    CalcTimeDerivatives(m, xm, Inputs{}, &dm);
    a.col(col) = (dp.head<n>() - dm.head<n>()) / (2.0 * eps);
  }
  const Eigen::EigenSolver<Eigen::Matrix<double, n, n>> solver(a);
  ASSERT_EQ(solver.info(), Eigen::Success);
  std::vector<std::complex<double>> got(solver.eigenvalues().data(),
                                        solver.eigenvalues().data() + n);
  const std::complex<double> want[] = {
      {-2.86357, 1.48557},  {-2.02388, 6.44048},   {-2.90050, 8.60457},   {-2.20657, 9.26063},
      {-9.48834, 54.69136}, {-20.14224, 64.36847}, {-20.22553, 68.02815}, {-24.42220, 68.52428}};
  int zeros = 0;
  for (const auto& l : got) zeros += std::abs(l) < 1e-6 ? 1 : 0;
  EXPECT_EQ(zeros, 2) << "Y and psi are integrators";
  for (const auto& w : want) {
    for (const auto& target : {w, std::conj(w)}) {
      double best = 1e9;
      for (const auto& l : got) best = std::min(best, std::abs(l - target));
      // 1e-4 relative: the regression tolerance of docs/model.md 11.2.
      EXPECT_LT(best / std::abs(target), 1e-4) << target;
    }
  }
  for (const auto& l : got) EXPECT_LE(l.real(), 1e-6) << "unstable mode " << l;
}

}  // namespace
}  // namespace roadrig::plant
