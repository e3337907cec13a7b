// Tool-frame rows of the collocation (spec/70 §O2.6): residuals on FK templated on the scalar,
// exact Jacobians from ceres::Jet passes, and the IK initial guess (§O5.1 item 1).
#include "trajkit/optimize/frame_target.hpp"

#include <ceres/jet.h>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include "trajkit/core/error.hpp"
#include "trajkit/kinematics/forward.hpp"
#include "trajkit/kinematics/inverse.hpp"

namespace trajkit::optimize {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kStride = 8;  // directions per Jet pass (§O2.9)
using Jet8 = ceres::Jet<double, kStride>;

/// The residual rows at q in scalar S, in the order: selected x, y, z; then r_R (3) and c_R,
/// or the two z-axis rows and z*ᵀz.   (§O2.6)
template <class S>
void residual(const Robot& robot, const FrameTarget& t, const VecXT<S>& q, S* r) {
  const FrameT<S> T = robot.base.cast<S>() * flangeFrame<S>(robot, q) * t.tool.cast<S>();
  int row = 0;
  for (int a = 0; a < 3; ++a)
    if (t.position[static_cast<std::size_t>(a)]) r[row++] = T.p[a] - S(t.target.p[a]);
  const Mat3T<S> Rs = t.target.R.cast<S>();
  switch (t.orientation) {
    case FrameTarget::Orientation::None: break;
    case FrameTarget::Orientation::Full: {
      const Mat3T<S> E = Rs.transpose() * T.R;  // R*ᵀR; ½ vee(E − Eᵀ) = sin θ · axis
      r[row++] = S(0.5) * (E(2, 1) - E(1, 2));
      r[row++] = S(0.5) * (E(0, 2) - E(2, 0));
      r[row++] = S(0.5) * (E(1, 0) - E(0, 1));
      r[row++] = E(0, 0) + E(1, 1) + E(2, 2);  // c_R = tr(R*ᵀR) ≥ 1 keeps θ ≤ 90°
      break;
    }
    case FrameTarget::Orientation::ZAxis: {
      const Vec3T<S> z = T.R.col(2);
      r[row++] = Rs.col(0).dot(z);
      r[row++] = Rs.col(1).dot(z);
      r[row++] = Rs.col(2).dot(z);  // ≥ 0: the same, not the opposite, z direction
      break;
    }
  }
}

int positionRows(const FrameTarget& t) { return int(t.position[0]) + int(t.position[1]) + int(t.position[2]); }

}  // namespace

int frameRowCount(const FrameTarget& t) {
  const int o = t.orientation == FrameTarget::Orientation::Full ? 4 : t.orientation == FrameTarget::Orientation::ZAxis ? 3 : 0;
  return positionRows(t) + o;
}

void frameRowBounds(const FrameTarget& t, double* lo, double* hi) {
  int row = 0;
  for (int a = 0; a < positionRows(t); ++a, ++row) lo[row] = -t.position_tol, hi[row] = t.position_tol;
  if (t.orientation == FrameTarget::Orientation::None) return;
  const int rot = t.orientation == FrameTarget::Orientation::Full ? 3 : 2;
  for (int a = 0; a < rot; ++a, ++row) lo[row] = -t.orientation_tol, hi[row] = t.orientation_tol;
  // the safeguard: c_R ≥ 1 (Full) or z*ᵀz ≥ 0 (ZAxis)
  lo[row] = t.orientation == FrameTarget::Orientation::Full ? 1.0 : 0.0;
  hi[row] = kInf;
}

Frame toolFrame(const Robot& robot, const Frame& tool, const VecX& q) {
  return robot.base * flangeFrame<double>(robot, q) * tool;
}

void frameResidual(const Robot& robot, const FrameTarget& t, const double* q, double* r, double* jacobian) {
  const int n = robot.dof();
  const int m = frameRowCount(t);
  if (!jacobian) {
    const VecX qq = Eigen::Map<const VecX>(q, n);
    residual<double>(robot, t, qq, r);
    return;
  }
  VecXT<Jet8> qj(n);
  std::vector<Jet8> rj(static_cast<std::size_t>(m));
  for (int first = 0; first < n; first += kStride) {
    for (int j = 0; j < n; ++j) {
      qj[j] = Jet8(q[j]);
      if (j >= first && j < first + kStride) qj[j].v[j - first] = 1.0;
    }
    residual<Jet8>(robot, t, qj, rj.data());
    for (int i = 0; i < m; ++i) {
      if (first == 0) r[i] = rj[static_cast<std::size_t>(i)].a;
      for (int j = first; j < std::min(n, first + kStride); ++j)
        jacobian[i * n + j] = rj[static_cast<std::size_t>(i)].v[j - first];
    }
  }
}

FrameError frameError(const Robot& robot, const FrameTarget& t, const VecX& q) {
  const Frame T = toolFrame(robot, t.tool, q);
  FrameError e;
  double s = 0;
  for (int a = 0; a < 3; ++a)
    if (t.position[static_cast<std::size_t>(a)]) s += (T.p[a] - t.target.p[a]) * (T.p[a] - t.target.p[a]);
  e.position = std::sqrt(s);
  if (t.orientation == FrameTarget::Orientation::Full) {
    const Mat3 E = t.target.R.transpose() * T.R;
    const Vec3 w(E(2, 1) - E(1, 2), E(0, 2) - E(2, 0), E(1, 0) - E(0, 1));
    e.orientation = std::atan2(0.5 * w.norm(), 0.5 * (E.trace() - 1));  // robust near 0 and π
  } else if (t.orientation == FrameTarget::Orientation::ZAxis) {
    const Vec3 z = T.R.col(2), zs = t.target.R.col(2);
    e.orientation = std::atan2(z.cross(zs).norm(), z.dot(zs));
  } else {
    e.orientation = std::numeric_limits<double>::quiet_NaN();
  }
  return e;
}

