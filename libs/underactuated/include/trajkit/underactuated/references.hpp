#pragma once
// Smooth planar references (two components): the joint pair (q1, q2) or the end-effector
// position, with their first two time derivatives.
#include <memory>

#include "trajkit/underactuated/space_robot.hpp"

namespace trajkit::underactuated {

class Path2 {
 public:
  virtual ~Path2() = default;
  /// Value, rate and acceleration at time t.
  virtual void evaluate(double t, Vec2& p, Vec2& v, Vec2& a) const = 0;
};

/// The cosine ramp s(t) = (1 − cos(π t/T))/2 on [0, T], 1 after (zero rate at both ends).
struct CosineRamp {
  double T = 1;
  void evaluate(double t, double& s, double& sd, double& sdd) const;
};

/// from + (to − from) s(t): e.g. q_a,d(t) = (0.5(1−cos t), −0.25(1−cos t)) of spec/60 §5.3 is
/// from 0 to (1, −0.5) with T = π.
class RampPath final : public Path2 {
 public:
  RampPath(const Vec2& from, const Vec2& to, double T);
  void evaluate(double t, Vec2& p, Vec2& v, Vec2& a) const override;

 private:
  Vec2 from_, to_;
  CosineRamp ramp_;
};

/// The arc c + R(Δ s(t)) (start − c): rotation by the angle Δ about the centre c.
class ArcPath final : public Path2 {
 public:
  ArcPath(const Vec2& start, const Vec2& centre, double angle, double T);
  void evaluate(double t, Vec2& p, Vec2& v, Vec2& a) const override;

 private:
  Vec2 start_, centre_;
  double angle_;
  CosineRamp ramp_;
};

}  // namespace trajkit::underactuated
