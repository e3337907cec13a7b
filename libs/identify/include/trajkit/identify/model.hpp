#pragma once
// The identification model (spec/90 §1): the parameter layout p = [p_1..p_n, Ia, fv, fc, off]
// and the full regressor τ = Y(q, q̇, q̈) p of §1.2/§2.3.
//
// Per link s (moments about O_s in K_s, products as positive integrals, spec/20 (3.2)):
//   p_s = [m, mx, my, mz, Kx, Ky, Kz, Kxy, Kxz, Kyz]
// then Ia_1..n (reflected rotor inertia ν²K_R, absent for motor_inertia none), fv_1..n (absent
// without viscous friction), fc_1..n (absent for coulomb none), off_1..n (with offsets).
#include <string>
#include <vector>

#include "trajkit/core/types.hpp"
#include "trajkit/dynamics/options.hpp"
#include "trajkit/model/robot.hpp"

namespace trajkit::identify {

/// The armature (rotor) model of the Ia columns (§1.2 `motor_inertia`) is the dynamics' own
/// DynamicsOptions::armature (trajkit/dynamics/options.hpp), so the regressor and the inverse
/// dynamics always use the same rotor model:
///   reflected — Y_A = diag(q̈): G²Jm on the diagonal only (the usual identification model,
///               the Robotics Toolbox's and Pinocchio's `armature`);
///   full      — the rotor with its gyroscopic couplings to the links before it, per unit
///               Ia = G²Jm: (H^R_(j) q̈ + h^R_(j))/ν_j² of spec/20 (3.131)/(3.132a);
///   none      — no Ia columns.
using MotorInertia = Armature;

/// Shape σ of the Coulomb term (§1.2).
enum class CoulombShape { none, sign, tanh };
const char* coulombShapeName(CoulombShape c);

struct ModelOptions {
  /// Motor-inertia columns Y_A (§1.2): reflected = diag(q̈) (default), full = the rotor with its
  /// gyroscopic couplings divided by ν² (spec/20 (3.131)/(3.132a)), none = no Ia columns.
  MotorInertia motorInertia = MotorInertia::reflected;
  bool viscous = true;                        ///< fv columns diag(q̇)
  CoulombShape coulomb = CoulombShape::sign;  ///< fc columns diag(σ(q̇))
  VecX vs;        ///< tanh width per joint; empty: 0.01 rad/s (R), 0.001 m/s (P)
  bool offset = false;  ///< off columns I_n
};

/// Immutable description of the parameter layout for one robot.
struct Model {
  Robot robot;
  ModelOptions options;
  int n = 0;   ///< joints
  int P = 0;   ///< parameters
  int iaBegin = -1, fvBegin = -1, fcBegin = -1, offBegin = -1;  ///< first column of each group, −1 if absent
  std::vector<std::string> names;  ///< m1, mx1, ..., Kyz{n}, Ia1.., fv1.., fc1.., off1..
  std::vector<std::string> units;  ///< "kg", "kg m", "kg m^2", "N m s/rad", ...
  VecX vs;                          ///< tanh width per joint (always filled)

  int index(const std::string& name) const;  ///< −1 when absent
};

Model makeModel(const Robot& robot, const ModelOptions& options = {});

/// σ(v) of the model's Coulomb shape for joint j (sign(0) = 0).
double coulombShape(const Model& model, int j, double v);

/// The standard parameters of the robot file: links by (3.7) with positive products,
/// Ia = G²Jm, fv = G²B, fc = |G|·(Tc_pos − Tc_neg)/2, off = 0.
VecX standardFromRobot(const Model& model);

/// Y(q, q̇, q̈) (n × P), §2.3: [Y_L | Y_A | diag(q̇) | diag(σ(q̇)) | I]. The link and rotor
/// columns are the Newton–Euler regressor of the dynamics module (3.32), re-expressed in the
/// spec/90 layout; Y_A follows options.motorInertia. S = double or ceres::Jet<double, N> with N
/// one of TRAJKIT_DYNAMICS_JET_SIZES (derivatives of Y with respect to the trajectory).
template <class S>
MatXT<S> fullRegressor(const Model& model, const VecXT<S>& q, const VecXT<S>& qd, const VecXT<S>& qdd);

/// Stacked observation matrix W (nN × P, sample-major rows n k + j) over the rows of q, qd, qdd
/// (samples × joints).
MatX observationMatrix(const Model& model, const MatX& q, const MatX& qd, const MatX& qdd);

}  // namespace trajkit::identify
