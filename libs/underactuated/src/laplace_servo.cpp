#include "trajkit/underactuated/laplace_servo.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "trajkit/core/error.hpp"

namespace trajkit::underactuated {

LinearSecondOrderModel linearize(const PlanarFreeFloating2Link& model, const Vec3d& q_star) {
  LinearSecondOrderModel lin;
  lin.M = model.massMatrix(q_star);
  lin.B = MatX::Zero(3, 3);
  lin.K = MatX::Zero(3, 3);
  lin.G = VecX::Zero(3);
  lin.H = model.inputMatrix();
  return lin;
}

LaplaceServoSolver::LaplaceServoSolver(LinearSecondOrderModel model, MatX A) : model_(std::move(model)), A_(std::move(A)) {
  const Eigen::Index n = model_.M.rows();
  if (n < 1 || model_.M.cols() != n) throwBadInput("M must be square");
  if (model_.B.rows() != n || model_.B.cols() != n) throwBadInput("B must be " + std::to_string(n) + "x" + std::to_string(n));
  if (model_.K.rows() != n || model_.K.cols() != n) throwBadInput("K must be " + std::to_string(n) + "x" + std::to_string(n));
  if (model_.G.size() != n) throwBadInput("G must have " + std::to_string(n) + " entries");
  if (model_.H.rows() != n || model_.H.cols() < 1) throwBadInput("H must have " + std::to_string(n) + " rows");
  if (A_.rows() != model_.H.cols() || A_.cols() != n)
    throwBadInput("A must be " + std::to_string(model_.H.cols()) + "x" + std::to_string(n) + " (one constraint per input)");
  const Eigen::FullPivLU<MatX> lu(model_.M);
  if (!lu.isInvertible()) throwBadInput("M must be invertible");
  M_inv_ = lu.inverse();
  const Eigen::FullPivLU<MatX> wlu(A_ * M_inv_ * model_.H);
  w_invertible_ = wlu.isInvertible();
  if (w_invertible_) W_inv_ = wlu.inverse();
}

MatXc LaplaceServoSolver::hypermatrix(std::complex<double> s) const {
  const int N = n(), Mm = m();
  MatXc P = MatXc::Zero(N + Mm, N + Mm);
  P.topLeftCorner(N, N) = model_.M.cast<std::complex<double>>() * (s * s) + model_.B.cast<std::complex<double>>() * s +
                          model_.K.cast<std::complex<double>>();
  P.topRightCorner(N, Mm) = -model_.H.cast<std::complex<double>>();
  P.bottomLeftCorner(Mm, N) = A_.cast<std::complex<double>>();
  return P;
}

std::complex<double> LaplaceServoSolver::detP(std::complex<double> s) const { return hypermatrix(s).determinant(); }

bool LaplaceServoSolver::solvable() const {
  // A polynomial of degree ≤ 2n vanishing at these scattered points is zero (generically).
  const double scale = 1 + model_.M.norm() + model_.B.norm() + model_.K.norm();
  for (std::complex<double> s : {std::complex<double>(0.37, 1.21), std::complex<double>(-1.7, 0.43), std::complex<double>(2.9, -2.2)})
    if (std::abs(detP(s)) > 1e-12 * std::pow(scale * (1 + std::abs(s) * std::abs(s)), n() + m())) return true;
  return false;
}

std::vector<std::complex<double>> LaplaceServoSolver::invariantZeros() const {
  // State form x = (q, q̇): ẋ = Ā x + B̄ u, y = C̄ x; zeros = finite eigenvalues of the pencil
  // s E − F, F = [Ā B̄; −C̄ 0], E = diag(I, 0) (det(sE − F) ∝ det P(s) for invertible M).
  const int N = n(), Mm = m();
  MatX F = MatX::Zero(2 * N + Mm, 2 * N + Mm), E = MatX::Zero(2 * N + Mm, 2 * N + Mm);
  F.block(0, N, N, N) = MatX::Identity(N, N);
  F.block(N, 0, N, N) = -M_inv_ * model_.K;
  F.block(N, N, N, N) = -M_inv_ * model_.B;
  F.block(N, 2 * N, N, Mm) = M_inv_ * model_.H;
  F.block(2 * N, 0, Mm, N) = -A_;
  E.topLeftCorner(2 * N, 2 * N) = MatX::Identity(2 * N, 2 * N);
  Eigen::GeneralizedEigenSolver<MatX> ges(F, E);
  std::vector<std::complex<double>> zeros;
  const double scale = 1 + F.norm();
  for (Eigen::Index i = 0; i < ges.alphas().size(); ++i) {
    const double beta = ges.betas()[i];
    if (std::abs(beta) > 1e-10 && std::abs(ges.alphas()[i]) / std::abs(beta) < 1e8 * scale) {
      std::complex<double> z = ges.alphas()[i] / beta;
      if (std::abs(z) < 1e-9 * scale) z = 0;  // exact zeros come out at rounding level
      zeros.push_back(z);
    }
  }
  return zeros;
}

std::vector<std::complex<double>> LaplaceServoSolver::unstableZeros(double tol) const {
  std::vector<std::complex<double>> out;
  for (std::complex<double> z : invariantZeros())
    if (z.real() > tol) out.push_back(z);
  return out;
}

ServoConsistency LaplaceServoSolver::consistency(const VecX& q_init, const VecX& v_init, const VecX& y0, const VecX& yd0,
                                                 double tol) const {
  if (q_init.size() != n() || v_init.size() != n()) throwBadInput("initial state must have " + std::to_string(n()) + " entries");
  if (y0.size() != m() || yd0.size() != m()) throwBadInput("y_d(0), y_d'(0) must have " + std::to_string(m()) + " entries");
  ServoConsistency c;
  const VecX dy = y0 - A_ * q_init, dv = yd0 - A_ * v_init;
  c.position_mismatch = dy.norm();
  c.velocity_mismatch = dv.norm();
  c.consistent = c.position_mismatch <= tol && c.velocity_mismatch <= tol;
  if (w_invertible_) {
    // M Δq = H u₋₁, A Δq = dy;  M Δv + B Δq = H u₀, A Δv = dv (distributional balance at t = 0)
    c.impulse_delta_dot = W_inv_ * dy;
    c.impulse_delta = W_inv_ * (dv + A_ * M_inv_ * model_.B * M_inv_ * model_.H * c.impulse_delta_dot);
  }
  return c;
}

void LaplaceServoSolver::transform(std::complex<double> s, const VecX& q_init, const VecX& v_init, const VecXc& Yd,
                                   VecXc& Q, VecXc& U) const {
  const int N = n(), Mm = m();
  VecXc rhs(N + Mm);
  rhs.head(N) = model_.M.cast<std::complex<double>>() * (s * q_init.cast<std::complex<double>>() + v_init.cast<std::complex<double>>()) +
                (model_.B * q_init).cast<std::complex<double>>() - model_.G.cast<std::complex<double>>() / s;
  rhs.tail(Mm) = Yd;
  const VecXc x = hypermatrix(s).partialPivLu().solve(rhs);
  Q = x.head(N);
  U = x.tail(Mm);
}

void LaplaceServoSolver::timeDomain(double t, const VecX& q_init, const VecX& v_init,
                                    const std::function<VecXc(std::complex<double>)>& Yd, VecX& q, VecX& u, int nodes) const {
  if (!(t > 0)) throwBadInput("the Laplace inversion needs t > 0");
  // Fixed Talbot contour (Abate–Valkó): s(θ) = rθ(cot θ + i), r = 2M/(5t).
  const double r = 2.0 * nodes / (5.0 * t);
  VecXc Q, U;
  transform(r, q_init, v_init, Yd(r), Q, U);
  VecXc qs = 0.5 * std::exp(r * t) * Q, us = 0.5 * std::exp(r * t) * U;
  for (int k = 1; k < nodes; ++k) {
    const double th = k * M_PI / nodes, cot = std::cos(th) / std::sin(th);
    const std::complex<double> s(r * th * cot, r * th);
    const std::complex<double> factor = std::exp(t * s) * std::complex<double>(1.0, th + (th * cot - 1) * cot);
    transform(s, q_init, v_init, Yd(s), Q, U);
    qs += factor * Q;
    us += factor * U;
  }
  q = (r / nodes) * qs.real();
  u = (r / nodes) * us.real();
}

VecX LaplaceServoSolver::daeInput(const VecX& q, const VecX& qd, const VecX& ydd) const {
  if (!w_invertible_) throwBadInput("A M⁻¹ H is singular: the servo constraint does not have relative degree 2");
  return W_inv_ * (ydd + A_ * M_inv_ * (model_.B * qd + model_.K * q + model_.G));
}

VecX LaplaceServoSolver::acceleration(const VecX& q, const VecX& qd, const VecX& u) const {
  return M_inv_ * (model_.H * u - model_.B * qd - model_.K * q - model_.G);
}

}  // namespace trajkit::underactuated
