// The book's recursive (§3.3) and direct (§3.4) equations of motion and the rotor
// corrections (§3.5), in double precision. See lagrange.hpp.
#include "trajkit/dynamics/lagrange.hpp"

#include "trajkit/core/rotation.hpp"
#include "trajkit/dynamics/detail/joint_geometry.hpp"

namespace trajkit {
namespace {

using namespace dynamics_detail;

struct LocalChain {
  std::vector<JointConstants> jc;
  std::vector<Mat3> A;  // A_{i−1,i}
  std::vector<Vec3> p;  // p_{i−1,i} in K_{i−1}
  std::vector<Vec3> u;  // unit twist of joint i about O_{i−1}, in K_{i−1}: angular part
  std::vector<Vec3> w;  //   ... and velocity of O_{i−1}
};

LocalChain localChain(const Robot& robot, const VecX& q) {
  const int n = robot.dof();
  LocalChain c;
  c.jc.resize(n);
  refreshJointConstants(robot, c.jc);
  c.A.resize(n); c.p.resize(n); c.u.resize(n); c.w.resize(n);
  for (int i = 0; i < n; ++i) {
    Vec3 ps;
    localTransform(robot.joints[i], c.jc[i], q[i], c.A[i], ps);
    c.p[i] = c.A[i] * ps;
    // twist (t, d) about O_i in K_i  ->  (u, w) about O_{i−1} in K_{i−1}
    c.u[i] = c.A[i] * c.jc[i].t;
    c.w[i] = c.A[i] * c.jc[i].d - c.u[i].cross(c.p[i]);
  }
  return c;
}

void checkArgs(const Robot& robot, const VecX& q, const VecX* qd) {
  checkRobot(robot);
  checkVector(robot, q, "q");
  if (qd) checkVector(robot, *qd, "qd");
}

/// (3.7): inertia about the origin of K from the COM inertia in K axes.
Mat3 aboutOrigin(const LinkInertia& L) {
  return L.inertia + L.mass * (Mat3::Identity() * L.com.squaredNorm() - L.com * L.com.transpose());
}

/// H^R (3.131) from Γ_s of the links (Gamma[s] = Γ of link s+1, 0-based), rotor i on link i−1.
MatX rotorInertiaFromGamma(const std::vector<RotorParameters>& rotors, const std::vector<Mat3X>& Gamma, int n) {
  MatX HR = MatX::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    const RotorParameters& r = rotors[i];
    HR(i, i) = r.K_R * r.nu * r.nu;
    if (i == 0) continue;  // rotor 1 sits on the fixed base
    for (int j = 0; j < i; ++j) {
      HR(i, j) = r.K_R * r.nu * r.axis.dot(Gamma[i - 1].col(j));
      HR(j, i) = HR(i, j);
    }
  }
  return HR;
}

/// The diagonal part of H^R (3.131), diag(ν² K_R): the `reflected` armature model.
MatX reflectedRotorInertia(const Robot& robot) {
  VecX d(robot.dof());
  for (int i = 0; i < robot.dof(); ++i) d[i] = robot.actuators[i].Jm * robot.actuators[i].G * robot.actuators[i].G;
  return d.asDiagonal();
}

/// D^R (3.133) from Γ.
std::vector<MatX> rotorChristoffelFromGamma(const std::vector<RotorParameters>& rotors,
                                            const std::vector<Mat3X>& Gamma, int n) {
  std::vector<MatX> D(n, MatX::Zero(n, n));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < j; ++k) {
        double v = 0;
        if (j < i && i >= 1)  // ½ K_{R,i−1} ν_i ⟨t_R, Γ_{i−1,k} × Γ_{i−1,j}⟩
          v += 0.5 * rotors[i].K_R * rotors[i].nu *
               rotors[i].axis.dot(Vec3(Gamma[i - 1].col(k)).cross(Vec3(Gamma[i - 1].col(j))));
        if (i < j)  // ½ K_{R,j−1} ν_j ⟨t_R, Γ_{j−1,i} × Γ_{j−1,k}⟩
          v += 0.5 * rotors[j].K_R * rotors[j].nu *
               rotors[j].axis.dot(Vec3(Gamma[j - 1].col(i)).cross(Vec3(Gamma[j - 1].col(k))));
        D[i](j, k) = v;
        D[i](k, j) = v;
      }
  return D;
}

