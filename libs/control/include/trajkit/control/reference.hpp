#pragma once
// Reference signals of the controllers (spec/40 §8 `Trajectory`): a vector x_a(t) with its
// first two derivatives (joint q_a, q̇_a, q̈_a or Cartesian p_a, ṗ_a, p̈_a), optionally with a
// force reference F_a(t).
#include <functional>

#include "trajkit/core/types.hpp"

namespace trajkit {

class Reference {
 public:
  using Function = std::function<void(double t, VecX& x, VecX& xd, VecX& xdd)>;

  Reference() = default;
  /// Samples: row k of x, xd, xdd at t[k] (strictly increasing, at least one row). Between two
  /// samples the reference is the quintic Hermite interpolant of (x, ẋ, ẍ) at both ends, so
  /// x_a, ẋ_a, ẍ_a are consistent derivatives of one C² curve (a computed-torque loop tracks
  /// the interpolant exactly). Before t[0] it is the first sample, after the last sample x is
  /// held with ẋ = ẍ = 0. Throws BadInput on inconsistent sizes or non-increasing times.
  Reference(VecX t, MatX x, MatX xd, MatX xdd);
  /// An analytic reference of dimension `dim`.
  Reference(int dim, Function f, double duration);

  int dim() const { return dim_; }
  double startTime() const { return t_.size() ? t_[0] : 0.0; }
  /// The sampled span (or the analytic reference's duration).
  double duration() const { return duration_; }
  /// x_a(t), ẋ_a(t), ẍ_a(t) into preallocated vectors of size dim() (no allocation).
  void evaluate(double t, VecX& x, VecX& xd, VecX& xdd) const;

  /// Force reference F_a(t) (e.g. [f_x, f_y, f_z]), linearly interpolated between samples and
  /// held outside them; none by default.
  void setForce(VecX t, MatX f);
  bool hasForce() const { return ft_.size() > 0; }
  int forceDim() const { return static_cast<int>(f_.cols()); }
  void force(double t, VecX& f) const;

 private:
  int dim_ = 0;
  double duration_ = 0;
  VecX t_;
  MatX x_, xd_, xdd_;
  Function fn_;
  VecX ft_;
  MatX f_;
};

}  // namespace trajkit
