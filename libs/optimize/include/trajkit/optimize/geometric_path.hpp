#pragma once
// Geometric joint paths q(s), s ∈ [s_0, s_end], for time-optimal path parameterisation
// (spec/70 §O4.1, §O11): a line, a polyline whose interior waypoints are corners (the motion
// stops there), cubic splines (natural, clamped, not-a-knot) through waypoints at given knots,
// quintic Hermite interpolation of samples (q, q′, q″), and a timed trajectory — the sampled
// q(t) of any planner — taken as the path with s = t/T.
#include <memory>
#include <span>
#include <vector>

#include "trajkit/core/types.hpp"
#include "trajkit/planning/sampling.hpp"

namespace trajkit::optimize {

class GeometricPath {
 public:
  virtual ~GeometricPath() = default;
  virtual int dof() const = 0;
  virtual double sStart() const { return 0.0; }
  virtual double sEnd() const = 0;
  /// q(s), q′(s), q″(s) (sized by the caller or resized here). At a breakpoint the
  /// derivatives are those of the piece that starts there (right-continuous), at sEnd() those
  /// of the last piece.
  virtual void eval(double s, VecX& q, VecX& dq, VecX& ddq) const = 0;
  /// The derivatives of the piece that ends at s (left limits); differs from eval() only at
  /// corners.
  virtual void evalBefore(double s, VecX& q, VecX& dq, VecX& ddq) const { eval(s, q, dq, ddq); }
  /// eval() at every parameter of `s` (increasing for speed, any order allowed) into the
  /// columns of q, dq, ddq (resized to dof() × s.size()): the same values, but the splines
  /// move their piece index along instead of searching for every point. The default calls eval().
  virtual void evalMany(std::span<const double> s, MatX& q, MatX& dq, MatX& ddq) const;
  /// Where the path's pieces join (knots, sample points), sStart() and sEnd() included.
  virtual std::vector<double> breakpoints() const { return {sStart(), sEnd()}; }
  /// Interior breakpoints where q′ is discontinuous: the parameterisation must stop there.
  virtual std::vector<double> corners() const { return {}; }
};

/// q(s) = q0 + s (q1 − q0), s ∈ [0, 1].
class LinePath final : public GeometricPath {
 public:
  LinePath(VecX q0, VecX q1);
  int dof() const override { return static_cast<int>(q0_.size()); }
  double sEnd() const override { return 1.0; }
  void eval(double s, VecX& q, VecX& dq, VecX& ddq) const override;
  void evalMany(std::span<const double> s, MatX& q, MatX& dq, MatX& ddq) const override;

 private:
  VecX q0_, dq_;
};

/// Knots of a path through m + 1 waypoints.
enum class KnotSpacing {
  Uniform,  ///< s_j = j/m
  Chord,    ///< s_j ∝ cumulative Euclidean joint-space distance, s_m = 1
};
/// s_0 = 0 < … < s_m = 1 for the rows of `waypoints` (m + 1 × n). Chord spacing needs
/// distinct consecutive waypoints (BadInput otherwise).
std::vector<double> makeKnots(const MatX& waypoints, KnotSpacing spacing);

/// Straight segments between consecutive waypoints (rows of `waypoints`) at knots s_j, linear
/// in s on each; every interior waypoint is a corner.
class PolylinePath final : public GeometricPath {
 public:
  PolylinePath(MatX waypoints, std::vector<double> knots);
  int dof() const override { return static_cast<int>(w_.cols()); }
  double sStart() const override { return s_.front(); }
  double sEnd() const override { return s_.back(); }
  void eval(double s, VecX& q, VecX& dq, VecX& ddq) const override;
  void evalBefore(double s, VecX& q, VecX& dq, VecX& ddq) const override;
  std::vector<double> breakpoints() const override { return s_; }
  std::vector<double> corners() const override;