void checkRotors(const Robot& robot, const std::vector<RotorParameters>& rotors) {
  if (static_cast<int>(rotors.size()) != robot.dof())
    throwBadInput("expected one rotor per joint (" + std::to_string(robot.dof()) + "), got " +
                  std::to_string(rotors.size()));
  for (std::size_t i = 0; i < rotors.size(); ++i)
    if (!std::isfinite(rotors[i].K_R) || !std::isfinite(rotors[i].nu) || !rotors[i].axis.allFinite() ||
        std::abs(rotors[i].axis.norm() - 1) > 1e-9)
      throwBadInput("rotor " + std::to_string(i + 1) + ": expected finite K_R, nu and a unit axis");
}

VecX frictionVector(const Robot& robot, const VecX& qd, const DynamicsOptions& opt) {
  VecX f = VecX::Zero(robot.dof());
  if (opt.friction)
    for (int i = 0; i < robot.dof(); ++i) f[i] = frictionTorque(robot.actuators[i], qd[i]);
  return f;
}

}  // namespace

PartialKinematics partialKinematics(const Robot& robot, const VecX& q, const VecX& qd, const Vec3& theta0) {
  checkArgs(robot, q, &qd);
  const int n = robot.dof();
  const LocalChain c = localChain(robot, q);
  PartialKinematics k;
  k.A = c.A;
  k.p = c.p;
  Mat3 A0 = Mat3::Identity();
  Mat3X G = Mat3X::Zero(3, n), O = Mat3X::Zero(3, n);  // Γ_0 = Ω_0 = 0
  Vec3 w = Vec3::Zero(), Phi = Vec3::Zero(), Th = theta0;
  for (int i = 0; i < n; ++i) {
    const Mat3& A = c.A[i];
    const Vec3& p = c.p[i];
    const Vec3& t = c.jc[i].t;  // ⁱt_{i−1}, κ included
    const Vec3& d = c.jc[i].d;  // ⁱd_{i−1}
    Mat3X Gi(3, n), Oi(3, n);
    for (int j = 0; j < n; ++j) {  // (2.122), (2.125) for j < i; columns j > i stay zero
      Gi.col(j) = A.transpose() * G.col(j);
      Oi.col(j) = A.transpose() * (O.col(j) + Vec3(G.col(j)).cross(p));
    }
    Gi.col(i) = t;
    Oi.col(i) = d;
    const Vec3 wi = A.transpose() * w + t * qd[i];                                        // (2.123)
    const Vec3 Phii = A.transpose() * Phi + wi.cross(t * qd[i]);                           // (2.124)
    const Vec3 Thi = A.transpose() * (Th + Phi.cross(p) + w.cross(w.cross(p))) +
                     2 * wi.cross(d * qd[i]) - (t * qd[i]).cross(d * qd[i]);               // (2.127)
    A0 = A0 * A;
    k.A0.push_back(A0);
    k.Gamma.push_back(Gi);
    k.Omega.push_back(Oi);
    k.omega.push_back(wi);
    k.Phi.push_back(Phii);
    k.Theta.push_back(Thi);
    G = Gi; O = Oi; w = wi; Phi = Phii; Th = Thi;
  }
  return k;
}

std::pair<Vec3, Vec3> partialVelocity(const Robot& robot, const VecX& q, int s, int j) {
  checkArgs(robot, q, nullptr);
  if (s < 1 || s > robot.dof() || j < 1 || j > robot.dof())
    throwBadInput("partialVelocity: indices s, j must be in 1.." + std::to_string(robot.dof()));
  if (j > s) return {Vec3::Zero(), Vec3::Zero()};
  const LocalChain c = localChain(robot, q);
  Mat3 A = Mat3::Identity();  // T_{j−1,s}
  Vec3 p = Vec3::Zero();
  for (int i = j - 1; i < s; ++i) {
    p += A * c.p[i];
    A = A * c.A[i];
  }
  const Vec3& u = c.u[j - 1];
  const Vec3& w = c.w[j - 1];
  return {A.transpose() * u, A.transpose() * (w + u.cross(p))};  // (2.8), (2.9)
}

std::vector<RotorParameters> rotorsFromRobot(const Robot& robot) {
  checkRobot(robot);
  const VecX q0 = VecX::Zero(robot.dof());
  const LocalChain c = localChain(robot, q0);
  std::vector<RotorParameters> r(robot.dof());
  for (int i = 0; i < robot.dof(); ++i) {
    r[i].K_R = robot.actuators[i].Jm;
    r[i].nu = robot.actuators[i].G;
    r[i].axis = c.A[i] * c.jc[i].axis;  // joint axis in K_{i−1}: independent of q_i
  }
  return r;
}

