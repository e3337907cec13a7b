// The convex TOPP of [V09] as an NLP in b_0..b_N (spec/70 §O4.5), solved by Ipopt through
// the shared solveNlp: f(b) = Σ 2Δ_k/(√b_k + √b_{k+1}) over linear rows with two constant
// Jacobian entries each, an exact Hessian, fixed endpoints and corners.
#include <algorithm>
#include <chrono>
#include <cmath>

#include "trajkit/core/error.hpp"
#include "trajkit/core/format.hpp"
#include "trajkit/optimize/nlp.hpp"
#include "trajkit/optimize/path_coefficients.hpp"
#include "trajkit/optimize/topp.hpp"

namespace trajkit::optimize {
namespace {

using Clock = std::chrono::steady_clock;
double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

class ToppNlp final : public SparseNlp {
 public:
  ToppNlp(const ToppProblem& p, const PathCoefficients& pc, const StageRows& rows, const std::vector<double>* start)
      : p_(p), pc_(pc), rows_(rows), start_(start), N_(rows.intervals()), fixed_(N_ + 1, false), value_(N_ + 1, 0.0) {
    fixed_[0] = fixed_[N_] = true;
    value_[0] = p.sd_start * p.sd_start;
    value_[N_] = p.sd_end * p.sd_end;
    for (int k : pc.corner_k) fixed_[k] = true;  // b = 0 at corners (value_ is 0)
    r_.resize(N_ + 1);
    if (p.w_energy > 0) energyTerms();
  }

  /// J = w_T Σ φ_k + w_E Σ Q_k φ_k, φ_k = 2Δ_k/S_k, Q_k = ‖A_k b_k + B_k b_{k+1} + g_k‖²_W: the
  /// scheme's torque of interval k as a function of (b_k, b_{k+1}) (§O4.3, §O4.5).
  double intervalCost(int k, double* dk, double* dk1) const {
    const double S = r_[k] + r_[k + 1], d = delta(k), phi = 2 * d / S;
    // ∂φ_k/∂b_k = −Δ_k/(S_k² r_k); 0 for a fixed b = 0 (never 1/√0, item 1)
    const double pk = r_[k] > 0 && !fixed_[k] ? -d / (S * S * r_[k]) : 0.0;
    const double pk1 = r_[k + 1] > 0 && !fixed_[k + 1] ? -d / (S * S * r_[k + 1]) : 0.0;
    double Q = 0, qk = 0, qk1 = 0;
    if (p_.w_energy > 0) {
      const int n = static_cast<int>(W_.size());
      for (int i = 0; i < n; ++i) {
        const double u = A_(i, k) * b_[k] + B_(i, k) * b_[k + 1] + G_(i, k);
        Q += W_[i] * u * u;
        qk += 2 * W_[i] * u * A_(i, k);
        qk1 += 2 * W_[i] * u * B_(i, k);
      }
    }
    const double wt = p_.w_time, we = p_.w_energy;
    if (dk) *dk = wt * pk + we * (qk * phi + Q * pk);
    if (dk1) *dk1 = wt * pk1 + we * (qk1 * phi + Q * pk1);
    return wt * phi + we * Q * phi;
  }

  /// ∫‖τ‖²_W dt at x (for the report).
  double energy(const double* x) {
    if (p_.w_energy == 0 || !roots(x)) return 0;
    double E = 0;
    for (int k = 0; k < N_; ++k) {
      double Q = 0;
      for (int i = 0; i < static_cast<int>(W_.size()); ++i) {
        const double u = A_(i, k) * b_[k] + B_(i, k) * b_[k + 1] + G_(i, k);
        Q += W_[i] * u * u;
      }
      E += Q * 2 * delta(k) / (r_[k] + r_[k + 1]);
    }
    return E;
  }

  int numVariables() const override { return N_ + 1; }
  int numConstraints() const override { return static_cast<int>(rows_.alpha.size()); }
  void bounds(double* xl, double* xu, double* gl, double* gu) const override {
    for (int k = 0; k <= N_; ++k) {
      if (fixed_[k]) {
        xl[k] = xu[k] = value_[k];
      } else {
        xl[k] = 0;
        xu[k] = pc_.b_max[k];
      }
    }
    for (int j = 0; j < numConstraints(); ++j) {
      gl[j] = rows_.lo[j];
      gu[j] = rows_.hi[j];
    }
  }
  void startingPoint(double* x) const override {
    for (int k = 0; k <= N_; ++k)
      x[k] = fixed_[k] ? value_[k] : (start_ ? std::clamp((*start_)[k], 0.0, pc_.b_max[k]) : 1e-2 * std::min(1.0, pc_.b_max[k]));
    if (start_)  // a start on the bound b = 0 would be pushed inside anyway; keep it positive
      for (int k = 0; k <= N_; ++k)
        if (!fixed_[k] && !(x[k] > 0)) x[k] = 1e-2 * std::min(1.0, pc_.b_max[k]);
  }