 private:
  void evalSegment(int j, double s, VecX& q, VecX& dq, VecX& ddq) const;
  MatX w_;
  std::vector<double> s_;
};

/// Boundary conditions of a cubic spline.
enum class SplineBc {
  Natural,   ///< q″ = 0 at both ends
  Clamped,   ///< q′ given at both ends (default zero)
  NotAKnot,  ///< q‴ continuous at the second and the second-to-last knot
};

/// The C² interpolating cubic spline through the rows of `waypoints` at strictly increasing
/// `knots` (one per waypoint). Clamped end slopes default to zero. Not-a-knot with three
/// waypoints is the interpolating parabola, with two the line.
class CubicSplinePath final : public GeometricPath {
 public:
  CubicSplinePath(const MatX& waypoints, std::vector<double> knots, SplineBc bc, const VecX& dq_start = VecX(),
                  const VecX& dq_end = VecX());
  int dof() const override { return n_; }
  double sStart() const override { return s_.front(); }
  double sEnd() const override { return s_.back(); }
  void eval(double s, VecX& q, VecX& dq, VecX& ddq) const override;
  void evalMany(std::span<const double> s, MatX& q, MatX& dq, MatX& ddq) const override;
  std::vector<double> breakpoints() const override { return s_; }
  /// Coefficients of piece j: q = c0 + c1 t + c2 t² + c3 t³, t = s − s_j; a 4 × n block.
  const MatX& coefficients() const { return coef_; }

 private:
  int n_ = 0;
  std::vector<double> s_;
  MatX coef_;  ///< 4·m × n: rows 4j..4j+3 are c0..c3 of piece j
};

/// Quintic Hermite interpolation of samples (s_j, q_j, q′_j, q″_j): C², exact for polynomials
/// of degree ≤ 5 between samples.
class HermitePath final : public GeometricPath {
 public:
  /// Rows of q, dq, ddq are the samples at s (strictly increasing, at least 2).
  HermitePath(std::vector<double> s, const MatX& q, const MatX& dq, const MatX& ddq);
  int dof() const override { return n_; }
  double sStart() const override { return s_.front(); }
  double sEnd() const override { return s_.back(); }
  void eval(double s, VecX& q, VecX& dq, VecX& ddq) const override;
  void evalMany(std::span<const double> s, MatX& q, MatX& dq, MatX& ddq) const override;
  std::vector<double> breakpoints() const override { return s_; }

 private:
  int n_ = 0;
  std::vector<double> s_;
  MatX coef_;  ///< 6·m × n: c0..c5 of piece j
};

/// A sampled path (a CSV file's columns s, q1..qn): the not-a-knot cubic spline through the
/// samples (natural with fewer than four). With derivative columns use HermitePath.
std::unique_ptr<GeometricPath> sampledPath(std::vector<double> s, const MatX& q);

/// The joint motion of a timed trajectory (a planner's trajectory.csv: t, q, q̇, q̈) as a
/// geometric path, s = (t − t_0)/T over the moving part: samples at rest at the start and at
/// the end (q̇ = q̈ = 0 and q unchanged) are dropped, so that the path does not end on a
/// stationary piece. q′(s) = T q̇(t), q″(s) = T² q̈(t); quintic Hermite between samples (exact
/// where the plan is a polynomial of degree ≤ 5 between two samples).
class TimedTrajectoryPath final : public GeometricPath {
 public:
  explicit TimedTrajectoryPath(const SampledTrajectory& trajectory);
  int dof() const override { return hermite_->dof(); }
  double sEnd() const override { return 1.0; }
  void eval(double s, VecX& q, VecX& dq, VecX& ddq) const override { hermite_->eval(s, q, dq, ddq); }
  void evalMany(std::span<const double> s, MatX& q, MatX& dq, MatX& ddq) const override { hermite_->evalMany(s, q, dq, ddq); }
  std::vector<double> breakpoints() const override { return hermite_->breakpoints(); }
  /// The moving part's time span in the trajectory: [t_first, t_first + T].
  double timeStart() const { return t0_; }
  double timeSpan() const { return T_; }
  int samplesUsed() const { return used_; }

 private:
  std::unique_ptr<HermitePath> hermite_;
  double t0_ = 0, T_ = 0;
  int used_ = 0;
};

}  // namespace trajkit::optimize
