#pragma once
// The book's two ways to the equations of motion H(q) q̈ + h(q, q̇) = τ (spec/20 §3.3, §3.4):
//   recursiveLagrange — Γ, Ω, Φ, Θ parameterisation, (3.39), (3.40), (3.45)–(3.50);
//   directLagrange    — closed formulas D_ij (3.61), D_ijk (3.65), D_i (3.66);
// and the actuator (rotor) corrections of §3.5, (3.131)–(3.133). These are reference
// implementations in double precision (O(m³) and O(m⁴)); hot paths use rnea/crba.
// Joints: revolute and prismatic about/along z_{i−1} (the book's case), plus the book's
// x-type joints (JointVariable::Alpha, A): the Γ/Ω recursion holds for any joint whose unit
// twist is constant in K_i, and (3.43)/(3.44) generalise to G_iᵀ = [(u×γ)ᵀ, −γ·w] with (u, w)
// the joint's unit twist about O_{i−1} in K_{i−1} (u = e_z, w = 0 for a z-revolute joint gives
// the corrected (3.43)).
#include <utility>
#include <vector>

#include "trajkit/core/types.hpp"
#include "trajkit/dynamics/options.hpp"
#include "trajkit/model/robot.hpp"

namespace trajkit {

using Mat3X = Eigen::Matrix<double, 3, Eigen::Dynamic>;

/// Kinematic parameterisation (2.108)–(2.128), every quantity of link s in K_s.
struct PartialKinematics {
  std::vector<Mat3> A;       ///< A_{s−1,s}
  std::vector<Vec3> p;       ///< p_{s−1,s} in K_{s−1}
  std::vector<Mat3> A0;      ///< A_{0,s}
  std::vector<Mat3X> Gamma;  ///< Γ_s (3×m), columns j > s zero
  std::vector<Mat3X> Omega;  ///< Ω_s (3×m)
  std::vector<Vec3> omega;   ///< ˢω_s = Γ_s q̇
  std::vector<Vec3> Phi;     ///< Φ_s
  std::vector<Vec3> Theta;   ///< Θ_s
};

/// Forward recursion (2.122)–(2.128) with Θ_0 = theta0 (Θ_0 = −g in K_0 folds gravity in).
PartialKinematics partialKinematics(const Robot& robot, const VecX& q, const VecX& qd,
                                    const Vec3& theta0 = Vec3::Zero());

/// (ˢt_{j−1}, ˢd_{j−1}) by the direct formulas (2.8)–(2.9) (1-based s, j; zero for j > s).
std::pair<Vec3, Vec3> partialVelocity(const Robot& robot, const VecX& q, int s, int j);

/// Rotor of joint i as in spec/20 §8.1: axial inertia K_R, ratio ν, unit axis in K_{i−1}.
struct RotorParameters {
  double K_R = 0;
  double nu = 1;
  Vec3 axis = Vec3::UnitZ();
};

/// Rotors of the model: K_R = Jm, ν = G, axis = joint axis i in K_{i−1}.
std::vector<RotorParameters> rotorsFromRobot(const Robot& robot);

/// H^R of (3.131).
MatX rotorInertiaMatrix(const Robot& robot, const std::vector<RotorParameters>& rotors, const VecX& q);
/// h^R of (3.132a).
VecX rotorBias(const Robot& robot, const std::vector<RotorParameters>& rotors, const VecX& q, const VecX& qd);
/// D^R_ijk of (3.133) as result[i](j, k), symmetric in j, k.
std::vector<MatX> rotorChristoffel(const Robot& robot, const std::vector<RotorParameters>& rotors,
                                   const VecX& q);

/// τ = H q̈ + h with h = hK + hP + friction.
struct JointSpaceModel {
  MatX H;         ///< H_K (+ H^R with options.armature)
  VecX hK;        ///< velocity terms h_K (+ h^R with options.armature)
  VecX hP;        ///< gravity terms (zero with options.gravity off)
  VecX friction;  ///< link-side friction (zero with options.friction off)
  VecX h;         ///< hK + hP + friction
};

/// §3.3 / §5.6 algorithm RecursiveLagrange, with the corrected sign of (3.43).
JointSpaceModel recursiveLagrange(const Robot& robot, const VecX& q, const VecX& qd,
                                  const DynamicsOptions& options = {});

struct DirectModel : JointSpaceModel {
  std::vector<MatX> christoffel;  ///< D_ijk (+ D^R_ijk) as christoffel[i](j, k)   (3.64), (3.65)
};

/// §3.4 direct computation; hK_i = Σ_jk D_ijk q̇_j q̇_k, hP = D_i (3.66).
DirectModel directLagrange(const Robot& robot, const VecX& q, const VecX& qd,
                           const DynamicsOptions& options = {});

}  // namespace trajkit