  /// r_k = √max(b_k, 0); false when some interval has r_k + r_{k+1} ≤ 0 (an evaluation error
  /// for Ipopt, which then shortens the step, §O4.5 item 3).
  bool roots(const double* x) {
    b_.assign(x, x + N_ + 1);
    for (int k = 0; k <= N_; ++k) r_[k] = std::sqrt(std::max(x[k], 0.0));
    for (int k = 0; k < N_; ++k)
      if (!(r_[k] + r_[k + 1] > 0)) return false;
    return true;
  }
  bool objective(const double* x, bool, double& f) override {
    if (!roots(x)) return false;
    f = 0;
    for (int k = 0; k < N_; ++k) f += intervalCost(k, nullptr, nullptr);
    return true;
  }
  bool gradient(const double* x, bool, double* g) override {
    if (!roots(x)) return false;
    std::fill(g, g + N_ + 1, 0.0);
    for (int k = 0; k < N_; ++k) {
      double dk = 0, dk1 = 0;
      intervalCost(k, &dk, &dk1);
      g[k] += dk, g[k + 1] += dk1;
    }
    return true;
  }
  bool constraints(const double* x, bool, double* g) override {
    for (int k = 0; k < N_; ++k)
      for (int j = rows_.offset[k]; j < rows_.offset[k + 1]; ++j) g[j] = rows_.alpha[j] * x[k] + rows_.beta[j] * x[k + 1];
    return true;
  }
  int jacobianNonzeros() const override { return 2 * numConstraints(); }
  void jacobianStructure(int* rows, int* cols) const override {
    for (int k = 0; k < N_; ++k)
      for (int j = rows_.offset[k]; j < rows_.offset[k + 1]; ++j) {
        rows[2 * j] = rows[2 * j + 1] = j;
        cols[2 * j] = k;
        cols[2 * j + 1] = k + 1;
      }
  }
  bool jacobianValues(const double*, bool, double* v) override {
    for (int j = 0; j < numConstraints(); ++j) {
      v[2 * j] = rows_.alpha[j];
      v[2 * j + 1] = rows_.beta[j];
    }
    return true;
  }
  bool constraintsLinear() const override { return true; }

  /// Exact for the time objective; the energy term uses L-BFGS (§O4.5).
  bool hasExactHessian() const override { return p_.w_energy == 0; }
  int hessianNonzeros() const override { return 2 * N_ + 1; }
  /// (k, k) for k = 0..N at entries 0..N, then (k+1, k) for k = 0..N−1.
  void hessianStructure(int* rows, int* cols) const override {
    for (int k = 0; k <= N_; ++k) rows[k] = cols[k] = k;
    for (int k = 0; k < N_; ++k) {
      rows[N_ + 1 + k] = k + 1;
      cols[N_ + 1 + k] = k;
    }
  }
  bool hessianValues(const double* x, bool, double sigma, const double*, bool, double* v) override {
    if (!roots(x)) return false;
    std::fill(v, v + 2 * N_ + 1, 0.0);
    sigma *= p_.w_time;
    for (int k = 0; k < N_; ++k) {
      const double S = r_[k] + r_[k + 1], d = delta(k), S2 = S * S, S3 = S2 * S;
      const bool lk = r_[k] > 0 && !fixed_[k], lk1 = r_[k + 1] > 0 && !fixed_[k + 1];
      // (§O4.5) ∂²φ/∂b_k² = Δ(1/(S³r_k²) + 1/(2S²r_k³)), ∂²φ/∂b_k∂b_{k+1} = Δ/(S³ r_k r_{k+1})
      if (lk) v[k] += sigma * d * (1 / (S3 * r_[k] * r_[k]) + 1 / (2 * S2 * r_[k] * r_[k] * r_[k]));
      if (lk1) v[k + 1] += sigma * d * (1 / (S3 * r_[k + 1] * r_[k + 1]) + 1 / (2 * S2 * r_[k + 1] * r_[k + 1] * r_[k + 1]));
      if (lk && lk1) v[N_ + 1 + k] = sigma * d / (S3 * r_[k] * r_[k + 1]);
    }
    return true;
  }

 private:
  double delta(int k) const { return p_.grid[k + 1] - p_.grid[k]; }

