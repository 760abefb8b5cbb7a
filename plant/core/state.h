#pragma once
// State, inputs and outputs of the 9-DOF plant (docs/model.md 4 and 9).

#include <Eigen/Core>
#include <array>
#include <cstddef>

namespace roadrig::plant {

/// Indices of the state vector, in the normative order of docs/model.md 4, with the auxiliary
/// longitudinal position X as the 19th entry (docs/model.md 4 and 10: integrated beside the 18
/// states, never fed back). Positions in m, angles in rad, rates in m/s and rad/s.
enum StateIndex : int {
  kY = 0,  ///< global lateral position of O (the vehicle deviation)
  kZ,      ///< sprung-CG heave from static equilibrium, up positive
  kPhi,    ///< roll, right side down positive
  kTheta,  ///< pitch, nose down positive
  kPsi,    ///< yaw (heading), left positive
  kZ1,     ///< front-right wheel vertical displacement
  kZ2,     ///< front-left wheel vertical displacement
  kZ3,     ///< rear-axle heave
  kGam,    ///< rear-axle roll, same sense as phi
  kV,      ///< lateral velocity of O in frame H (quasi-velocity, D2)
  kZd,
  kPhid,
  kThetad,
  kR,  ///< yaw rate
  kZ1d,
  kZ2d,
  kZ3d,
  kGamd,
  kX,  ///< auxiliary: global longitudinal position of O
  kNumStates
};

/// Number of dynamic states of docs/model.md 4 (without the auxiliary X).
inline constexpr int kNumDynamicStates = 18;
/// Number of generalized coordinates (and of generalized speeds).
inline constexpr int kNumCoordinates = 9;
/// Offset of the generalized speeds w in the state vector.
inline constexpr int kSpeedOffset = kV;

using StateVector = Eigen::Matrix<double, kNumStates, 1>;
using GeneralizedVector = Eigen::Matrix<double, kNumCoordinates, 1>;

/// The plant state x of docs/model.md 4 plus X, with named accessors. Plain value type.
struct State {
  StateVector x = StateVector::Zero();

  double Y() const { return x[kY]; }
  double z() const { return x[kZ]; }
  double phi() const { return x[kPhi]; }
  double theta() const { return x[kTheta]; }
  double psi() const { return x[kPsi]; }
  double z1() const { return x[kZ1]; }
  double z2() const { return x[kZ2]; }
  double z3() const { return x[kZ3]; }
  double gam() const { return x[kGam]; }
  double v() const { return x[kV]; }
  double zd() const { return x[kZd]; }
  double phid() const { return x[kPhid]; }
  double thetad() const { return x[kThetad]; }
  double r() const { return x[kR]; }
  double z1d() const { return x[kZ1d]; }
  double z2d() const { return x[kZ2d]; }
  double z3d() const { return x[kZ3d]; }
  double gamd() const { return x[kGamd]; }
  double X() const { return x[kX]; }
};

/// Number of tyres; index i = 0..3 is wheel i+1 of docs/model.md 2.2 (FR, FL, RR, RL).
inline constexpr int kNumWheels = 4;
using WheelArray = std::array<double, kNumWheels>;

/// Inputs of the plant at one instant (docs/model.md 8): road-wheel steer angle and the road
/// elevation and its time derivative under each wheel.
struct Inputs {
  double delta_rad = 0.0;   ///< road-wheel angle, both front wheels, left positive
  WheelArray u_m{};         ///< road elevation under wheel i, up positive
  WheelArray ud_m_per_s{};  ///< d(u_i)/dt, analytic (never a finite difference)
};

/// The signals of docs/model.md 9 at one instant, computed from the state and from the
/// accelerations of the same right-hand-side evaluation.
struct Outputs {
  double vd = 0.0;           ///< d(v)/dt [m/s^2]
  double ay = 0.0;           ///< a_y = vd + V r, lateral acceleration of O in H [m/s^2]
  double ay_s = 0.0;         ///< a_y - h_s phidd, lateral acceleration of the sprung CG
  double az = 0.0;           ///< zdd, vertical acceleration of the sprung CG [m/s^2]
  double phidd = 0.0;        ///< roll acceleration [rad/s^2]
  double beta_rad = 0.0;     ///< sideslip at O, atan2(v, V) (see CalcTimeDerivativesAndOutputs)
  double s1_m = 0.0;         ///< front-right suspension travel, bump positive
  double s2_m = 0.0;         ///< front-left suspension travel
  double delta3_m = 0.0;     ///< rear-right spring compression
  double delta4_m = 0.0;     ///< rear-left spring compression
  double theta_b_rad = 0.0;  ///< anti-roll-bar twist
  WheelArray xi_m{};         ///< tyre deflections, compression positive
  WheelArray fz_n{};         ///< normal loads
  WheelArray fy_n{};         ///< wheel-frame lateral forces, camber thrust included
  WheelArray alpha_rad{};    ///< slip angles (sign of docs/model.md 2.1)
  WheelArray abar{};         ///< normalized slips
  WheelArray mz_n_m{};       ///< aligning moments
  WheelArray eps_rad{};      ///< wheel inclinations
};

}  // namespace roadrig::plant
