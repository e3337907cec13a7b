#include "trajkit/optimize/geometric_path.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/SparseLU>

#include "trajkit/core/error.hpp"

namespace trajkit::optimize {
namespace {

/// Piece j of knots s (size m + 1) with s_j ≤ x < s_{j+1}, clamped to 0..m−1.
int pieceAt(const std::vector<double>& s, double x) {
  const auto it = std::upper_bound(s.begin(), s.end(), x);
  const int j = static_cast<int>(it - s.begin()) - 1;
  return std::clamp(j, 0, static_cast<int>(s.size()) - 2);
}
/// Piece j with s_j < x ≤ s_{j+1} (the piece that ends at a knot x), clamped.
int pieceBefore(const std::vector<double>& s, double x) {
  const auto it = std::lower_bound(s.begin(), s.end(), x);
  const int j = static_cast<int>(it - s.begin()) - 1;
  return std::clamp(j, 0, static_cast<int>(s.size()) - 2);
}

/// pieceAt(s, x) for parameters visited in increasing order: moves the previous piece j forward
/// instead of searching (a search when x went back).
int pieceFrom(const std::vector<double>& s, double x, int j) {
  if (x < s[j]) return pieceAt(s, x);
  const int last = static_cast<int>(s.size()) - 2;
  while (j < last && s[j + 1] <= x) ++j;
  return j;
}

void resizeColumns(int n, std::size_t count, MatX& q, MatX& dq, MatX& ddq) {
  const auto c = static_cast<Eigen::Index>(count);
  q.resize(n, c);
  dq.resize(n, c);
  ddq.resize(n, c);
}

void requireKnots(const std::vector<double>& s, Eigen::Index points, const char* what) {
  if (static_cast<Eigen::Index>(s.size()) != points)
    throwBadInput(std::string(what) + ": " + std::to_string(s.size()) + " knots for " + std::to_string(points) +
                  " waypoints (expected one knot per waypoint)");
  if (points < 2) throwBadInput(std::string(what) + ": expected at least 2 waypoints");
  for (std::size_t j = 0; j < s.size(); ++j) {
    if (!std::isfinite(s[j])) throwBadInput(std::string(what) + ": knot " + std::to_string(j) + " is not finite");
    if (j > 0 && !(s[j] > s[j - 1]))
      throwBadInput(std::string(what) + ": knots must increase strictly (knot " + std::to_string(j) + " = " +
                    std::to_string(s[j]) + " follows " + std::to_string(s[j - 1]) + ")");
  }
}

void resize(int n, VecX& q, VecX& dq, VecX& ddq) {
  q.resize(n);
  dq.resize(n);
  ddq.resize(n);
}

}  // namespace

void GeometricPath::evalMany(std::span<const double> s, MatX& q, MatX& dq, MatX& ddq) const {
  resizeColumns(dof(), s.size(), q, dq, ddq);
  VecX a, b, c;
  for (std::size_t k = 0; k < s.size(); ++k) {
    eval(s[k], a, b, c);
    const auto j = static_cast<Eigen::Index>(k);
    q.col(j) = a;
    dq.col(j) = b;
    ddq.col(j) = c;
  }
}

// ---------------------------------------------------------------- line

LinePath::LinePath(VecX q0, VecX q1) : q0_(std::move(q0)) {
  if (q0_.size() != q1.size()) throwBadInput("line path: the end points have different lengths");
  dq_ = q1 - q0_;
}

void LinePath::eval(double s, VecX& q, VecX& dq, VecX& ddq) const {
  resize(dof(), q, dq, ddq);
  q = q0_ + s * dq_;
  dq = dq_;
  ddq.setZero();
}

void LinePath::evalMany(std::span<const double> s, MatX& q, MatX& dq, MatX& ddq) const {
  resizeColumns(dof(), s.size(), q, dq, ddq);
  for (std::size_t k = 0; k < s.size(); ++k) {
    const auto j = static_cast<Eigen::Index>(k);
    q.col(j) = q0_ + s[k] * dq_;
    dq.col(j) = dq_;
  }
  ddq.setZero();
}

// ---------------------------------------------------------------- knots

std::vector<double> makeKnots(const MatX& waypoints, KnotSpacing spacing) {
  const Eigen::Index m = waypoints.rows() - 1;
  if (m < 1) throwBadInput("a path needs at least 2 waypoints");
  std::vector<double> s(static_cast<std::size_t>(m + 1), 0.0);
  if (spacing == KnotSpacing::Uniform) {
    for (Eigen::Index j = 0; j <= m; ++j) s[j] = double(j) / double(m);
    return s;
  }
  for (Eigen::Index j = 1; j <= m; ++j) {
    const double d = (waypoints.row(j) - waypoints.row(j - 1)).norm();
    if (!(d > 0)) throwBadInput("chord knots: waypoints " + std::to_string(j - 1) + " and " + std::to_string(j) + " coincide");
    s[j] = s[j - 1] + d;
  }
  const double total = s.back();
  for (double& x : s) x /= total;
  s.back() = 1.0;
  return s;
}

// ---------------------------------------------------------------- polyline

PolylinePath::PolylinePath(MatX waypoints, std::vector<double> knots) : w_(std::move(waypoints)), s_(std::move(knots)) {
  requireKnots(s_, w_.rows(), "polyline path");
}

void PolylinePath::evalSegment(int j, double s, VecX& q, VecX& dq, VecX& ddq) const {
  resize(dof(), q, dq, ddq);
  const double h = s_[j + 1] - s_[j];
  dq = (w_.row(j + 1) - w_.row(j)).transpose() / h;
  q = w_.row(j).transpose() + (s - s_[j]) * dq;
  ddq.setZero();
}

void PolylinePath::eval(double s, VecX& q, VecX& dq, VecX& ddq) const { evalSegment(pieceAt(s_, s), s, q, dq, ddq); }
void PolylinePath::evalBefore(double s, VecX& q, VecX& dq, VecX& ddq) const {
  evalSegment(pieceBefore(s_, s), s, q, dq, ddq);
}

std::vector<double> PolylinePath::corners() const { return std::vector<double>(s_.begin() + 1, s_.end() - 1); }

// ---------------------------------------------------------------- cubic spline

CubicSplinePath::CubicSplinePath(const MatX& w, std::vector<double> knots, SplineBc bc, const VecX& dq_start,
                                 const VecX& dq_end)
    : n_(static_cast<int>(w.cols())), s_(std::move(knots)) {
  requireKnots(s_, w.rows(), "cubic spline path");
  const int m = static_cast<int>(w.rows()) - 1;  // pieces
  const VecX d0 = dq_start.size() ? dq_start : VecX::Zero(n_);
  const VecX d1 = dq_end.size() ? dq_end : VecX::Zero(n_);
  if (d0.size() != n_ || d1.size() != n_) throwBadInput("cubic spline path: end slopes of the wrong length");
  if (m == 1 && bc == SplineBc::NotAKnot) bc = SplineBc::Natural;  // two points: the line
  std::vector<double> h(m);
  for (int j = 0; j < m; ++j) h[j] = s_[j + 1] - s_[j];

  // Second derivatives M_j at the knots: the interior rows are the C² conditions
  //   h_{j−1} M_{j−1} + 2(h_{j−1} + h_j) M_j + h_j M_{j+1} = 6[(y_{j+1} − y_j)/h_j − (y_j − y_{j−1})/h_{j−1}],
  // rows 0 and m the boundary conditions.
  std::vector<Eigen::Triplet<double>> a;
  MatX rhs = MatX::Zero(m + 1, n_);
  for (int j = 1; j < m; ++j) {
    a.emplace_back(j, j - 1, h[j - 1]);
    a.emplace_back(j, j, 2 * (h[j - 1] + h[j]));
    a.emplace_back(j, j + 1, h[j]);
    rhs.row(j) = 6 * ((w.row(j + 1) - w.row(j)) / h[j] - (w.row(j) - w.row(j - 1)) / h[j - 1]);
  }
  switch (bc) {
    case SplineBc::Natural:
      a.emplace_back(0, 0, 1.0);
      a.emplace_back(m, m, 1.0);
      break;
    case SplineBc::Clamped:  // q′(s_0) = d0, q′(s_m) = d1
      a.emplace_back(0, 0, 2 * h[0]);
      a.emplace_back(0, 1, h[0]);
      rhs.row(0) = 6 * ((w.row(1) - w.row(0)) / h[0] - d0.transpose());
      a.emplace_back(m, m - 1, h[m - 1]);
      a.emplace_back(m, m, 2 * h[m - 1]);
      rhs.row(m) = 6 * (d1.transpose() - (w.row(m) - w.row(m - 1)) / h[m - 1]);
      break;
    case SplineBc::NotAKnot:
      if (m == 2) {  // one parabola: M_0 = M_1 = M_2
        a.emplace_back(0, 0, 1.0);
        a.emplace_back(0, 1, -1.0);
        a.emplace_back(2, 1, 1.0);
        a.emplace_back(2, 2, -1.0);
      } else {  // (M_1 − M_0)/h_0 = (M_2 − M_1)/h_1 and the same at the end
        a.emplace_back(0, 0, h[1]);
        a.emplace_back(0, 1, -(h[0] + h[1]));
        a.emplace_back(0, 2, h[0]);
        a.emplace_back(m, m - 2, h[m - 1]);
        a.emplace_back(m, m - 1, -(h[m - 2] + h[m - 1]));
        a.emplace_back(m, m, h[m - 2]);
      }
      break;
  }
  Eigen::SparseMatrix<double> A(m + 1, m + 1);
  A.setFromTriplets(a.begin(), a.end());
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
  lu.compute(A);
  if (lu.info() != Eigen::Success) throwNumerical("cubic spline path: the spline system is singular");
  const MatX M = lu.solve(rhs);

  coef_.resize(4 * m, n_);
  for (int j = 0; j < m; ++j) {
    coef_.row(4 * j) = w.row(j);
    coef_.row(4 * j + 1) = (w.row(j + 1) - w.row(j)) / h[j] - h[j] * (2 * M.row(j) + M.row(j + 1)) / 6;
    coef_.row(4 * j + 2) = M.row(j) / 2;
    coef_.row(4 * j + 3) = (M.row(j + 1) - M.row(j)) / (6 * h[j]);
  }
}

namespace {

/// Piece j of a spline with `order` coefficients per piece (coef: order·m × n) at t = s − s_j,
/// by Horner: q, q′, q″ of every joint into q[i], dq[i], ddq[i].
template <int order>
void evalPiece(const MatX& coef, int j, double t, double* q, double* dq, double* ddq) {
  const Eigen::Index rows = coef.rows();
  const double* c = coef.data() + static_cast<Eigen::Index>(order) * j;  // joint i's coefficients at c + i·rows
  for (Eigen::Index i = 0; i < coef.cols(); ++i, c += rows) {
    if constexpr (order == 4) {
      q[i] = c[0] + t * (c[1] + t * (c[2] + t * c[3]));
      dq[i] = c[1] + t * (2 * c[2] + 3 * t * c[3]);
      ddq[i] = 2 * c[2] + 6 * t * c[3];
    } else {
      q[i] = c[0] + t * (c[1] + t * (c[2] + t * (c[3] + t * (c[4] + t * c[5]))));
      dq[i] = c[1] + t * (2 * c[2] + t * (3 * c[3] + t * (4 * c[4] + t * 5 * c[5])));
      ddq[i] = 2 * c[2] + t * (6 * c[3] + t * (12 * c[4] + t * 20 * c[5]));
    }
  }
}

template <int order>
void evalPieces(const MatX& coef, const std::vector<double>& knots, std::span<const double> s, MatX& q, MatX& dq, MatX& ddq) {
  const int n = static_cast<int>(coef.cols());
  resizeColumns(n, s.size(), q, dq, ddq);
  int j = 0;
  for (std::size_t k = 0; k < s.size(); ++k) {
    j = pieceFrom(knots, s[k], j);
    const Eigen::Index off = static_cast<Eigen::Index>(k) * n;
    evalPiece<order>(coef, j, s[k] - knots[j], q.data() + off, dq.data() + off, ddq.data() + off);
  }
}

}  // namespace

void CubicSplinePath::eval(double s, VecX& q, VecX& dq, VecX& ddq) const {
  resize(n_, q, dq, ddq);
  const int j = pieceAt(s_, s);
  evalPiece<4>(coef_, j, s - s_[j], q.data(), dq.data(), ddq.data());
}

void CubicSplinePath::evalMany(std::span<const double> s, MatX& q, MatX& dq, MatX& ddq) const {
  evalPieces<4>(coef_, s_, s, q, dq, ddq);
}

// ---------------------------------------------------------------- quintic Hermite

HermitePath::HermitePath(std::vector<double> s, const MatX& q, const MatX& dq, const MatX& ddq)
    : n_(static_cast<int>(q.cols())), s_(std::move(s)) {
  requireKnots(s_, q.rows(), "sampled path");
  if (dq.rows() != q.rows() || ddq.rows() != q.rows() || dq.cols() != n_ || ddq.cols() != n_)
    throwBadInput("sampled path: q, q' and q'' samples of different shapes");
  const int m = static_cast<int>(q.rows()) - 1;
  coef_.resize(6 * m, n_);
  for (int j = 0; j < m; ++j) {
    const double h = s_[j + 1] - s_[j];
    const auto p0 = q.row(j), p1 = q.row(j + 1), v0 = dq.row(j), v1 = dq.row(j + 1), a0 = ddq.row(j), a1 = ddq.row(j + 1);
    coef_.row(6 * j) = p0;
    coef_.row(6 * j + 1) = v0;
    coef_.row(6 * j + 2) = a0 / 2;
    // q(h) = p1, q′(h) = v1, q″(h) = a1 for q = p0 + v0 t + a0 t²/2 + c3 t³ + c4 t⁴ + c5 t⁵:
    // with D1, D2, D3 the residuals of the quadratic part, (c3 h³, c4 h⁴, c5 h⁵) solves
    // [[1, 1, 1], [3, 4, 5], [6, 12, 20]] X = (D1, D2 h, D3 h²).
    const Eigen::RowVectorXd D1 = p1 - p0 - v0 * h - a0 * (h * h / 2);
    const Eigen::RowVectorXd D2h = (v1 - v0 - a0 * h) * h;
    const Eigen::RowVectorXd D3h2 = (a1 - a0) * (h * h);
    coef_.row(6 * j + 3) = (10 * D1 - 4 * D2h + 0.5 * D3h2) / (h * h * h);
    coef_.row(6 * j + 4) = (-15 * D1 + 7 * D2h - D3h2) / (h * h * h * h);
    coef_.row(6 * j + 5) = (6 * D1 - 3 * D2h + 0.5 * D3h2) / (h * h * h * h * h);
  }
}

void HermitePath::eval(double s, VecX& q, VecX& dq, VecX& ddq) const {
  resize(n_, q, dq, ddq);
  const int j = pieceAt(s_, s);
  evalPiece<6>(coef_, j, s - s_[j], q.data(), dq.data(), ddq.data());
}

void HermitePath::evalMany(std::span<const double> s, MatX& q, MatX& dq, MatX& ddq) const {
  evalPieces<6>(coef_, s_, s, q, dq, ddq);
}

std::unique_ptr<GeometricPath> sampledPath(std::vector<double> s, const MatX& q) {
  const SplineBc bc = q.rows() >= 4 ? SplineBc::NotAKnot : SplineBc::Natural;
  return std::make_unique<CubicSplinePath>(q, std::move(s), bc);
}

// ---------------------------------------------------------------- timed trajectory

TimedTrajectoryPath::TimedTrajectoryPath(const SampledTrajectory& tr) {
  const Eigen::Index K = tr.size();
  if (K < 2) throwBadInput("trajectory path: expected at least 2 samples");
  auto atRest = [&](Eigen::Index k, Eigen::Index ref) {
    return tr.qd.row(k).isZero(0.0) && tr.qdd.row(k).isZero(0.0) && tr.q.row(k) == tr.q.row(ref);
  };
  // The moving part: from the last sample of the initial rest to the first of the final rest.
  Eigen::Index first = 0, last = K - 1;
  while (first + 1 < K && atRest(first + 1, 0) && atRest(first, 0)) ++first;
  while (last - 1 > first && atRest(last - 1, K - 1) && atRest(last, K - 1)) --last;
  if (last <= first || ((tr.q.row(first) - tr.q.row(last)).isZero(0.0) && tr.qd.middleRows(first, last - first + 1).isZero(0.0)))
    throwBadInput("trajectory path: the trajectory does not move");
  t0_ = tr.t[first];
  T_ = tr.t[last] - t0_;
  used_ = static_cast<int>(last - first + 1);
  std::vector<double> s(used_);
  for (int k = 0; k < used_; ++k) s[k] = (tr.t[first + k] - t0_) / T_;
  s.back() = 1.0;
  hermite_ = std::make_unique<HermitePath>(std::move(s), tr.q.middleRows(first, used_), T_ * tr.qd.middleRows(first, used_),
                                           T_ * T_ * tr.qdd.middleRows(first, used_));
}

}  // namespace trajkit::optimize
