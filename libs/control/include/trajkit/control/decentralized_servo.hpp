#pragma once
// Decentralized joint servos with DC motors (spec/40 §1.3, §2.1): the design rules
// (5.46)–(5.51) and the controller (5.36) with the feedforward terms (5.53), (5.55), (5.57).
// The current loop is not modelled: L_r = 0 (RT-3), so the motor's joint-side torque is
//   τ_i = ν_i A_m,i (u_i − c1_i ν_i q̇_i),  A_m = c2/R_r        (5.33)
// with the back-EMF evaluated at the control instants (held with the voltage). The rotor
// inertia ν²Θ and the viscous friction ν²f_m are the robot's actuator terms (Actuator::Jm, B,
// with ν = |G|), so the plant is the direct augmented form of §1.4 [S].
#include "trajkit/control/controller.hpp"
#include "trajkit/control/rate_group.hpp"
#include "trajkit/control/reference.hpp"
#include "trajkit/dynamics/options.hpp"
#include "trajkit/dynamics/workspace.hpp"
#include "trajkit/model/robot.hpp"

namespace trajkit {

/// One drive (§1.3): motor-side quantities; f_gear is the joint-side gear friction.
struct DcMotorParams {
  double Theta = 0;   ///< rotor inertia Θ, kg·m²
  double nu = 1;      ///< gear ratio ν > 0
  double f_m = 0;     ///< motor viscous friction, N·m·s
  double f_gear = 0;  ///< gear viscous friction (joint side), N·m·s
  double c1 = 0;      ///< back-EMF constant, V·s
  double c2 = 0;      ///< torque constant, N·m/A
  double R = 1;       ///< rotor resistance R_r, Ω
};

struct ServoDesign {
  double Theta_star = 0;  ///< Θ* = Θ + D̄/ν² (5.24)
  double f = 0;           ///< f = f_m + f_gear/ν² (5.25)
  double Am = 0;          ///< A_m = c2/R_r
  double Ae = 0;          ///< (5.48)
  double G = 0;           ///< (5.50), corrected: 2π f_0struct sqrt(Θ0*)
  double Av = 0;          ///< merged A_v (5.51), with Θ*_set
  double Av_impl = 0;     ///< A_v − c1 (the tachometer gain actually implemented)
  double omega0 = 0;      ///< (5.44) at Θ*
  double xi = 0;          ///< (5.45) at Θ* (= sqrt(Θ*_set/Θ*))
  double K = 0;           ///< loop gain (5.42)
  double Tv = 0;          ///< (5.39)
};

/// The design of §2.1.2 for mean load D̄ (joint side, kg·m²), lowest structural resonance
/// f0struct (Hz) measured at Θ0* and the A_v set for Θ*_set (both motor side; pass Θ* for
/// ξ = 1). Throws BadInput for non-positive parameters.
ServoDesign designServo(const DcMotorParams& p, double Dbar, double f0struct, double Theta0_star, double Theta_set);

struct ServoFeedforward {
  bool velocity = false;      ///< û_v = ν(f/A_m + A_v) q̇_a      (5.53)
  bool acceleration = false;  ///< û_a = (νΘ*/A_m) q̈_a           (5.55)
  bool load = false;          ///< û* = F*/(ν A_m), F* on line from the model at (q, q̇, q̈_a)  (5.57), §1.3 [E]
  double load_period = 0;     ///< recompute F* every this many s and hold it (RT-2: 30–60 ms); 0: every call
};

/// u_i = A_e,i (q_ai − q_i) − A_v,impl,i ν_i q̇_i + û_i   (5.36), torque as in the header comment.
class DecentralizedServo final : public Controller {
 public:
  /// One motor and one design per joint; `model` (for the load feedforward) and D̄ per joint.
  DecentralizedServo(const Robot& model, Reference reference, std::vector<DcMotorParams> motors,
                     std::vector<ServoDesign> designs, VecX Dbar, ServoFeedforward ff);
  void reset() override { load_stage_.reset(); }
  void compute(double t, const VecX& q, const VecX& qd, VecX& tau) override;

 private:
  Robot model_;
  Reference ref_;
  std::vector<DcMotorParams> m_;
  std::vector<ServoDesign> d_;
  VecX Dbar_;
  ServoFeedforward ff_;
  DynamicsWorkspace ws_;
  MatX H_;
  VecX qa_, qda_, qdda_, Fstar_, h_;
  RateGroup load_stage_;
  DynamicsOptions rigid_;  // the model's H and h with the rotors, without friction (in the design)
};

/// D̄_ii: the mean of H_ii(q) (links only) over the rows of q (5.22).
VecX meanInertiaDiagonal(const Robot& model, const MatX& q);

}  // namespace trajkit
