#pragma once
// Scratch memory for the dynamics algorithms, so that hot paths (simulation, optimisation)
// do not allocate (Pinocchio's Data). Size it once for a robot and reuse it across calls;
// every function that takes a workspace re-sizes it itself if the robot's dof changed.
#include <vector>

#include <Eigen/Cholesky>

#include "trajkit/core/types.hpp"
#include "trajkit/model/robot.hpp"

namespace trajkit {

/// Constant (q-independent) geometry of one joint, cached from its DH row in double precision.
/// Refreshed whenever the DH row's constant entries differ from the cached ones, so a workspace
/// can never hand stale numbers to a different robot.
struct JointConstants {
  // the cache key: the DH row as last seen
  double key_theta = 0, key_d = 0, key_a = 0, key_alpha = 0;
  JointVariable key_variable = JointVariable::Theta;
  Frame key_origin;                  ///< general form: origin and axis as last seen
  Vec3 key_axis = Vec3::UnitZ();
  bool valid = false;
  // General form: A_{i−1,i}(q) = R0 + sin q · R0[u×] + (1 − cos q) · R0[u×]² for a revolute
  // joint (Rodrigues (1.33) premultiplied by the origin's rotation R0), R0 for a prismatic one.
  Mat3 R0 = Mat3::Identity(), R0u = Mat3::Zero(), R0uu = Mat3::Zero();
  Vec3 ps0 = Vec3::Zero();  ///< R0ᵀ p0: the origin's offset in the joint frame
  // cos/sin of the constant angles (θ for x-type joints, α for z-type joints)
  double ct = 1, st = 0, ca = 1, sa = 0;
  // Unit twist of the joint in K_i (constant in K_i for every joint type):
  // angular part t = ⁱt_{i−1} (2.8) and velocity of O_i, d = ⁱd_{i−1} (2.9).
  Vec3 t = Vec3::Zero(), d = Vec3::Zero();
  /// Unit vector of the joint axis in K_i (t for revolute, d for prismatic joints); the rotor
  /// of the joint turns about it (spec/20 §8: t_R = joint axis, fixed in K_{i−1} and K_i).
  Vec3 axis = Vec3::UnitZ();
  double kappa = 1;  ///< κ_i: 1 revolute, 0 prismatic
};

template <class S>
struct DynamicsWorkspaceT {
  DynamicsWorkspaceT() = default;
  explicit DynamicsWorkspaceT(const Robot& robot) { resize(robot.dof()); }

  /// Sizes every buffer for an n-joint chain (allocates only when n changes).
  void resize(int n) {
    if (n == dof) return;
    dof = n;
    const auto un = static_cast<std::size_t>(n);
    joint.assign(un, JointConstants{});
    R.resize(un); ps.resize(un); w.resize(un); wd.resize(un); a.resize(un);
    f.resize(un); nn.resize(un); cm.resize(un); ch.resize(un); cI.resize(un);
    H.resize(n, n); tau.resize(n); rhs.resize(n); tmp1.resize(n); tmp2.resize(n);
    zero = VecXT<S>::Constant(n, S(0));
    // Sized by a factorisation, not by assigning LLT(n): Eigen 3.4's LLT(n) leaves its info
    // field uninitialised, and the assignment reads it (UBSan: invalid enum load).
    llt.compute(MatXT<S>::Identity(n, n));
  }

  int dof = -1;
  std::vector<JointConstants> joint;
  // Per link i (element i−1), everything in frame K_i:
  std::vector<Mat3T<S>> R;    ///< A_{i−1,i}
  std::vector<Vec3T<S>> ps;   ///< p*_i = A_{i−1,i}ᵀ p_{i−1,i}: origin O_i seen from O_{i−1}, in K_i
  std::vector<Vec3T<S>> w;    ///< ⁱω_i
  std::vector<Vec3T<S>> wd;   ///< ⁱε_i
  std::vector<Vec3T<S>> a;    ///< ⁱa_i, acceleration of O_i (minus gravity when gravity is on)
  std::vector<Vec3T<S>> f;    ///< force exerted on link i by link i−1
  std::vector<Vec3T<S>> nn;   ///< moment exerted on link i by link i−1, about O_i
  // Composite rigid bodies i..m (CRBA): mass, first moment and inertia about O_i, in K_i.
  std::vector<S> cm;
  std::vector<Vec3T<S>> ch;
  std::vector<Mat3T<S>> cI;
  MatXT<S> H;
  VecXT<S> tau, rhs, tmp1, tmp2, zero;
  Eigen::LLT<MatXT<S>> llt;
};

using DynamicsWorkspace = DynamicsWorkspaceT<double>;

}  // namespace trajkit