VecX frameGuess(const Robot& robot, const FrameTarget& t, const VecX& seed, const VecX& q_min, const VecX& q_max) {
  const int n = robot.dof();
  VecX q = seed;
  bool analytic = false;
  const bool full = t.position[0] && t.position[1] && t.position[2] && t.orientation == FrameTarget::Orientation::Full;
  if (full && !robot.ik_family.empty()) {
    // The analytic IK solves for the robot's own tool E: T_BE = T* · tool⁻¹ · T_mE.
    InverseGeometryOptions o;
    o.seed = seed;
    const IkResult ik = inverseGeometry(robot, t.target * t.tool.inverse() * robot.tool, o);
    double best = kInf;
    for (const IkSolution& s : ik.solutions) {
      VecX c = s.q;
      for (int i = 0; i < n; ++i)  // the 2π variant nearest to the seed
        if (robot.joints[static_cast<std::size_t>(i)].revolute())
          c[i] += 2 * std::numbers::pi * std::round((seed[i] - c[i]) / (2 * std::numbers::pi));
      if (((c - q_min).array() < 0).any() || ((q_max - c).array() < 0).any()) continue;
      if ((c - seed).norm() < best) best = (c - seed).norm(), q = c, analytic = true;
    }
  }
  // Levenberg–Marquardt on the equality rows (the safeguard row is dropped), inside the limits,
  // from the analytic solution or from the seed and 2n starts around it (±0.5 rad or m per
  // joint: a seed on a singular set, e.g. a stretched arm, has no preferred branch); the
  // solution nearest to the seed wins.
  const int m = frameRowCount(t);
  const int eq = t.orientation == FrameTarget::Orientation::None ? m : m - 1;
  std::vector<double> r(static_cast<std::size_t>(m)), J(static_cast<std::size_t>(m * n));
  const auto cost = [&](const VecX& x) {
    frameResidual(robot, t, x.data(), r.data());
    double c = 0;
    for (int i = 0; i < eq; ++i) c += r[static_cast<std::size_t>(i)] * r[static_cast<std::size_t>(i)];
    return c;
  };
  const auto solve = [&](VecX x) -> std::optional<VecX> {
    double c = cost(x), lambda = 1e-3;
    for (int it = 0; it < 200 && c > 1e-24; ++it) {
      frameResidual(robot, t, x.data(), r.data(), J.data());
      const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> Jm(J.data(), m, n);
      const MatX A = Jm.topRows(eq).transpose() * Jm.topRows(eq);
      const VecX g = Jm.topRows(eq).transpose() * Eigen::Map<const VecX>(r.data(), eq);
      bool improved = false;
      for (int tries = 0; tries < 20 && !improved; ++tries) {
        const VecX xn = (x - (A + lambda * MatX::Identity(n, n)).ldlt().solve(g)).cwiseMax(q_min).cwiseMin(q_max);
        const double cn = cost(xn);
        if (cn < c) x = xn, c = cn, lambda = std::max(lambda / 10, 1e-12), improved = true;
        else lambda *= 10;
      }
      if (!improved) break;
    }
    frameResidual(robot, t, x.data(), r.data());
    const bool safeguard = t.orientation == FrameTarget::Orientation::None ||
                           r[static_cast<std::size_t>(m - 1)] > (t.orientation == FrameTarget::Orientation::Full ? 1.0 : 0.0);
    if (!(c <= 1e-18 && safeguard)) return std::nullopt;
    for (int i = 0; i < n; ++i)  // the 2π variant nearest to the seed, if within the limits
      if (robot.joints[static_cast<std::size_t>(i)].revolute()) {
        const double w = x[i] + 2 * std::numbers::pi * std::round((seed[i] - x[i]) / (2 * std::numbers::pi));
        if (w >= q_min[i] && w <= q_max[i]) x[i] = w;
      }
    return x;
  };
  std::optional<VecX> best = solve(q);
  if (!(best && analytic)) {
    std::vector<VecX> starts;
    for (int j = 0; j < n; ++j)
      for (double d : {-0.5, 0.5}) starts.push_back(seed), starts.back()[j] += d;
    for (const VecX& s0 : starts) {
      const std::optional<VecX> x = solve(s0.cwiseMax(q_min).cwiseMin(q_max));
      if (x && (!best || (*x - seed).norm() < (*best - seed).norm() - 1e-9)) best = x;
    }
  }
  if (!best)
    throwNumerical("no joint vector within the joint limits reaches the tool frame p = (" + std::to_string(t.target.p[0]) +
                   ", " + std::to_string(t.target.p[1]) + ", " + std::to_string(t.target.p[2]) +
                   ") (inverse geometry from the previous waypoint failed)");
  return *best;
}

}  // namespace trajkit::optimize
