#pragma once
// Model-reference adaptive control of free motion (Nicosia–Tomei, spec/40 §4.1, (7.1)–(7.20)),
// case (ii): the reference model is the path itself, u_M = (q_a, q̇_a, q̈_a), x_M = (q_a, q̇_a),
// A_M1 = A_M2 = −I, B_M1 = [I I I]   (7.20). With e = x_M − x, y = P_L e (y2 its last n entries):
//   τ = (y2/(‖y2‖ + δ)) [k_u ‖u_M − T x‖ + k_d1 ‖Q(x)‖ + k_d2 ‖x‖ + k_d3] + k_i ∫ y2 dt
// (P_u = k_u I (7.10a), d of (7.10b) and the integral of (7.17); δ > 0 replaces the unit vector's
// division by ‖y2‖, spec/40 §4.1 [S]), Q = (ĥ(q̇), q̇) with ĥ all products q̇_i q̇_j, i ≤ j (7.5),
// T = [I_2n; 0] (7.9d). The drives are torque-commanded: R = S = I in (7.3), (7.9c).
#include <string>
#include <vector>

#include "trajkit/control/controller.hpp"
#include "trajkit/control/reference.hpp"
#include "trajkit/model/robot.hpp"

namespace trajkit {

/// The Lyapunov matrix P_L of (7.15) for a decoupled reference model (diagonal A_M1, A_M2 < 0 and
/// R* = blkdiag(R1*, R4*) with diagonal blocks > 0), by the corrected (7.19): the printed formulas
/// are its negative (they solve P A_M + A_Mᵀ P = +R*). Arguments are the diagonals.
MatX mracLyapunovMatrix(const VecX& A_M1, const VecX& A_M2, const VecX& R1, const VecX& R4);

/// The sufficient gain bounds (7.16) of case (ii) with f = sqrt(trace) (spec/40 §4.1): with
/// max_tr_H = max trace H(q), k_u ≥ p·max_tr_H·‖B_M1‖_F (p = 3n, ‖B_M1‖_F = √(3n)),
/// k_d1 ≥ max_tr_H · max ‖H⁻¹[Ĉ, N]‖_F, k_d2 ≥ 0 (Ã1 = 0), k_d3 ≥ max_tr_H · max ‖H⁻¹ĝ‖_F.
/// The maxima are taken over `configurations` (the bounds hold for the robot where q stays
/// within them); Ĉ(q) are the coefficients of h = Ĉ ĥ(q̇) + ĝ (7.4), N the viscous friction
/// G²B. Coulomb friction is outside the model class (7.7) and not covered.
struct MracGainBounds {
  double k_u = 0, k_d1 = 0, k_d2 = 0, k_d3 = 0;
  double max_trace_H = 0;     ///< max trace H(q) = max f(B1⁻¹)²
  double max_B1L1 = 0;        ///< max ‖H⁻¹[Ĉ, N]‖_F
  double max_B1L2 = 0;        ///< max ‖H⁻¹ĝ‖_F
};
MracGainBounds mracGainBounds(const Robot& model, const std::vector<VecX>& configurations);

struct MracGains {
  MatX P_L;            ///< 2n×2n solution of (7.15) for A_M of (7.20), e.g. mracLyapunovMatrix(−1, −1, R1*, R4*)
  double k_u = 0;      ///< P_u = k_u I_3n > 0
  double k_d1 = 0, k_d2 = 0, k_d3 = 0;  ///< ≥ 0 (7.10b)
  double k_i = 0;      ///< integral gain of (7.17), ≥ 0
  double delta = 1e-5; ///< ‖y2‖ + δ in the unit vector, > 0 (T-27 reaches ‖e(10)‖ = 1.1e-3 with 1e-5, 2.0e-3 with 1e-3);
                       ///< a sampled law needs δ ≥ mracSampledLayer(...).delta_min, or it chatters (see there)
};

/// The scalar of the unit-vector law (7.9c)–(7.10b): k_u ‖u_M − T x‖ + k_d1 ‖Q‖ + k_d2 ‖x‖ + k_d3
/// with u_M − T x = (e, q̈_a) (7.9d), e = x_M − x (2n), Q = (ĥ(q̇), q̇) (7.5), (7.7), x = (q, q̇).
double mracMagnitude(const MracGains& g, const VecX& e, const VecX& qdda, const VecX& q, const VecX& qd);

/// The layer δ that the law sampled every Ts (zero-order hold) needs [S]. Inside ‖y2‖ ≲ δ the law
/// is linear, τ ≈ (M/δ) y2 with M = mracMagnitude, and one held sample changes y2 = J2 e_q + J4 ė
/// (the last n rows of P_L) by Δy2 ≈ −Ts J4 H⁻¹ τ, i.e. y2 ↦ (I − Ts (M/δ) J4 H⁻¹) y2. That map
/// does not overshoot (no eigenvalue below 0) iff δ ≥ Ts M λ_max(J4 H⁻¹), which holds for
///   δ ≥ delta_min = Ts · max M · max J4_ii / min λ_min(H(q)).
/// With a smaller δ the lightest axis (the smallest eigenvalue of H) falls into a period-2 cycle
/// of amplitude ≈ Ts M λ_max(H⁻¹)/2 − δ in which its torque alternates ±M every sample: its mean
/// torque is zero whatever its error, so that axis is not controlled at all (on puma560 with the
/// (7.16) gains: ±9100 N·m at joint 5, whose H55 ≈ 0.17 kg·m² is mostly the rotor's G²Jm, and a
/// 0.43 rad lag). M is taken along the reference with e = 0 (sampled at `samples` + 1 instants
/// of [t0, t0 + duration]) and the eigenvalues of the model's H at those configurations.
struct MracSampledLayer {
  double delta_min = 0;      ///< the δ bound above
  double max_magnitude = 0;  ///< max M along the reference (e = 0)
  double min_eig_H = 0;      ///< min over the reference of λ_min(H(q_a))
};
MracSampledLayer mracSampledLayer(const Robot& model, const Reference& ref, const MracGains& g, double Ts, double t0,
                                  double duration, int samples = 200);

class MracNicosiaTomei final : public Controller {
 public:
  /// `dof` joints; the reference has dimension dof. Throws BadInput on inconsistent sizes or
  /// gains (P_L not 2n×2n, negative gains, δ ≤ 0).
  MracNicosiaTomei(int dof, Reference reference, MracGains gains);
  void reset() override;
  void compute(double t, const VecX& q, const VecX& qd, VecX& tau) override;
  /// y2 (n), ‖e‖ (1), ∫y2 (n).
  std::vector<std::string> signalNames() const override;
  void signals(VecX& out) const override;

 private:
  int n_;
  Reference ref_;
  MracGains g_;
  VecX qa_, qda_, qdda_, e_, y2_, integral_;
  double err_ = 0, t_prev_ = 0;
  bool started_ = false;
};

}  // namespace trajkit