MatX rotorInertiaMatrix(const Robot& robot, const std::vector<RotorParameters>& rotors, const VecX& q) {
  checkRotors(robot, rotors);
  const PartialKinematics k = partialKinematics(robot, q, VecX::Zero(robot.dof()));
  return rotorInertiaFromGamma(rotors, k.Gamma, robot.dof());
}

VecX rotorBias(const Robot& robot, const std::vector<RotorParameters>& rotors, const VecX& q, const VecX& qd) {
  checkRotors(robot, rotors);
  const int n = robot.dof();
  const PartialKinematics k = partialKinematics(robot, q, qd);
  VecX hR = VecX::Zero(n);
  for (int j = 1; j < n; ++j) {  // rotor of joint j (0-based) on link j−1
    const RotorParameters& r = rotors[j];
    const double Kn = r.K_R * r.nu;
    for (int i = 0; i < j; ++i)  // −Σ_{j>i} K ν ⟨t_R, ω_{j−1} × Γ_{j−1,i}⟩ q̇_j    (3.132a)
      hR[i] -= Kn * r.axis.dot(k.omega[j - 1].cross(Vec3(k.Gamma[j - 1].col(i)))) * qd[j];
    hR[j] += Kn * r.axis.dot(k.Phi[j - 1]);  // + K ν ⟨t_R, Φ_{i−1}⟩
  }
  return hR;
}

std::vector<MatX> rotorChristoffel(const Robot& robot, const std::vector<RotorParameters>& rotors, const VecX& q) {
  checkRotors(robot, rotors);
  const PartialKinematics k = partialKinematics(robot, q, VecX::Zero(robot.dof()));
  return rotorChristoffelFromGamma(rotors, k.Gamma, robot.dof());
}

JointSpaceModel recursiveLagrange(const Robot& robot, const VecX& q, const VecX& qd, const DynamicsOptions& opt) {
  checkArgs(robot, q, &qd);
  const int n = robot.dof();
  const PartialKinematics k = partialKinematics(robot, q, qd);
  JointSpaceModel out;
  out.H = MatX::Zero(n, n);
  out.hK = VecX::Zero(n);
  for (int s = 0; s < n; ++s) {
    const LinkInertia& L = robot.links[s];
    const Vec3& rho = L.com;
    const Mat3& Kc = L.inertia;  // K_c̄s: COM inertia in K_s axes
    Mat3X Oc = k.Omega[s];
    for (int j = 0; j < n; ++j) Oc.col(j) += Vec3(k.Gamma[s].col(j)).cross(rho);           // (3.33)
    const Vec3& w = k.omega[s];
    const Vec3 Thc = k.Theta[s] + k.Phi[s].cross(rho) + w.cross(w.cross(rho));             // (3.34)
    out.H += L.mass * Oc.transpose() * Oc + k.Gamma[s].transpose() * Kc * k.Gamma[s];      // (3.39)
    out.hK += L.mass * Oc.transpose() * Thc +
              k.Gamma[s].transpose() * (Kc * k.Phi[s] - (Kc * w).cross(w));              // (3.40)
  }
  // Gravity: G_iᵀ forward (3.45), M_i and r_i backward (3.48), (3.49), h_P = G_iᵀ[r_i; M_i] (3.50)
  out.hP = VecX::Zero(n);
  if (opt.gravity) {
    const LocalChain c = localChain(robot, q);
    const Vec3 g0 = gravityInK0(robot);
    std::vector<Eigen::Matrix<double, 1, 4>> Grow(n);
    Mat3 A0 = Mat3::Identity();  // A_{0,i−1}
    for (int i = 0; i < n; ++i) {
      const Vec3 gamma = A0.transpose() * g0;  // g in K_{i−1}
      // (3.43) corrected: revolute about z: [−g·m_{0,i−1}, +g·l_{0,i−1}, 0, 0] = [(e_z×γ)ᵀ, 0];
      // (3.44) prismatic along z: [0, 0, 0, −g·n_{0,i−1}]; in general [(u×γ)ᵀ, −γ·w].
      Grow[i] << c.u[i].cross(gamma).transpose(), -gamma.dot(c.w[i]);
      A0 = A0 * c.A[i];
    }
    Vec3 r = Vec3::Zero();
    double M = 0;
    for (int i = n - 1; i >= 0; --i) {
      M += robot.links[i].mass;                                                    // (3.48)
      r = c.A[i] * (r + robot.links[i].mass * robot.links[i].com) + M * c.p[i];    // (3.49)
      out.hP[i] = Grow[i].head<3>().dot(r) + Grow[i](3) * M;                        // (3.50)
    }
  }
  if (hasRotorCouplings(opt)) {
    const std::vector<RotorParameters> rotors = rotorsFromRobot(robot);
    out.H += rotorInertiaFromGamma(rotors, k.Gamma, n);
    out.hK += rotorBias(robot, rotors, q, qd);
  } else if (hasArmature(opt)) {
    out.H += reflectedRotorInertia(robot);
  }
  out.friction = frictionVector(robot, qd, opt);
  out.h = out.hK + out.hP + out.friction;
  return out;
}

