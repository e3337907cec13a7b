// Clearance constraints for the optimiser (spec/80 §S4.5); see clearance_constraints.hpp.
#include "trajkit/collision/clearance_constraints.hpp"

#include <algorithm>

#include <Eigen/Geometry>

#include "trajkit/core/error.hpp"
#include "trajkit/kinematics/forward.hpp"

namespace trajkit::collision {

namespace {

/// T_{B,i}(q), i = 0..n
std::vector<Frame> worldLinkFrames(const Robot& robot, const VecX& q) {
  std::vector<Frame> W = linkFrames(robot, q);
  for (Frame& f : W) f = robot.base * f;
  return W;
}

/// J_ℓ(q, p) from the world link frames W[i] = T_{B,i}(q).
MatX pointJacobian(const Robot& robot, const std::vector<Frame>& frames, int link, const Vec3& p) {
  const int n = robot.dof();
  MatX J = MatX::Zero(3, n);
  if (link <= 0) return J;
  const auto W = [&](int i) -> const Frame& { return frames[static_cast<std::size_t>(i)]; };
  // Column j (1-based) of J_ℓ(q, p), the general axis rule of spec/10 §3.4 (as computeJacobian):
  //   θ: z_{j−1} × (p − o_{j−1});  d: z_{j−1};  a: x_j;  α: x_j × (p − o_j);
  //   revolute / prismatic (general joints): the axis fixed in K_j through o_j.
  for (int j = 1; j <= std::min(link, n); ++j) {
    const DHJoint& joint = robot.joints[static_cast<std::size_t>(j - 1)];
    switch (joint.variable) {
      case JointVariable::Theta: {
        const Frame F = W(j - 1);
        J.col(j - 1) = F.R.col(2).cross(p - F.p);
        break;
      }
      case JointVariable::D: J.col(j - 1) = W(j - 1).R.col(2); break;
      case JointVariable::A: J.col(j - 1) = W(j).R.col(0); break;
      case JointVariable::Alpha: {
        const Frame F = W(j);
        J.col(j - 1) = F.R.col(0).cross(p - F.p);
        break;
      }
      case JointVariable::Revolute: {
        const Frame F = W(j);
        J.col(j - 1) = (F.R * joint.axis).cross(p - F.p);
        break;
      }
      case JointVariable::Prismatic: J.col(j - 1) = W(j).R * joint.axis; break;
    }
  }
  return J;
}

Eigen::RowVectorXd gradient(const CollisionWorld& world, const std::vector<Frame>& frames, int a, int b,
                            const SignedDistance& sd) {
  // ∂d/∂q = n̂ᵀ (J_b(q, p_B) − J_a(q, p_A))   (§S4.5); n̂ from A to B (contact normal when penetrating)
  const Robot& robot = world.robot();
  return sd.normal.transpose() *
         (pointJacobian(robot, frames, world.shapeLink(b), sd.pB) - pointJacobian(robot, frames, world.shapeLink(a), sd.pA));
}

}  // namespace

MatX pointJacobian(const Robot& robot, const VecX& q, int link, const Vec3& p) {
  return pointJacobian(robot, worldLinkFrames(robot, q), link, p);
}

Eigen::RowVectorXd distanceGradient(const CollisionWorld& world, int a, int b, const VecX& q, const SignedDistance& sd) {
  return gradient(world, worldLinkFrames(world.robot(), q), a, b, sd);
}

ClearanceConstraints::ClearanceConstraints(const CollisionWorld& world, std::vector<int> activePairs, double margin)
    : world_(world), active_(std::move(activePairs)), margin_(margin) {
  for (int p : active_)
    if (p < 0 || p >= static_cast<int>(world_.pairs().size())) throwBadInput("clearance constraints: pair index out of range");
}

void ClearanceConstraints::evaluate(const VecX& q, std::vector<optimize::ClearanceSample>& out) const {
  const std::vector<Frame> poses = world_.shapePoses(q);
  const std::vector<Frame> frames = worldLinkFrames(world_.robot(), q);
  out.resize(active_.size());
  for (std::size_t k = 0; k < active_.size(); ++k) {
    const CheckedPair& c = world_.pairs()[static_cast<std::size_t>(active_[k])];
    const SignedDistance sd = world_.signedDistance(c.a, c.b, poses, kGradientDistanceTolerance);
    out[k].d = sd.d;
    out[k].grad = gradient(world_, frames, c.a, c.b, sd);
    out[k].pair = static_cast<int>(k);
  }
}

std::vector<int> ClearanceConstraints::jacobianColumns(int pair) const {
  const CheckedPair& c = world_.pairs().at(static_cast<std::size_t>(active_.at(static_cast<std::size_t>(pair))));
  const int last = std::min(world_.robot().dof(), std::max(world_.shapeLink(c.a), world_.shapeLink(c.b)));
  std::vector<int> cols;
  for (int j = 0; j < last; ++j) cols.push_back(j);
  return cols;
}

std::vector<int> pairsCloserThan(const CollisionWorld& world, const VecX& q, double distance) {
  const std::vector<Frame> poses = world.shapePoses(q);
  std::vector<int> out;
  for (std::size_t k = 0; k < world.pairs().size(); ++k) {
    const CheckedPair& c = world.pairs()[k];
    if (world.distanceLowerBound(c.a, c.b, poses) >= distance) continue;
    if (world.signedDistance(c.a, c.b, poses).d < distance) out.push_back(static_cast<int>(k));
  }
  return out;
}

std::vector<int> selectActivePairs(const CollisionWorld& world, const std::vector<VecX>& knots, double activationDistance) {
  std::vector<bool> active(world.pairs().size(), false);
  for (const VecX& q : knots)
    for (int p : pairsCloserThan(world, q, activationDistance)) active[static_cast<std::size_t>(p)] = true;
  std::vector<int> out;
  for (std::size_t k = 0; k < active.size(); ++k)
    if (active[k]) out.push_back(static_cast<int>(k));
  return out;
}

}  // namespace trajkit::collision
