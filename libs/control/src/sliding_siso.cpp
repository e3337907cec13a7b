#include "trajkit/control/sliding_siso.hpp"

#include <algorithm>
#include <cmath>

#include "trajkit/control/free_motion.hpp"
#include "trajkit/control/gain_checks.hpp"
#include "trajkit/core/error.hpp"
#include "trajkit/dynamics/crba.hpp"
#include "trajkit/dynamics/rnea.hpp"

namespace trajkit {

SisoSlidingLaw::SisoSlidingLaw(SisoSlidingOptions options) : o_(options) {
  auto positive = [](double v) { return v > 0 && std::isfinite(v); };
  if (!positive(o_.lambda)) throwBadInput("SisoSlidingLaw: lambda must be > 0");
  if (!positive(o_.eta)) throwBadInput("SisoSlidingLaw: eta must be > 0 (5.100)");
  if (!(o_.phi >= 0) || !std::isfinite(o_.phi)) throwBadInput("SisoSlidingLaw: phi must be >= 0");
  if (!(o_.phi_min >= 0) || !std::isfinite(o_.phi_min)) throwBadInput("SisoSlidingLaw: phi_min must be >= 0");
  if (!positive(o_.b_min) || !positive(o_.b_max)) throwBadInput("SisoSlidingLaw: b_min and b_max must be > 0 (5.128)");
  if (o_.b_max < o_.b_min) throwBadInput("SisoSlidingLaw: b_max must be >= b_min (5.128)");
  b_hat_ = std::sqrt(o_.b_min * o_.b_max);  // (5.129)
  beta_ = std::sqrt(o_.b_max / o_.b_min);   // (5.130)
}

void SisoSlidingLaw::reset() {
  started_ = false;
  integral_ = 0;
}

void SisoSlidingLaw::compute(const SisoSlidingInput& in, SisoSlidingOutput& out) {
  const double l = o_.lambda, b = beta_;
  const double e = in.ya - in.y, ed = in.yda - in.yd;  // ỹ = y_a − y (5.98)
  const bool balance = o_.phi_mode == BoundaryLayerMode::Balance;
  // k(x_a): on the reference the surface terms of û vanish, û(x_a) = ÿ_a − f̂(x_a).
  const double k_a = b * (in.F_a + o_.eta) + (b - 1) * std::abs(in.ydda - in.f_hat_a);  // (5.127) at x_a
  if (!started_) {
    integral_ = 0;
    s0_ = ed + 2 * l * e;  // ỹ̇(0) + 2λỹ(0) of (5.117)
    if (balance) {
      phi_ = b * k_a / l;  // φ(0) = β_d k(x_a(0))/λ (§2.3.4 [S])
      phi_min_ = o_.phi_min > 0 ? o_.phi_min : 1e-3 * phi_;
      phi_ = std::max(phi_, phi_min_);
    }
  } else {
    const double dt = in.t - t_prev_;
    integral_ += 0.5 * dt * (e + e_prev_);  // ∫ỹ, trapezoidal over the sample interval
    if (balance) phi_ = std::max(phi_min_, phi_ + dt * phidot_);  // forward Euler of φ̇ of the last sample
  }
  started_ = true;
  t_prev_ = in.t;
  e_prev_ = e;

  double s, u_hat;
  if (o_.surface == SlidingSurface::Integral) {
    s = ed + 2 * l * e + l * l * integral_ - s0_;           // (5.117)
    u_hat = in.ydda - in.f_hat + 2 * l * ed + l * l * e;   // (5.115)
  } else {
    s = ed + l * e;                        // (5.103), (5.120)
    u_hat = in.ydda - in.f_hat + l * ed;   // (5.106), (5.123)
  }
  const double k = b * (in.F + o_.eta) + (b - 1) * std::abs(u_hat);  // (5.127); F + η for β = 1 (5.111)
  double k_tilde = k, phi = o_.phi;
  if (balance) {
    // Branch by the sign of φ̇: (5.155) if β k(x_a) ≥ λφ, else (5.156).
    phidot_ = b * k_a >= l * phi_ ? b * k_a - l * phi_ : k_a / b - (l / (b * b)) * phi_;
    k_tilde = phidot_ > 0 ? k - phidot_ / b : k - b * phidot_;  // (5.151), (5.153); k − φ̇ for β = 1 (5.143)
    phi = phi_;
  } else {
    phidot_ = 0;
  }
  out.u = (u_hat + k_tilde * saturation(s, phi)) / b_hat_;  // (5.122), (5.144)
  out.s = s;
  out.phi = phi;
  out.phidot = phidot_;
  out.k = k;
  out.k_tilde = k_tilde;
  out.u_hat = u_hat;
}

namespace {

double jointInertia(const Robot& model, const DynamicsOptions& terms) {
  if (model.dof() != 1)
    throwBadInput("SlidingSiso: the SISO law needs a robot with one joint, got " + std::to_string(model.dof()));
  return crba<double>(model, VecX::Zero(1), terms)(0, 0);  // constant for one joint
}

SisoSlidingOptions withBounds(SisoSlidingOptions o, const SlidingSisoBounds& b, double H) {
  if (b.b_min == 0 && b.b_max == 0) {
    o.b_min = o.b_max = 1 / H;  // b = 1/H of the model
  } else {
    o.b_min = b.b_min;
    o.b_max = b.b_max;
  }
  return o;
}

}  // namespace

SlidingSiso::SlidingSiso(const Robot& model, Reference reference, SisoSlidingOptions options, SlidingSisoBounds bounds,
                         DynamicsOptions terms)
    : model_(model),
      ref_(std::move(reference)),
      F_(bounds.F),
      terms_(terms),
      ws_(model),
      law_(withBounds(options, bounds, jointInertia(model, terms))),
      H_(jointInertia(model, terms)) {
  requireReferenceDim(ref_.dim(), 1, "SlidingSiso", "joints");
  if (!(F_ >= 0) || !std::isfinite(F_)) throwBadInput("SlidingSiso: the bound F must be >= 0 (5.110)");
  qa_ = qda_ = qdda_ = h_ = VecX::Zero(1);
}

void SlidingSiso::reset() { law_.reset(); }

void SlidingSiso::compute(double t, const VecX& q, const VecX& qd, VecX& tau) {
  ref_.evaluate(t, qa_, qda_, qdda_);
  SisoSlidingInput in;
  in.t = t;
  in.y = q[0];
  in.yd = qd[0];
  in.ya = qa_[0];
  in.yda = qda_[0];
  in.ydda = qdda_[0];
  nonLinearEffects<double>(model_, q, qd, ws_, h_, terms_);
  in.f_hat = -h_[0] / H_;  // f̂ = −ĥ/Ĥ
  nonLinearEffects<double>(model_, qa_, qda_, ws_, h_, terms_);
  in.f_hat_a = -h_[0] / H_;
  in.F = in.F_a = F_;
  law_.compute(in, out_);
  tau[0] = out_.u;
}

void SlidingSiso::signals(VecX& out) const {
  out.resize(2);
  out << out_.s, out_.phi;
}

}  // namespace trajkit
