#pragma once
// Values of the collocation NLP on a vector z laid out by Transcription (spec/70 §O2.3–§O2.9,
// §O3.1): constraints g(z), the Jacobian values in the structure's order, the objective and
// its gradient. No solver involved: tests check them against finite differences.
#include <vector>

#include "trajkit/dynamics/options.hpp"
#include "trajkit/model/robot.hpp"
#include "trajkit/optimize/collocation_problem.hpp"
#include "trajkit/optimize/derivatives.hpp"
#include "trajkit/optimize/objective.hpp"
#include "trajkit/optimize/transcription.hpp"

namespace trajkit::optimize {

class CollocationFunctions {
 public:
  /// The transcription and robot must outlive this object. `jet_size` as in
  /// InverseDynamicsJacobian (0 = automatic).
  CollocationFunctions(const Transcription& transcription, const Robot& robot, const DynamicsOptions& dynamics,
                       const ObjectiveWeights& weights, const ObjectiveScales& scales, int jet_size = 0);

  const Transcription& transcription() const { return tr_; }
  /// The tool-frame targets of the transcription's frame row blocks, in the same order.
  void setFrameTargets(std::vector<FrameTarget> targets);

  /// g(z): dynamics rows tau − ID, defects, frame rows, then Σ_{φ<v} T_φ per timed via and Σ T_φ.
  void constraints(const double* z, double* g);
  /// Jacobian values in the order of Transcription::jacobianRows/Cols.
  void jacobian(const double* z, double* values);
  ObjectiveTerms objectiveTerms(const double* z) const;
  double objective(const double* z) const { return objectiveTerms(z).value; }
  void gradient(const double* z, double* grad) const;

  /// Phase step h_φ = T_φ / N_φ at z.
  double step(const double* z, int phase) const { return z[phase] / tr_.phaseIntervals(phase); }
  /// q̈ at every point (rows = points) for the FD form: FD(q_p, qd_p, tau_p); the ID form's
  /// qdd variables otherwise.
  MatX accelerations(const double* z);
  /// The objective is nonlinear in tau (energy or torque regularisation present).
  bool objectiveUsesTorque() const { return weights_.energy + weights_.reg_torque > 0; }

 private:
  const Transcription& tr_;
  const Robot& robot_;
  ObjectiveWeights weights_;
  ObjectiveScales scales_;
  InverseDynamicsJacobian id_;
  /// q̈_i of point p: the variable (ID form) or FD(q_p, qd_p, tau_p) from the last
  /// forwardAccelerations (FD form).
  double acc(const double* z, int p, int i) const {
    return tr_.forward() ? acc_[static_cast<std::size_t>(p * tr_.dof() + i)] : z[tr_.qddIndex(p, i)];
  }
  void forwardAccelerations(const double* z, bool derivatives);
  void idJacobian(const double* z, double* values);
  void forwardJacobian(const double* z, double* values);

  std::vector<double> tau_, dtau_, acc_, dacc_;
  std::vector<FrameTarget> frames_;
};

}  // namespace trajkit::optimize