DirectModel directLagrange(const Robot& robot, const VecX& q, const VecX& qd, const DynamicsOptions& opt) {
  checkArgs(robot, q, &qd);
  const int n = robot.dof();
  const LocalChain c = localChain(robot, q);
  // Step 1: A_{0,s} and the partial velocities (ˢt_{j−1}, ˢd_{j−1}) by (2.8)–(2.9), T_{j−1,s}
  // accumulated backwards from s (no recursion over the Γ/Ω of §1.4).
  std::vector<Mat3> A0(n);
  std::vector<Mat3X> T(n, Mat3X::Zero(3, n)), Dv(n, Mat3X::Zero(3, n));
  Mat3 acc = Mat3::Identity();
  for (int s = 0; s < n; ++s) {
    acc = acc * c.A[s];
    A0[s] = acc;
    Mat3 A = Mat3::Identity();  // A_{j−1,s}
    Vec3 p = Vec3::Zero();      // p_{j−1,s} in K_{j−1}
    for (int j = s; j >= 0; --j) {
      A = c.A[j] * A;
      p = c.A[j] * p + c.p[j];
      T[s].col(j) = A.transpose() * c.u[j];
      Dv[s].col(j) = A.transpose() * (c.w[j] + c.u[j].cross(p));
    }
  }
  DirectModel out;
  out.H = MatX::Zero(n, n);
  out.christoffel.assign(n, MatX::Zero(n, n));
  out.hP = VecX::Zero(n);
  const Vec3 g0 = gravityInK0(robot);
  for (int s = 0; s < n; ++s) {
    const LinkInertia& L = robot.links[s];
    const Mat3 K = aboutOrigin(L);  // K_s about O_s (3.7)
    const double m = L.mass, trK = K.trace();
    const Vec3 h = m * L.com;
    for (int i = 0; i <= s; ++i) {
      const Vec3 ti = T[s].col(i), di = Dv[s].col(i);
      for (int j = i; j <= s; ++j) {  // (3.61), (3.62)
        const Vec3 tj = T[s].col(j), dj = Dv[s].col(j);
        const double v = (K * tj).dot(ti) + m * dj.dot(di) - h.dot(tj.cross(di) + ti.cross(dj));
        out.H(i, j) += v;
        if (j != i) out.H(j, i) += v;
      }
      for (int k = 0; k <= s; ++k)  // (3.65) for j ≤ k, filled by (3.64)
        for (int j = 0; j <= k; ++j) {
          const Vec3 tj = T[s].col(j), tk = T[s].col(k), dk = Dv[s].col(k);
          const double v = 0.5 * trK * ti.dot(tj.cross(tk)) - (K * tj).dot(tk.cross(ti)) +
                           h.dot(tj * tk.dot(di) - di * tk.dot(tj) + dk * ti.dot(tj) - tj * ti.dot(dk)) +
                           m * di.dot(tj.cross(dk));
          out.christoffel[i](j, k) += v;
          if (j != k) out.christoffel[i](k, j) += v;
        }
      if (opt.gravity)  // (3.66)
        out.hP[i] += m * (-(A0[s].transpose() * g0)).dot(ti.cross(L.com) + di);
    }
  }
  if (hasRotorCouplings(opt)) {
    const std::vector<RotorParameters> rotors = rotorsFromRobot(robot);
    out.H += rotorInertiaFromGamma(rotors, T, n);
    const std::vector<MatX> DR = rotorChristoffelFromGamma(rotors, T, n);
    for (int i = 0; i < n; ++i) out.christoffel[i] += DR[i];
  } else if (hasArmature(opt)) {
    out.H += reflectedRotorInertia(robot);
  }
  out.hK = VecX::Zero(n);
  for (int i = 0; i < n; ++i) out.hK[i] = qd.dot(out.christoffel[i] * qd);  // (3.57)
  out.friction = frictionVector(robot, qd, opt);
  out.h = out.hK + out.hP + out.friction;
  return out;
}

}  // namespace trajkit
