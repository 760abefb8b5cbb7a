#pragma once
// The 9-DOF ride-and-handling plant of docs/model.md 4 to 7: a constant model built once per
// parameter set and speed, and pure functions that evaluate its right-hand side. In the style of
// MuJoCo's mjModel/mjData and Drake's DoCalcTimeDerivatives: the model holds only constants; time,
// state and inputs are passed in; nothing is allocated, logged or thrown after Model::Create.

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>

#include "params.h"
#include "state.h"

namespace roadrig::plant {

/// Quantities derived from Table P (docs/model.md 3.2). Computed by Model::Create, never typed in.
struct DerivedQuantities {
  double wheelbase_m = 0.0;       ///< L = lf + lr
  double h_rc_m = 0.0;            ///< roll-axis height at the CG station
  double h_s_m = 0.0;             ///< sprung-CG height above the roll axis
  double motion_ratio = 0.0;      ///< MR = ts/tw
  double k_wf_n_per_m = 0.0;      ///< wheel-referred front spring rate kf MR^2
  double c_wf_n_s_per_m = 0.0;    ///< wheel-referred front damper rate cf MR^2
  double rho_b = 0.0;             ///< ARB drop-link motion ratio
  double k_b_n_per_m = 0.0;       ///< ARB wheel-pair warp rate ktf (rho_b/lpp)^2
  double kappa_f = 0.0;           ///< front jacking coefficient 2 hf/tf
  double mt_kg = 0.0;             ///< total mass
  double e_u_kg_m = 0.0;          ///< first moment of the unsprung masses about O
  double izp_kg_m2 = 0.0;         ///< yaw inertia of the unsprung masses about O (D11)
  double ixs_kg_m2 = 0.0;         ///< sprung roll inertia about the roll axis
  double fz0_front_n = 0.0;       ///< static load on each front tyre
  double fz0_rear_n = 0.0;        ///< static load on each rear tyre
  double cr_eff_n_s_per_m = 0.0;  ///< effective vertical rear damping cr cos(omega)^2 (D9)
  double mu = 0.0;                ///< tyre friction sn*mu0
  double understeer_rad_per_g =
      0.0;  ///< K_us = Wf/Cf - Wr/Cr at the static loads (docs/model.md 3.2)
};

/// Why a parameter set cannot make a model. `key` names the parameter (the VehicleParams member,
/// which is also the parameter-file key for non-angle values).
struct ModelError {
  std::string key;
  std::string reason;
};

using MassMatrix = Eigen::Matrix<double, kNumCoordinates, kNumCoordinates>;

/// Constant data of one plant: parameters, forward speed, derived quantities, the mass matrix
/// (factored once) and the static tyre reference Q_tyre^0 (docs/model.md 6.3 v).
class Model {
 public:
  /// Builds the model for `params` at constant forward speed `speed_mps` (>= 0). Returns nullopt
  /// and fills `error` when the parameters cannot make a model: non-finite values, non-positive
  /// masses or divisors, or a mass matrix that is not positive definite.
  static std::optional<Model> Create(const VehicleParams& params, double speed_mps,
                                     ModelError* error);

  const VehicleParams& params() const { return params_; }
  const DerivedQuantities& derived() const { return derived_; }
  double speed_mps() const { return speed_mps_; }
  /// The constant symmetric mass matrix of docs/model.md 6.2, rows and columns in the order of w.
  const MassMatrix& mass_matrix() const { return mass_; }
  /// Q_tyre evaluated at x = 0, delta = 0, u = ud = 0 (docs/model.md 6.3 v).
  const GeneralizedVector& q_tyre0() const { return q_tyre0_; }

  /// Static load Fz0_i of wheel i (0..3).
  double static_load_n(int wheel) const {
    return wheel < 2 ? derived_.fz0_front_n : derived_.fz0_rear_n;
  }

 private:
  friend struct ModelAccess;
  Model() = default;

  VehicleParams params_;
  DerivedQuantities derived_;
  double speed_mps_ = 0.0;
  MassMatrix mass_ = MassMatrix::Zero();
  GeneralizedVector q_tyre0_ = GeneralizedVector::Zero();
  // Products of constants that every evaluation needs, formed once (docs/model.md 5.3, 6.3).
  struct Coefficients {
    double mt_v = 0.0;          // Mt V
    double roll_gravity = 0.0;  // ms g h_s
    double ms_hs_v = 0.0;       // ms h_s V
    double e_u_v = 0.0;         // e_u V
    double arb_ratio = 0.0;     // rho_b / lpp
    double arb_gain = 0.0;      // ktf rho_b / lpp
    double inv_ms = 0.0, inv_m1 = 0.0, inv_m2 = 0.0, inv_m3 = 0.0, inv_iax = 0.0;
  };
  Coefficients coef_;
  // Inverse of the coupled block of M (v, phi, theta, r), row-major, and reciprocals of the
  // decoupled diagonal entries (z, z1, z2, z3, gam). Together they are M^-1 (docs/model.md 6.4).
  double block_inverse_[4][4] = {};
};

/// sin, cos and tan of the last steering angle an evaluation used, kept by its caller (an
/// integrator) between right-hand-side calls: RK4's two middle stages share their angle, the end
/// of one step and the start of the next share theirs, and a held steer shares it across every
/// stage. A memo of a pure function, keyed by the angle's bits (so that -0 and NaN are their own
/// keys): what it gives is what sincos gives, bit for bit. Two of the RHS's four library calls.
struct SteerTrig {
  bool valid = false;
  std::uint64_t key = 0;  ///< the bits of delta [rad]
  double sin = 0.0;
  double cos = 1.0;
  double tan = 0.0;  ///< sin / cos
};

/// Generalized forces f(x, t) of docs/model.md 6.3: Q_susp + Q_grav + Q_gyro + Q_tyre - Q_tyre^0,
/// in the order of w. Real-time safe.
void CalcGeneralizedForces(const Model& model, const StateVector& x, const Inputs& inputs,
                           GeneralizedVector* f);

/// Time derivative of the 19-entry state (docs/model.md 4 and 6.4). Real-time safe. `trig`: the
/// caller's memo of the steering angle's sines (nullptr: computed here).
void CalcTimeDerivatives(const Model& model, const StateVector& x, const Inputs& inputs,
                         StateVector* xdot, SteerTrig* trig = nullptr);

/// The signals of docs/model.md 9 at (x, inputs), from one RHS evaluation. Real-time safe.
void CalcOutputs(const Model& model, const StateVector& x, const Inputs& inputs, Outputs* out);

/// Both of the above from one RHS evaluation (what an integrator uses at an observed step).
/// With slip_angles = false, Outputs::alpha_rad and Outputs::beta_rad are left as they were: they
/// cost five atan2 calls, a third of an evaluation, and the metrics do not need them.
void CalcTimeDerivativesAndOutputs(const Model& model, const StateVector& x, const Inputs& inputs,
                                   StateVector* xdot, Outputs* out, bool slip_angles = true,
                                   SteerTrig* trig = nullptr);

}  // namespace roadrig::plant
