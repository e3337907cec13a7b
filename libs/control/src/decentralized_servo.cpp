#include "trajkit/control/decentralized_servo.hpp"

#include <cmath>

#include "trajkit/core/error.hpp"
#include "trajkit/dynamics/crba.hpp"
#include "trajkit/dynamics/rnea.hpp"

namespace trajkit {

ServoDesign designServo(const DcMotorParams& p, double Dbar, double f0struct, double Theta0_star, double Theta_set) {
  if (!(p.Theta > 0) || !(p.nu > 0) || !(p.c2 > 0) || !(p.R > 0) || !(p.f_m >= 0) || !(p.f_gear >= 0) || !(p.c1 >= 0))
    throwBadInput("designServo: Theta, nu, c2, R must be > 0 and f_m, f_gear, c1 >= 0");
  if (!(Dbar >= 0) || !(f0struct > 0) || !(Theta0_star > 0) || !(Theta_set > 0))
    throwBadInput("designServo: Dbar >= 0, f0struct, Theta0_star and Theta_set > 0 are needed");
  ServoDesign d;
  d.Theta_star = p.Theta + Dbar / (p.nu * p.nu);  // (5.24)
  d.f = p.f_m + p.f_gear / (p.nu * p.nu);          // (5.25)
  d.Am = p.c2 / p.R;
  d.Ae = M_PI * M_PI * f0struct * f0struct * p.nu * Theta0_star / d.Am;  // (5.48)
  d.G = 2 * M_PI * f0struct * std::sqrt(Theta0_star);                    // (5.50) [E]
  d.Av = (d.G * std::sqrt(Theta_set) - d.f) / d.Am;                      // (5.51)
  d.Av_impl = d.Av - p.c1;
  const double damping = d.f + d.Av * d.Am;
  d.omega0 = std::sqrt(d.Ae * d.Am / (p.nu * d.Theta_star));                       // (5.44)
  d.xi = damping / (2 * std::sqrt(d.Theta_star * d.Ae * d.Am / p.nu));             // (5.45)
  d.K = d.Ae * d.Am / (p.nu * damping);                                             // (5.42)
  d.Tv = d.Theta_star / damping;                                                    // (5.39)
  return d;
}

VecX meanInertiaDiagonal(const Robot& model, const MatX& q) {
  DynamicsOptions rigid;
  rigid.armature = Armature::none;
  VecX sum = VecX::Zero(model.dof());
  for (Eigen::Index k = 0; k < q.rows(); ++k) sum += crba<double>(model, VecX(q.row(k).transpose()), rigid).diagonal();
  return sum / static_cast<double>(std::max<Eigen::Index>(1, q.rows()));
}

DecentralizedServo::DecentralizedServo(const Robot& model, Reference reference, std::vector<DcMotorParams> motors,
                                       std::vector<ServoDesign> designs, VecX Dbar, ServoFeedforward ff)
    : model_(model), ref_(std::move(reference)), m_(std::move(motors)), d_(std::move(designs)), Dbar_(std::move(Dbar)), ff_(ff),
      ws_(model), load_stage_(ff.load_period) {
  const int n = model_.dof();
  if (ref_.dim() != n || static_cast<int>(m_.size()) != n || static_cast<int>(d_.size()) != n || Dbar_.size() != n)
    throwBadInput("DecentralizedServo: the reference, motors, designs and Dbar need one entry per joint (" + std::to_string(n) + ")");
  rigid_.friction = false;
  H_ = MatX::Zero(n, n);
  qa_ = qda_ = qdda_ = Fstar_ = h_ = VecX::Zero(n);
}

void DecentralizedServo::compute(double t, const VecX& q, const VecX& qd, VecX& tau) {
  ref_.evaluate(t, qa_, qda_, qdda_);
  const int n = model_.dof();
  if (ff_.load && load_stage_.due(t)) {
    // F*_i = F_i − (D̄_ii + ν²Θ) q̈_ai with F = H q̈_a + h(q, q̇) including the rotors (5.19), (5.23),
    // §1.3 [E]; on line at the measured (q, q̇) with q̈ ≈ q̈_a. Viscous friction is in the design (f).
    crba<double>(model_, q, ws_, H_, rigid_);
    nonLinearEffects<double>(model_, q, qd, ws_, h_, rigid_);
    Fstar_.noalias() = H_ * qdda_;
    Fstar_ += h_;
    for (int i = 0; i < n; ++i) {
      const DcMotorParams& m = m_[static_cast<std::size_t>(i)];
      Fstar_[i] -= (Dbar_[i] + m.nu * m.nu * m.Theta) * qdda_[i];
    }
  }
  for (int i = 0; i < n; ++i) {
    const DcMotorParams& m = m_[static_cast<std::size_t>(i)];
    const ServoDesign& d = d_[static_cast<std::size_t>(i)];
    double u = d.Ae * (qa_[i] - q[i]) - d.Av_impl * m.nu * qd[i];  // (5.36), tachometer on φ̇ = νq̇
    if (ff_.velocity) u += m.nu * (d.f / d.Am + d.Av) * qda_[i];   // (5.53)
    if (ff_.acceleration) u += m.nu * d.Theta_star / d.Am * qdda_[i];  // (5.55)
    if (ff_.load) u += Fstar_[i] / (m.nu * d.Am);                   // (5.57)
    tau[i] = m.nu * d.Am * (u - m.c1 * m.nu * qd[i]);               // (5.33), L_r = 0
  }
}

}  // namespace trajkit
