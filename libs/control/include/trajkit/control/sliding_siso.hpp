#pragma once
// Variable-structure (sliding-mode) control of a SISO second-order plant (spec/40 §2.3.1–2.3.4):
//   ÿ = f(x) + b(x) u,  x = (y, ẏ)                                         (5.97), n = 2
// with a simplified model f̂(x), a bound |f − f̂| ≤ F(x) (5.110) and gain bounds
// b_min ≤ b ≤ b_max (5.128), the sign law or a boundary layer of constant width or of the
// time-varying width of the balance condition (5.148), (5.155)–(5.156).
//
// SisoSlidingLaw is the law on plain numbers (the caller evaluates f̂ and F, so any plant fits,
// also the time-varying ones of T-11…T-13); SlidingSiso is the Controller of a 1-DOF robot
// (ÿ = (τ − h)/H: f = −h/H, b = 1/H) with the estimated model's f̂ = −ĥ/Ĥ.
#include "trajkit/control/controller.hpp"
#include "trajkit/control/reference.hpp"
#include "trajkit/dynamics/options.hpp"
#include "trajkit/dynamics/workspace.hpp"
#include "trajkit/model/robot.hpp"

namespace trajkit {

enum class SlidingSurface {
  Proportional,  ///< s = ỹ̇ + λỹ  (5.103), (5.120)
  Integral,      ///< s = ỹ̇ + 2λỹ + λ²∫ỹ − ỹ̇(0) − 2λỹ(0)  (5.112), (5.117): s(0) = 0
};

enum class BoundaryLayerMode {
  Constant,  ///< φ fixed (φ = 0: the sign law (5.105), (5.122))
  Balance,   ///< φ(t) from φ̇ + λφ = βk(x_a) (5.148), (5.155) or φ̇ + (λ/β²)φ = k(x_a)/β (5.156)
};

struct SisoSlidingOptions {
  double lambda = 0;  ///< λ > 0 of the surface, 1/s
  double eta = 0;     ///< η > 0 of the sliding condition sṡ ≤ −η|s| (5.100)
  double phi = 0;     ///< Constant: the layer width φ ≥ 0 (0: sign law); Balance: not used
  BoundaryLayerMode phi_mode = BoundaryLayerMode::Constant;
  /// Balance: the floor φ_min > 0 of φ(t) (§2.3.4 [S]); 0 (default): 1e-3 φ(0).
  double phi_min = 0;
  SlidingSurface surface = SlidingSurface::Proportional;
  /// Bounds of the input gain b (5.128), 0 < b_min ≤ b_max: b̂ = sqrt(b_min b_max) (5.129),
  /// β = sqrt(b_max/b_min) (5.130). Default 1, 1 (known gain b = 1, Example 5.2).
  double b_min = 1, b_max = 1;
};

/// One sample of the law: the measured state, the reference and the model at x and at x_a.
struct SisoSlidingInput {
  double t = 0;
  double y = 0, yd = 0;               ///< measured x = (y, ẏ)
  double ya = 0, yda = 0, ydda = 0;   ///< reference y_a, ẏ_a, ÿ_a
  double f_hat = 0, F = 0;            ///< f̂(x) and the bound F(x) ≥ |f − f̂| (5.110)
  double f_hat_a = 0, F_a = 0;        ///< the same on the reference state x_a (balance condition)
};

struct SisoSlidingOutput {
  double u = 0;       ///< the control input
  double s = 0;       ///< the sliding variable
  double phi = 0;     ///< the layer width in use (0: sign law)
  double phidot = 0;  ///< φ̇ (Balance), 0 otherwise
  double k = 0;       ///< k(x) = β(F + η) + (β − 1)|û|  (5.127); F + η for β = 1 (5.111)
  double k_tilde = 0; ///< the gain applied: k̃ = k − β⁻¹φ̇ (φ̇ > 0) or k − βφ̇ (5.150)–(5.153); k when φ is constant
  double u_hat = 0;   ///< û (5.106), (5.115), (5.123)
};

/// u = b̂⁻¹{û + k̃ sat(s/φ)} (5.122), (5.144), sampled: compute() once per control instant, in
/// increasing t. The integral of ỹ (integral surface) and φ(t) (Balance) advance by forward
/// Euler over the sample interval. No heap allocation in compute() (RT-1).
class SisoSlidingLaw {
 public:
  /// Throws BadInput on λ, η ≤ 0, φ < 0, b_min ≤ 0 or b_max < b_min.
  explicit SisoSlidingLaw(SisoSlidingOptions options);
  const SisoSlidingOptions& options() const { return o_; }
  double bHat() const { return b_hat_; }  ///< (5.129)
  double beta() const { return beta_; }   ///< (5.130)
  /// Clears the integral and the layer (the next compute() is the first sample again).
  void reset();
  void compute(const SisoSlidingInput& in, SisoSlidingOutput& out);

 private:
  SisoSlidingOptions o_;
  double b_hat_ = 1, beta_ = 1;
  bool started_ = false;
  double t_prev_ = 0, integral_ = 0, s0_ = 0, e_prev_ = 0;
  double phi_ = 0, phidot_ = 0, phi_min_ = 0;
};

/// The bounds of the robot form: |f − f̂| ≤ F (a constant) and b_min ≤ 1/H ≤ b_max; 0, 0 for
/// the gain bounds (default) takes b_min = b_max = 1/Ĥ (the model's inertia as exact, β = 1).
struct SlidingSisoBounds {
  double F = 0;
  double b_min = 0, b_max = 0;
};

/// sliding_siso on a 1-DOF robot (one revolute or prismatic joint): H is a constant, so
/// ÿ = f + bτ with f = −h(q, q̇)/H and b = 1/H, and the estimated model gives f̂ = −ĥ/Ĥ
/// (gravity, friction and the rotor terms as in `terms`); τ = u of SisoSlidingLaw.
class SlidingSiso final : public Controller {
 public:
  /// `model`: the controller's 1-DOF model; `reference`: one coordinate; options.b_min/b_max
  /// are replaced by `bounds`. Throws BadInput.
  SlidingSiso(const Robot& model, Reference reference, SisoSlidingOptions options, SlidingSisoBounds bounds,
              DynamicsOptions terms = {});
  void reset() override;
  void compute(double t, const VecX& q, const VecX& qd, VecX& tau) override;
  /// s, phi
  std::vector<std::string> signalNames() const override { return {"s", "phi"}; }
  void signals(VecX& out) const override;
  const SisoSlidingLaw& law() const { return law_; }
  double inertia() const { return H_; }  ///< Ĥ of the model

 private:
  Robot model_;
  Reference ref_;
  double F_;
  DynamicsOptions terms_;
  DynamicsWorkspace ws_;
  SisoSlidingLaw law_;
  SisoSlidingOutput out_;
  double H_ = 0;
  VecX qa_, qda_, qdda_, h_;
};

}  // namespace trajkit