  /// A_k, B_k, g_k of the scheme's torque on each interval (columns) and W (§O4.4 rows):
  /// midpoint τ(s_{k+½}) with b_{k+½} = (b_k + b_{k+1})/2; otherwise τ(s_k) with (a_k, b_k).
  void energyTerms() {
    const bool mid = p_.scheme == ToppScheme::Midpoint;
    const PointCoefficients& at = mid ? pc_.mid : pc_.grid;
    const int n = static_cast<int>(at.m.rows());
    A_.resize(n, N_), B_.resize(n, N_), G_.resize(n, N_);
    for (int k = 0; k < N_; ++k) {
      const double d = delta(k);
      for (int i = 0; i < n; ++i) {
        const double m = at.m(i, k), c = at.c(i, k);
        A_(i, k) = mid ? -m / (2 * d) + c / 2 : -m / (2 * d) + c;
        B_(i, k) = mid ? m / (2 * d) + c / 2 : m / (2 * d);
        G_(i, k) = at.g(i, k);
      }
    }
    W_ = VecX::Ones(n);
    const PathLimits& l = p_.limits;
    for (int i = 0; i < n; ++i) {
      double ref = 0;
      if (l.tau_max.size() && std::isfinite(l.tau_max[i])) ref = std::max(ref, std::abs(l.tau_max[i]));
      if (l.tau_min.size() && std::isfinite(l.tau_min[i])) ref = std::max(ref, std::abs(l.tau_min[i]));
      if (ref > 0) W_[i] = 1 / (ref * ref);
    }
  }

  const ToppProblem& p_;
  const PathCoefficients& pc_;
  const StageRows& rows_;
  const std::vector<double>* start_;
  int N_;
  std::vector<bool> fixed_;
  std::vector<double> value_, r_, b_;
  MatX A_, B_, G_;
  VecX W_;
};

}  // namespace

SolverOptions toppSolverOptions() {
  SolverOptions o;
  o.tol = 1e-9;
  o.constr_viol_tol = 1e-9;
  o.max_iter = 200;
  o.max_cpu_time = 60;
  o.hessian = Hessian::Exact;
  o.mu_strategy = MuStrategy::Adaptive;
  o.bound_relax_factor = 0;  // keeps every iterate b > 0 (§O4.5 item 2)
  return o;
}

ToppResult solveToppConvex(const ToppProblem& p, const SolverOptions& options, const std::vector<double>* b_start) {
  const Clock::time_point t0 = Clock::now();
  validate(p);
  const PathCoefficients pc = computePathCoefficients(p);
  const StageRows rows = buildStageRows(pc, p);
  const int N = rows.intervals();
  if (b_start && static_cast<int>(b_start->size()) != N + 1)
    throwBadInput("convex TOPP: the start has " + std::to_string(b_start->size()) + " values for " + std::to_string(N + 1) +
                  " gridpoints");
  const Clock::time_point t1 = Clock::now();
  ToppResult r;
  r.s = p.grid;
  r.b_max = pc.b_max;
  const double bN = p.sd_end * p.sd_end, b0 = p.sd_start * p.sd_start;
  if (b0 > pc.b_max[0] * (1 + 1e-12) || bN > pc.b_max[N] * (1 + 1e-12)) {
    const int k = b0 > pc.b_max[0] * (1 + 1e-12) ? 0 : N;
    r.status = Status::Infeasible;
    r.failed_at = ToppFailure{k, p.grid[k], "velocity"};
    r.message = "the boundary speed at s = " + formatNumber(p.grid[k], 8) + " exceeds the velocity limit (ṡ ≤ " + formatNumber(std::sqrt(pc.b_max[k]), 8) + ")";
    r.runtime_setup = seconds(t0, t1);
    return r;
  }
  ToppNlp nlp(p, pc, rows, b_start);
  SolverOptions o = options;
  if (p.w_energy > 0 && o.hessian == Hessian::Exact) o.hessian = Hessian::LimitedMemory;  // §O4.5
  SolveSummary summary = solveNlp(nlp, o);
  r.runtime_setup = seconds(t0, t1);
  r.runtime_solve = seconds(t1, Clock::now());
  r.status = summary.status;
  r.message = summary.message;
  if (succeeded(summary.status) && static_cast<int>(summary.solution.x.size()) == N + 1) {
    r.b = summary.solution.x;
    for (double& b : r.b) b = std::max(b, 0.0);
    r.a.resize(N);
    for (int k = 0; k < N; ++k) r.a[k] = (r.b[k + 1] - r.b[k]) / (2 * (p.grid[k + 1] - p.grid[k]));  // (§O4.4)
    r.t = toppTimes(r.s, r.b);
    r.duration = r.t.back();
    r.energy = nlp.energy(r.b.data());
    r.message = std::string(name(summary.status)) + ": T = " + formatNumber(r.duration, 8) + " s (convex, " + toString(p.scheme) + ", " +
                std::to_string(N) + " intervals, " + std::to_string(summary.iterations) + " Ipopt iterations)";
  } else if (succeeded(summary.status)) {
    r.status = Status::InternalError;
    r.message = "the solver reported success without a solution";
  }
  r.convex = std::move(summary);
  return r;
}

}  // namespace trajkit::optimize
