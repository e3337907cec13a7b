#include "trajkit/control/composite_actuator.hpp"

#include <Eigen/LU>

#include "trajkit/core/error.hpp"
#include "trajkit/dynamics/crba.hpp"
#include "trajkit/dynamics/rnea.hpp"

namespace trajkit {
namespace {

// H(q), h(q, q̇) of the links alone: the rotor inertia and friction belong to the drives.
void linkDynamics(const Robot& robot, const VecX& q, const VecX& qd, MatX& H, VecX& h) {
  DynamicsOptions o;
  o.armature = Armature::none;
  o.friction = false;
  H = crba<double>(robot, q, o);
  h = nonLinearEffects<double>(robot, q, qd, o);
}

}  // namespace

CompositeActuatorModel compositeActuatorModel(const std::vector<CompositeDrive>& drives) {
  CompositeActuatorModel m;
  int size = 0;
  for (const CompositeDrive& d : drives) {
    const DcMotorParams& p = d.motor;
    if (!(p.Theta > 0) || !(p.nu > 0) || !(p.R > 0) || !(d.L >= 0))
      throwBadInput("compositeActuatorModel: every drive needs Theta, nu, R_r > 0 and L_r >= 0");
    m.offset.push_back(size);
    size += d.L > 0 ? 3 : 2;
  }
  const int n = static_cast<int>(drives.size());
  m.A = MatX::Zero(size, size);
  m.B = MatX::Zero(size, n);
  m.D = MatX::Zero(size, n);
  m.tau1 = MatX::Zero(n, size);
  m.tau2 = MatX::Zero(n, size);
  for (int i = 0; i < n; ++i) {
    const DcMotorParams& p = drives[static_cast<std::size_t>(i)].motor;
    const double L = drives[static_cast<std::size_t>(i)].L, nu = p.nu, Th = p.Theta;
    const double f = p.f_m + p.f_gear / (nu * nu);  // (5.25)
    const int o = m.offset[static_cast<std::size_t>(i)];
    m.A(o, o + 1) = 1;
    m.D(o + 1, i) = -1 / (Th * nu * nu);
    if (L > 0) {  // (5.31) with Θ* → Θ
      m.A(o + 1, o + 1) = -f / Th;
      m.A(o + 1, o + 2) = p.c2 / (Th * nu);
      m.A(o + 2, o + 1) = -p.c1 * nu / L;
      m.A(o + 2, o + 2) = -p.R / L;
      m.B(o + 2, i) = 1 / L;
    } else {      // (5.35) with Θ* → Θ
      m.A(o + 1, o + 1) = -(f * p.R + p.c1 * p.c2) / (Th * p.R);
      m.B(o + 1, i) = p.c2 / (Th * nu * p.R);
    }
    m.tau1(i, o) = 1;      // q_i    (5.3)
    m.tau2(i, o + 1) = 1;  // q̇_i
  }
  return m;
}

VecX compositeActuatorDerivative(const Robot& robot, const CompositeActuatorModel& m, const VecX& x, const VecX& N) {
  const VecX q = m.tau1 * x, qd = m.tau2 * x;
  MatX H;
  VecX h;
  linkDynamics(robot, q, qd, H, h);
  const Eigen::Index n = q.size();
  const MatX M = MatX::Identity(n, n) - H * m.tau2 * m.D;           // I − Hτ2D
  const VecX free = m.A * x + m.B * N;                               // Ax + BN
  const VecX F = Eigen::PartialPivLU<MatX>(M).solve(VecX(H * m.tau2 * free + h));  // (5.13)
  return free + m.D * F;                                             // (5.14) = (5.11) with (5.13)
}

VecX directAugmentedDerivative(const Robot& robot, const std::vector<CompositeDrive>& drives, const VecX& x, const VecX& N) {
  const CompositeActuatorModel m = compositeActuatorModel(drives);
  const VecX q = m.tau1 * x, qd = m.tau2 * x;
  MatX H;
  VecX h;
  linkDynamics(robot, q, qd, H, h);
  const Eigen::Index n = q.size();
  VecX rhs = -h, ir(n);
  VecX xd = VecX::Zero(x.size());
  for (Eigen::Index i = 0; i < n; ++i) {
    const CompositeDrive& d = drives[static_cast<std::size_t>(i)];
    const DcMotorParams& p = d.motor;
    const int o = m.offset[static_cast<std::size_t>(i)];
    H(i, i) += p.nu * p.nu * p.Theta;
    ir[i] = d.L > 0 ? x[o + 2] : (N[i] - p.c1 * p.nu * qd[i]) / p.R;
    rhs[i] += p.nu * p.c2 * ir[i] - (p.nu * p.nu * p.f_m + p.f_gear) * qd[i];
    if (d.L > 0) xd[o + 2] = (N[i] - p.c1 * p.nu * qd[i] - p.R * ir[i]) / d.L;
  }
  const VecX qdd = Eigen::PartialPivLU<MatX>(H).solve(rhs);
  for (Eigen::Index i = 0; i < n; ++i) {
    const int o = m.offset[static_cast<std::size_t>(i)];
    xd[o] = qd[i];
    xd[o + 1] = qdd[i];
  }
  return xd;
}

}  // namespace trajkit
