#include "trajkit/control/reference.hpp"

#include <algorithm>

#include "trajkit/core/error.hpp"

namespace trajkit {

Reference::Reference(VecX t, MatX x, MatX xd, MatX xdd)
    : dim_(static_cast<int>(x.cols())), t_(std::move(t)), x_(std::move(x)), xd_(std::move(xd)), xdd_(std::move(xdd)) {
  if (t_.size() == 0 || x_.rows() != t_.size() || xd_.rows() != t_.size() || xdd_.rows() != t_.size() ||
      xd_.cols() != dim_ || xdd_.cols() != dim_)
    throwBadInput("Reference: t, x, xd, xdd must have the same number of rows and x, xd, xdd the same columns");
  if (!t_.allFinite() || !x_.allFinite() || !xd_.allFinite() || !xdd_.allFinite())
    throwBadInput("Reference: samples must be finite");
  for (Eigen::Index k = 1; k < t_.size(); ++k)
    if (!(t_[k] > t_[k - 1])) throwBadInput("Reference: sample times must increase strictly");
  duration_ = t_[t_.size() - 1] - t_[0];
}

Reference::Reference(int dim, Function f, double duration) : dim_(dim), duration_(duration), fn_(std::move(f)) {
  if (dim <= 0 || !fn_ || !(duration > 0)) throwBadInput("Reference: needs dim > 0, a function and a duration > 0");
}

void Reference::evaluate(double t, VecX& x, VecX& xd, VecX& xdd) const {
  if (fn_) {
    fn_(t, x, xd, xdd);
    return;
  }
  const Eigen::Index n = t_.size();
  if (n == 1 || t <= t_[0]) {
    x = x_.row(0).transpose();
    xd = xd_.row(0).transpose();
    xdd = xdd_.row(0).transpose();
    return;
  }
  if (t >= t_[n - 1]) {
    x = x_.row(n - 1).transpose();
    xd.setZero();
    xdd.setZero();
    return;
  }
  const Eigen::Index k = std::upper_bound(t_.data(), t_.data() + n, t) - t_.data() - 1;
  const double h = t_[k + 1] - t_[k], s = (t - t_[k]) / h;
  // Quintic Hermite basis on s ∈ [0, 1] for p(0), p'(0), p''(0), p(1), p'(1), p''(1) (derivatives in s).
  const double s2 = s * s, s3 = s2 * s, s4 = s3 * s, s5 = s4 * s;
  const double H0 = 1 - 10 * s3 + 15 * s4 - 6 * s5, H1 = s - 6 * s3 + 8 * s4 - 3 * s5, H2 = 0.5 * (s2 - 3 * s3 + 3 * s4 - s5);
  const double H5 = 0.5 * (s3 - 2 * s4 + s5), H4 = -4 * s3 + 7 * s4 - 3 * s5, H3 = 10 * s3 - 15 * s4 + 6 * s5;
  const double dH0 = -30 * s2 + 60 * s3 - 30 * s4, dH1 = 1 - 18 * s2 + 32 * s3 - 15 * s4, dH2 = 0.5 * (2 * s - 9 * s2 + 12 * s3 - 5 * s4);
  const double dH5 = 0.5 * (3 * s2 - 8 * s3 + 5 * s4), dH4 = -12 * s2 + 28 * s3 - 15 * s4, dH3 = -dH0;
  const double ddH0 = -60 * s + 180 * s2 - 120 * s3, ddH1 = -36 * s + 96 * s2 - 60 * s3, ddH2 = 0.5 * (2 - 18 * s + 36 * s2 - 20 * s3);
  const double ddH5 = 0.5 * (6 * s - 24 * s2 + 20 * s3), ddH4 = -24 * s + 84 * s2 - 60 * s3, ddH3 = -ddH0;
  for (int i = 0; i < dim_; ++i) {
    const double p0 = x_(k, i), v0 = h * xd_(k, i), a0 = h * h * xdd_(k, i);
    const double p1 = x_(k + 1, i), v1 = h * xd_(k + 1, i), a1 = h * h * xdd_(k + 1, i);
    x[i] = H0 * p0 + H1 * v0 + H2 * a0 + H3 * p1 + H4 * v1 + H5 * a1;
    xd[i] = (dH0 * p0 + dH1 * v0 + dH2 * a0 + dH3 * p1 + dH4 * v1 + dH5 * a1) / h;
    xdd[i] = (ddH0 * p0 + ddH1 * v0 + ddH2 * a0 + ddH3 * p1 + ddH4 * v1 + ddH5 * a1) / (h * h);
  }
}

void Reference::setForce(VecX t, MatX f) {
  if (t.size() == 0 || f.rows() != t.size()) throwBadInput("Reference: force samples need one row per time");
  for (Eigen::Index k = 1; k < t.size(); ++k)
    if (!(t[k] > t[k - 1])) throwBadInput("Reference: force sample times must increase strictly");
  ft_ = std::move(t);
  f_ = std::move(f);
}

void Reference::force(double t, VecX& f) const {
  const Eigen::Index n = ft_.size();
  if (t <= ft_[0] || n == 1) { f = f_.row(0).transpose(); return; }
  if (t >= ft_[n - 1]) { f = f_.row(n - 1).transpose(); return; }
  const Eigen::Index k = std::upper_bound(ft_.data(), ft_.data() + n, t) - ft_.data() - 1;
  const double s = (t - ft_[k]) / (ft_[k + 1] - ft_[k]);
  f = ((1 - s) * f_.row(k) + s * f_.row(k + 1)).transpose();
}

}  // namespace trajkit
