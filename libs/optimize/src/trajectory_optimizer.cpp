// solveTrajectory: the collocation NLP (spec/70 §O2) handed to solveNlp, and the result's
// interpolant, limit ratios at and between points (§O2.12) and violation diagnosis (§O5.4).
#include "trajkit/optimize/trajectory_optimizer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "trajkit/core/error.hpp"
#include "trajkit/core/format.hpp"
#include "trajkit/dynamics/rnea.hpp"
#include "trajkit/optimize/collocation_functions.hpp"
#include "trajkit/optimize/collocation_hessian.hpp"
#include "clearance_block.hpp"
#include "mumps_ordering.hpp"

namespace trajkit::optimize {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// N_φ per phase (§O2.1): given ones kept, the rest max(1, round(N_rest · T⁰_φ / T⁰_rest)),
/// the largest adjusted so that Σ N_φ = N.
std::vector<int> allocateIntervals(const CollocationProblem& p, const std::vector<double>& T0) {
  const int P = p.numPhases();
  std::vector<int> N(static_cast<std::size_t>(P), 0);
  std::vector<bool> given(static_cast<std::size_t>(P), false);
  int rest = p.intervals;
  double Trest = 0;
  for (int phi = 0; phi < P; ++phi) {
    const std::optional<int> g = phi + 1 < P ? p.vias[static_cast<std::size_t>(phi)].intervals : p.time.last_intervals;
    if (g) N[static_cast<std::size_t>(phi)] = *g, given[static_cast<std::size_t>(phi)] = true, rest -= *g;
    else Trest += T0[static_cast<std::size_t>(phi)];
  }
  int largest = -1, sum = 0;
  for (int phi = 0; phi < P; ++phi) {
    const auto u = static_cast<std::size_t>(phi);
    if (given[u]) continue;
    N[u] = std::max(1, static_cast<int>(std::lround(rest * T0[u] / Trest)));
    sum += N[u];
    if (largest < 0 || N[u] > N[static_cast<std::size_t>(largest)]) largest = phi;
  }
  if (largest >= 0) N[static_cast<std::size_t>(largest)] += rest - sum;
  for (int x : N)
    if (x < 1) throwBadInput("transcription.intervals: too few intervals for the phases");
  return N;
}

/// Time set-up (§O2.7): free flags, fixed values, timed-via rows, total-duration row.
struct TimeLayout {
  std::vector<bool> free;
  std::vector<double> fixed_value;
  std::vector<int> timed_vias;  // 1-based boundaries v: Σ_{φ<v} T_φ = t_v
  std::vector<double> timed_values;
  bool total_row = false;
  double total_lo = 0, total_hi = 0;
};

TimeLayout layoutTime(const CollocationProblem& p) {
  const int P = p.numPhases();
  TimeLayout L;
  L.free.assign(static_cast<std::size_t>(P), true);
  L.fixed_value.assign(static_cast<std::size_t>(P), 0);
  bool allTimed = true;
  for (const Via& v : p.vias) allTimed = allTimed && v.time.has_value();
  if (p.time.fixed && allTimed) {  // every T_φ known: bounds, no rows
    double prev = 0;
    for (int phi = 0; phi < P; ++phi) {
      const double end = phi + 1 < P ? *p.vias[static_cast<std::size_t>(phi)].time : p.time.T;
      L.free[static_cast<std::size_t>(phi)] = false;
      L.fixed_value[static_cast<std::size_t>(phi)] = end - prev;
      prev = end;
    }
    return L;
  }
  for (std::size_t v = 0; v < p.vias.size(); ++v)
    if (p.vias[v].time) L.timed_vias.push_back(static_cast<int>(v) + 1), L.timed_values.push_back(*p.vias[v].time);
  if (P > 1) {
    L.total_row = true;
    L.total_lo = p.time.fixed ? p.time.T : p.time.T_min;
    L.total_hi = p.time.fixed ? p.time.T : p.time.T_max;
  }
  return L;
}

class CollocationNlp final : public SparseNlp {
 public:
  CollocationNlp(const CollocationProblem& p, const Transcription& tr, CollocationFunctions& fn, const TimeLayout& tl,
                 std::vector<double> start, std::vector<FrameTarget> targets, CollocationHessian* hessian,
                 ClearanceBlock& clearance)
      : p_(p), tr_(tr), fn_(fn), tl_(tl), start_(std::move(start)), targets_(std::move(targets)), hessian_(hessian),
        cb_(clearance) {}

  int numVariables() const override { return tr_.numVariables(); }
  int numConstraints() const override { return tr_.numConstraints() + cb_.numRows(); }

  void bounds(double* xl, double* xu, double* gl, double* gu) const override {
    const int n = tr_.dof();
    const JointLimits& l = p_.limits;
    const int P = tr_.numPhases();
    for (int phi = 0; phi < P; ++phi) {
      const auto u = static_cast<std::size_t>(phi);
      if (!tl_.free[u]) {
        xl[phi] = xu[phi] = tl_.fixed_value[u];
      } else if (P == 1) {
        xl[phi] = p_.time.fixed ? p_.time.T : p_.time.T_min;
        xu[phi] = p_.time.fixed ? p_.time.T : p_.time.T_max;
      } else {
        xl[phi] = 1e-3;  // §O2.5: a free T_φ needs a positive lower bound
        xu[phi] = p_.time.fixed ? p_.time.T : p_.time.T_max;
      }
    }
    for (int pt = 0; pt < tr_.numPoints(); ++pt)
      for (int i = 0; i < n; ++i) {
        xl[tr_.qIndex(pt, i)] = l.q_min[i], xu[tr_.qIndex(pt, i)] = l.q_max[i];
        xl[tr_.qdIndex(pt, i)] = -l.qd_max[i], xu[tr_.qdIndex(pt, i)] = l.qd_max[i];
        if (!tr_.forward()) xl[tr_.qddIndex(pt, i)] = -l.qdd_max[i], xu[tr_.qddIndex(pt, i)] = l.qdd_max[i];
        xl[tr_.tauIndex(pt, i)] = l.tau_min[i], xu[tr_.tauIndex(pt, i)] = l.tau_max[i];
      }
    // Boundary states and vias as fixed bounds (§O2.6): never as rows.
    const auto fix = [&](int node, const BoundaryState& s) {
      const int pt = tr_.pointOfNode(node);
      for (int i = 0; i < n; ++i) {
        if (!s.frame) xl[tr_.qIndex(pt, i)] = xu[tr_.qIndex(pt, i)] = s.q[i];  // a frame: rows, q free
        if (s.qd) xl[tr_.qdIndex(pt, i)] = xu[tr_.qdIndex(pt, i)] = (*s.qd)[i];
        if (s.qdd && !tr_.forward()) xl[tr_.qddIndex(pt, i)] = xu[tr_.qddIndex(pt, i)] = (*s.qdd)[i];
      }
    };
    fix(0, p_.start);
    fix(tr_.numIntervals(), p_.goal);
    for (std::size_t v = 0; v < p_.vias.size(); ++v) {
      BoundaryState s{p_.vias[v].q, std::nullopt, std::nullopt, p_.vias[v].frame};
      if (p_.vias[v].stop) s.qd = VecX::Zero(n);
      fix(tr_.firstNode(static_cast<int>(v) + 1), s);
    }
    std::fill(gl, gl + tr_.timeRow(), 0.0);
    std::fill(gu, gu + tr_.timeRow(), 0.0);
    for (int pt = 0; pt < tr_.numPoints() && tr_.forward() && tr_.hasDynamicsRows(); ++pt)
      for (int i = 0; i < n; ++i)  // FD form: q̈min ≤ FD(q, qd, tau) ≤ q̈max as rows (§O2.5)
        gl[tr_.dynamicsRow(pt) + i] = -l.qdd_max[i], gu[tr_.dynamicsRow(pt) + i] = l.qdd_max[i];
    for (std::size_t f = 0; f < targets_.size(); ++f)  // equalities, tolerance bands, safeguards (§O2.6)
      frameRowBounds(targets_[f], gl + tr_.frameRow(static_cast<int>(f)), gu + tr_.frameRow(static_cast<int>(f)));
    int row = tr_.timeRow();
    for (double t : tl_.timed_values) gl[row] = gu[row] = t, ++row;
    if (tl_.total_row) gl[row] = tl_.total_lo, gu[row] = tl_.total_hi;
    cb_.bounds(gl, gu);  // clearance rows after the transcription's (spec/80 §S4.5)
  }

  void startingPoint(double* x) const override { std::copy(start_.begin(), start_.end(), x); }

  bool objective(const double* x, bool, double& f) override {
    f = fn_.objective(x);
    return std::isfinite(f);
  }
  bool gradient(const double* x, bool, double* g) override {
    fn_.gradient(x, g);
    return true;
  }
  bool constraints(const double* x, bool, double* g) override {
    fn_.constraints(x, g);
    cb_.constraints(x, g);
    return true;
  }
  int jacobianNonzeros() const override { return tr_.jacobianNonzeros() + cb_.numNonzeros(); }
  void jacobianStructure(int* r, int* c) const override {
    std::copy(tr_.jacobianRows().begin(), tr_.jacobianRows().end(), r);
    std::copy(tr_.jacobianCols().begin(), tr_.jacobianCols().end(), c);
    cb_.structure(r + tr_.jacobianNonzeros(), c + tr_.jacobianNonzeros());
  }
  bool jacobianValues(const double* x, bool, double* v) override {
    fn_.jacobian(x, v);
    cb_.jacobian(x, v + tr_.jacobianNonzeros());
    return true;
  }
  bool hasExactHessian() const override { return hessian_ != nullptr; }
  int hessianNonzeros() const override { return hessian_ ? hessian_->nonzeros() : 0; }
  void hessianStructure(int* r, int* c) const override {
    std::copy(hessian_->rows().begin(), hessian_->rows().end(), r);
    std::copy(hessian_->cols().begin(), hessian_->cols().end(), c);
  }
  bool hessianValues(const double* x, bool, double sigma, const double* lambda, bool, double* v) override {
    hessian_->values(x, sigma, lambda, v);
    return true;
  }
  // L-BFGS in the space of the nonlinear variables (§O2.10): q, qd, qdd, the free T_φ, and tau
  // only when the objective is nonlinear in it.
  std::optional<std::vector<int>> nonlinearVariables() const override {
    std::vector<int> v;
    const int n = tr_.dof();
    for (int phi = 0; phi < tr_.numPhases(); ++phi)
      if (tl_.free[static_cast<std::size_t>(phi)]) v.push_back(phi);
    const bool tau = fn_.objectiveUsesTorque() || tr_.forward();  // FD(q, qd, tau) is nonlinear in tau
    for (int pt = 0; pt < tr_.numPoints(); ++pt)
      for (int j = 0; j < (tau ? tr_.blockWidth() : 3 * n); ++j) v.push_back(tr_.offset(pt) + j);
    return v;
  }

 private:
  const CollocationProblem& p_;
  const Transcription& tr_;
  CollocationFunctions& fn_;
  const TimeLayout& tl_;
  std::vector<double> start_;
  std::vector<FrameTarget> targets_;
  CollocationHessian* hessian_;
  ClearanceBlock& cb_;
};

/// Times of every point for phase durations T_φ.
std::vector<double> pointTimes(const Transcription& tr, const double* T) {
  std::vector<double> t(static_cast<std::size_t>(tr.numPoints()));
  double t0 = 0;
  for (int phi = 0; phi < tr.numPhases(); ++phi) {
    const int N = tr.phaseIntervals(phi), K = tr.firstNode(phi);
    const double h = T[phi] / N;
    for (int j = 0; j <= N; ++j) {
      t[static_cast<std::size_t>(tr.pointOfNode(K + j))] = t0 + j * h;
      if (j < N && tr.scheme() == Scheme::HermiteSimpson)
        t[static_cast<std::size_t>(tr.midpointOf(K + j))] = t0 + (j + 0.5) * h;
    }
    t0 += T[phi];
  }
  return t;
}

double ratio(double x, double lo, double hi) {
  if (x >= 0) return std::isfinite(hi) && hi > 0 ? x / hi : (std::isfinite(hi) ? kInf : kNaN);
  return std::isfinite(lo) && lo < 0 ? x / lo : (std::isfinite(lo) ? kInf : kNaN);
}
double maxRatio(double r, double x) { return std::isnan(x) ? r : (std::isnan(r) ? x : std::max(r, x)); }

// The interpolant of one interval (§O2.12) at local time s ∈ [0, h].
void interpolate(Scheme scheme, int n, double h, const double* A, const double* C, const double* B, double s,
                 VecX& q, VecX& qd, VecX& qdd) {
  q.resize(n), qd.resize(n), qdd.resize(n);
  for (int i = 0; i < n; ++i) {
    const double qa = A[i], va = A[n + i], aa = A[2 * n + i], qb = B[i], vb = B[n + i], ab = B[2 * n + i];
    if (scheme == Scheme::HermiteSimpson) {
      const double x = s / h;  // cubic Hermite through (q_a, qd_a), (q_b, qd_b)
      const double h00 = 2 * x * x * x - 3 * x * x + 1, h10 = x * x * x - 2 * x * x + x,
                   h01 = -2 * x * x * x + 3 * x * x, h11 = x * x * x - x * x;
      q[i] = h00 * qa + h10 * h * va + h01 * qb + h11 * h * vb;
      const double d00 = (6 * x * x - 6 * x) / h, d10 = 3 * x * x - 4 * x + 1, d01 = (-6 * x * x + 6 * x) / h,
                   d11 = 3 * x * x - 2 * x;
      qd[i] = d00 * qa + d10 * va + d01 * qb + d11 * vb;
      const double ac = C[2 * n + i];  // quadratic through qdd_a, qdd_c, qdd_b
      qdd[i] = aa * 2 * (x - 0.5) * (x - 1) + ac * (-4) * x * (x - 1) + ab * 2 * x * (x - 0.5);
    } else {  // q̈ linear, q̇ and q its exact integrals
      qdd[i] = aa + (ab - aa) * s / h;
      qd[i] = va + aa * s + (ab - aa) * s * s / (2 * h);
      q[i] = qa + va * s + aa * s * s / 2 + (ab - aa) * s * s * s / (6 * h);
    }
  }
}

}  // namespace

ObjectiveScales objectiveScales(const CollocationProblem& p, const InitialGuess& g) {
  const int n = p.dof();
  ObjectiveScales s;
  s.w_tau = VecX::Ones(n), s.w_acc = VecX::Ones(n), s.w_jerk = VecX::Ones(n);
  if (p.objective.normalise == Normalise::None) return s;
  VecX tau0 = VecX::Zero(n), qdd0 = VecX::Zero(n);
  for (int k = 0; k < static_cast<int>(g.t.size()); ++k) {
    const VecX q = g.q.row(k).transpose(), qd = g.qd.row(k).transpose(), qdd = g.qdd.row(k).transpose();
    tau0 = tau0.cwiseMax(rnea(*p.robot, q, qd, qdd, p.dynamics).cwiseAbs());
    qdd0 = qdd0.cwiseMax(qdd.cwiseAbs());
  }
  const double T0 = g.duration();
  for (int i = 0; i < n; ++i) {  // §O2.11 references, §O3.1 weights
    const double tref = std::isfinite(p.limits.tau_max[i]) && std::isfinite(p.limits.tau_min[i])
                            ? std::max(std::abs(p.limits.tau_min[i]), std::abs(p.limits.tau_max[i]))
                            : std::max(tau0[i], 1e-3);
    const double aref = std::isfinite(p.limits.qdd_max[i]) ? p.limits.qdd_max[i] : std::max(qdd0[i], 1e-3);
    const double jref = 2 * aref / T0;
    s.w_tau[i] = 1 / (tref * tref);
    s.w_acc[i] = 1 / (aref * aref);
    s.w_jerk[i] = 1 / (jref * jref);
  }
  return s;
}

CollocationResult solveTrajectory(const CollocationProblem& p, const SolverOptions& options,
                                  const InitialGuess& guess_in, ProgressSink* progress) {
  if (!p.robot) throwBadInput("solveTrajectory: no robot");
  const int n = p.dof();
  InitialGuess guess = guess_in;
  if (p.time.fixed && std::abs(guess.duration() - p.time.T) > 1e-12 * p.time.T) guess = withDuration(guess, p.time.T);
  if (static_cast<int>(guess.phase_durations.size()) != p.numPhases())
    throwBadInput("initial guess: " + std::to_string(guess.phase_durations.size()) + " phases for a problem with " +
                  std::to_string(p.numPhases()));

  const TimeLayout tl = layoutTime(p);
  const std::vector<int> Nphi = allocateIntervals(p, guess.phase_durations);
  // Tool-frame rows: the goal's on node N, then each frame via's on its node (§O2.6, §O2.7).
  std::vector<FrameTarget> targets;
  std::vector<FrameRowSet> frameSets;
  const int Ntotal = std::accumulate(Nphi.begin(), Nphi.end(), 0);
  if (p.goal.frame) targets.push_back(*p.goal.frame), frameSets.push_back({Ntotal, frameRowCount(*p.goal.frame), -1});
  for (std::size_t v = 0, node = 0; v < p.vias.size(); ++v) {
    node += static_cast<std::size_t>(Nphi[v]);
    if (p.vias[v].frame)
      targets.push_back(*p.vias[v].frame),
          frameSets.push_back({static_cast<int>(node), frameRowCount(*p.vias[v].frame), static_cast<int>(v)});
  }
  const bool qddRows = p.form == DynamicsForm::Forward && (p.limits.qdd_max.array().isFinite()).any();
  const Transcription tr(n, p.scheme, Nphi, tl.free, tl.timed_vias, tl.total_row, frameSets, p.form, qddRows);
  const ObjectiveScales scales = objectiveScales(p, guess);
  CollocationFunctions fn(tr, *p.robot, p.dynamics, p.objective, scales);
  fn.setFrameTargets(targets);

  // Starting point: the guess sampled at the mesh, phase by phase (a time warp maps the
  // guess's phases onto the NLP's start durations, §O5.1 item 3).
  std::vector<double> z(static_cast<std::size_t>(tr.numVariables()), 0.0);
  std::vector<double> guessStart(static_cast<std::size_t>(p.numPhases()), 0.0);
  for (int phi = 0; phi < p.numPhases(); ++phi) {
    const auto u = static_cast<std::size_t>(phi);
    z[u] = tl.free[u] ? guess.phase_durations[u] : tl.fixed_value[u];
    if (phi > 0) guessStart[u] = guessStart[u - 1] + guess.phase_durations[u - 1];
  }
  {
    VecX q, qd, qdd;
    for (int phi = 0; phi < p.numPhases(); ++phi) {
      const auto u = static_cast<std::size_t>(phi);
      const int N = tr.phaseIntervals(phi), K = tr.firstNode(phi);
      const double c = guess.phase_durations[u] / z[u];  // guess time per NLP time
      for (int j = 0; j <= 2 * N; ++j) {
        const bool mid = j % 2 == 1;
        if (mid && p.scheme != Scheme::HermiteSimpson) continue;
        const int pt = mid ? tr.midpointOf(K + j / 2) : tr.pointOfNode(K + j / 2);
        sampleGuess(guess, guessStart[u] + guess.phase_durations[u] * j / (2.0 * N), q, qd, qdd);
        qd *= c, qdd *= c * c;
        const VecX tau = rnea(*p.robot, q, qd, qdd, p.dynamics);
        double* b = z.data() + tr.offset(pt);
        for (int i = 0; i < n; ++i) b[i] = q[i], b[n + i] = qd[i], b[tr.tauOffset() + i] = tau[i];
        if (!tr.forward())
          for (int i = 0; i < n; ++i) b[2 * n + i] = qdd[i];
      }
    }
  }

  ClearanceBlock clearance(p.clearance, tr, tr.numConstraints());
  // §O2.10 rule: hessian auto = exact when the objective has no time term and the exact Hessian
  // covers the transcription (ID form, joint-space goal and vias), else limited-memory. Clearance
  // rows have no second derivatives of d (spec/80 §S4.5): limited-memory whenever they exist.
  if (options.hessian == Hessian::Exact && clearance.numRows() > 0)
    throwBadInput("solver.hessian: the exact Hessian has no second derivatives of the clearance rows "
                  "(spec/80 §S4.5); expected limited_memory or auto with clearance");
  const bool supported = CollocationHessian::supports(tr) && clearance.numRows() == 0;
  const bool exact = options.hessian == Hessian::Exact || (options.hessian == Hessian::Auto && p.objective.time == 0 && supported);
  std::optional<CollocationHessian> hessian;
  if (exact) hessian.emplace(tr, *p.robot, p.dynamics, p.objective, scales);  // throws BadInput when unsupported
  CollocationNlp nlp(p, tr, fn, tl, z, targets, hessian ? &*hessian : nullptr, clearance);
  SolverOptions o = options;
  o.hessian = exact ? Hessian::Exact : Hessian::LimitedMemory;
  // Without a time term but outside the exact Hessian's scope, a longer L-BFGS memory: with the
  // default 6, the pure quadratic jerk problems of R-J1 ended "acceptable" or in restoration
  // failure, with 30 optimal in 28–35 iterations [measured here].
  if (options.hessian == Hessian::Auto && p.objective.time == 0 && !exact)
    o.limited_memory_max_history = std::max(o.limited_memory_max_history, 30);
  // With a time term (and no clearance rows), the two changes measured for §O8.1 C1 below; both
  // only replace defaults, a problem file's solver.options override them.
  // Cost of an iteration: MUMPS — one LDLᵀ factorization of the KKT system (C1, N = 100: 4207
  // rows, ~7 ms) and ~1 ms per solve, where Ipopt's Sherman–Morrison L-BFGS solver adds 2m solves
  // to every factorization. (1) L-BFGS memory m = 2 instead of Ipopt's 6 (only when the memory is
  // the default): C1 N = 100 takes 13.3 / 6.8 / 4.9 solves per iteration with m = 6 / 2 / 1, in
  // 31 / 30 / 31 iterations; m = 1 is not robust (Hermite–Simpson C3 N = 100: 88 iterations,
  // forward form C5 N = 50: 67, against 42 and 56 with m = 2), and with m = 6 C3 N = 100 ended
  // "acceptable". (2) MUMPS's compressed ordering (mumps_ordering.cpp: mumps_permuting_scaling 5,
  // the matching, with ICNTL(12) = 2): the usual AMF ordering delays ~1400 pivots of the
  // zero-diagonal defect rows (172k factor entries, 5.6 Mflop per factorization); compressed:
  // 535, 135k, 3.0 Mflop, the same C1 iterations, C3 N = 50 / 100 in 29 / 37 instead of 47 / 42.
  // §O8.1's iteration ranges (straight start, T⁰ = 1, 1.5, 2, 3 s), C1 N = 50 / 100 / 200, before →
  // after: 32/31/47, 28/30/37, 29/32/37, 33/34/38 → 31/31/56, 28/29/38, 30/32/36, 34/32/38 — the
  // same except T⁰ = 1 at N = 200 (outside the spec's 35–40 already before), at about half the CPU.
  // Not taken: no forced iterative refinement (min_refinement_steps 0: C3 10–15 more iterations),
  // mumps_pivot_order 3 (SCOTCH: 8 delayed pivots but 238k entries, no faster), mumps_pivtol,
  // mumps_mem_percent, alpha_for_y, mu_init, mu_oracle, limited_memory_initialization (no gain, or
  // more iterations) [all measured here, 2026-12-21; times in bench/bench_optimize_collocation.cpp]. With clearance rows (spec/80 §S4) m = 2 took 352
  // iterations over the two rounds of problems/collision/puma_shelf_min_time against 298.
  const bool timeDefaults = p.objective.time > 0 && !exact && clearance.numRows() == 0;
  if (timeDefaults && options.limited_memory_max_history == SolverOptions{}.limited_memory_max_history)
    o.limited_memory_max_history = 2;
  if (timeDefaults) o.extra.try_emplace("mumps_permuting_scaling", 5);
  // MUMPS without its scaling passes (mumps_permuting_scaling 0, mumps_scaling 0; Ipopt's own
  // gradient-based scaling stays): the collocation KKT systems are well scaled by then, and the
  // scaling took ~25 % of the CPU time of §O8.1 C1 at N = 100 for the same iterates to 1e-9
  // [measured here]. A problem file's solver.options override it. (The matching of
  // mumps_permuting_scaling 5 above is computed once, at the analysis.)
  o.extra.try_emplace("mumps_permuting_scaling", 0);
  o.extra.try_emplace("mumps_scaling", 0);
  std::optional<CompressedOrderingScope> compressedOrdering;
  if (timeDefaults) compressedOrdering.emplace();
  CollocationResult r;
  r.summary = solveNlp(nlp, o, progress);
  r.robot = p.robot;
  r.dynamics = p.dynamics;
  r.scheme = p.scheme;
  r.guess_source = guess.source;
  r.guess_duration = guess.duration();
  r.guess_time_scale = guess.time_scale;
  r.transcription = {tr.numIntervals(), tr.numPoints(), tr.numVariables(), nlp.numConstraints(),
                     nlp.jacobianNonzeros(), hessian ? hessian->nonzeros() : 0, tr.structureHash()};
  r.exact_hessian = exact;
  const std::vector<double>& x = r.summary.solution.x;
  if (x.size() != static_cast<std::size_t>(tr.numVariables())) return r;  // Ipopt never ran

  r.objective = fn.objectiveTerms(x.data());
  for (int phi = 0; phi < p.numPhases(); ++phi) {
    r.phase_durations.push_back(x[static_cast<std::size_t>(phi)]);
    r.phase_intervals.push_back(tr.phaseIntervals(phi));
    r.phase_fixed.push_back(!tl.free[static_cast<std::size_t>(phi)]);
    r.duration += x[static_cast<std::size_t>(phi)];
  }
  r.point_times = pointTimes(tr, x.data());
  const int np = tr.numPoints();
  r.q.resize(np, n), r.qd.resize(np, n), r.qdd.resize(np, n), r.tau.resize(np, n);
  for (int pt = 0; pt < np; ++pt) {
    const double* b = x.data() + tr.offset(pt);
    for (int i = 0; i < n; ++i) r.q(pt, i) = b[i], r.qd(pt, i) = b[n + i], r.tau(pt, i) = b[tr.tauOffset() + i];
    r.point_is_midpoint.push_back(tr.isMidpoint(pt));
  }
  r.qdd = fn.accelerations(x.data());  // the variables, or FD(q, qd, tau) in the FD form
  // Point blocks [q | qd | qdd | tau] in either form, for the interpolant below.
  std::vector<double> blocks(static_cast<std::size_t>(np * 4 * n));
  for (int pt = 0; pt < np; ++pt)
    for (int i = 0; i < n; ++i) {
      double* b = blocks.data() + pt * 4 * n;
      b[i] = r.q(pt, i), b[n + i] = r.qd(pt, i), b[2 * n + i] = r.qdd(pt, i), b[3 * n + i] = r.tau(pt, i);
    }
  const auto block = [&](int pt) { return blocks.data() + pt * 4 * n; };
  for (int k = 0; k < tr.numIntervals(); ++k) {
    if (k == 0) r.point_phase.assign(static_cast<std::size_t>(np), 0);
    const int phi = tr.phaseOfInterval(k);
    r.point_phase[static_cast<std::size_t>(tr.pointOfNode(k + 1))] = phi;
    if (p.scheme == Scheme::HermiteSimpson) r.point_phase[static_cast<std::size_t>(tr.midpointOf(k))] = phi;
  }

  // Tool-frame errors at the returned nodes.
  if (p.goal.frame) r.goal_frame_error = frameError(*p.robot, *p.goal.frame, r.q.row(tr.pointOfNode(tr.numIntervals())).transpose());
  for (std::size_t v = 0; v < p.vias.size(); ++v)
    r.via_frame_errors.push_back(p.vias[v].frame ? std::optional<FrameError>(frameError(
                                                       *p.robot, *p.vias[v].frame,
                                                       r.q.row(tr.pointOfNode(tr.firstNode(static_cast<int>(v) + 1))).transpose()))
                                                 : std::nullopt);

  // Residuals and the largest violations at the returned point (§O5.4).
  std::vector<double> g(static_cast<std::size_t>(tr.numConstraints()));
  fn.constraints(x.data(), g.data());
  std::vector<double> xl(x.size()), xu(x.size()), gl(static_cast<std::size_t>(nlp.numConstraints())),
      gu(gl.size());
  nlp.bounds(xl.data(), xu.data(), gl.data(), gu.data());
  LimitReport& L = r.limits;
  std::vector<Violation> all;
  for (int row = 0; row < tr.numConstraints(); ++row) {
    const auto u = static_cast<std::size_t>(row);
    const double v = std::max(gl[u] - g[u], g[u] - gu[u]);
    const RowInfo info = tr.rowInfo(row);
    if (info.kind == RowKind::Dynamics) {  // FD form: q̈-limit rows, no residual
      if (!tr.forward()) L.max_dynamics_residual = std::max(L.max_dynamics_residual, std::abs(g[u]));
    } else if (info.kind != RowKind::ViaTime && info.kind != RowKind::TotalTime && info.kind != RowKind::Frame) L.max_defect = std::max(L.max_defect, std::abs(g[u]));
    if (v <= 0) continue;
    Violation w;
    w.kind = info.kind == RowKind::Dynamics ? (tr.forward() ? "acceleration limit" : "dynamics") : info.kind == RowKind::ViaTime ? "via time"
             : info.kind == RowKind::TotalTime ? "duration"
             : info.kind == RowKind::Frame ? (info.via < 0 ? "goal frame" : "via frame") : "defect";
    w.joint = info.joint;
    w.point = info.point;
    w.t = info.point >= 0 ? r.point_times[static_cast<std::size_t>(info.point)] : kNaN;
    w.amount = v;
    all.push_back(w);
  }
  static const char* kindsID[4] = {"position bound", "velocity bound", "acceleration bound", "torque bound"};
  static const char* kindsFD[3] = {"position bound", "velocity bound", "torque bound"};
  for (int pt = 0; pt < np; ++pt)
    for (int j = 0; j < tr.blockWidth(); ++j) {
      const auto u = static_cast<std::size_t>(tr.offset(pt) + j);
      const double v = std::max(xl[u] - x[u], x[u] - xu[u]);
      if (v > 0)
        all.push_back({tr.forward() ? kindsFD[j / n] : kindsID[j / n], j % n, pt, r.point_times[static_cast<std::size_t>(pt)], v});
    }
  std::sort(all.begin(), all.end(), [](const Violation& a, const Violation& b) { return a.amount > b.amount; });
  if (all.size() > 5) all.resize(5);
  r.summary.worst = all;

  // Limit ratios at points and between points (10 samples per interval, §O2.12).
  const JointLimits& lim = p.limits;
  L.tau_ratio_points = L.tau_ratio_between_points = L.qd_ratio_points = L.qd_ratio_between_points =
      L.qdd_ratio_points = L.qdd_ratio_between_points = VecX::Constant(n, kNaN);
  L.qdd_max_abs = VecX::Zero(n);
  L.saturated_tau.assign(static_cast<std::size_t>(n), 0);
  L.saturated_qd.assign(static_cast<std::size_t>(n), 0);
  for (int pt = 0; pt < np; ++pt)
    for (int i = 0; i < n; ++i) {
      const double rt = ratio(r.tau(pt, i), lim.tau_min[i], lim.tau_max[i]);
      const double rv = ratio(r.qd(pt, i), -lim.qd_max[i], lim.qd_max[i]);
      L.tau_ratio_points[i] = maxRatio(L.tau_ratio_points[i], rt);
      L.qd_ratio_points[i] = maxRatio(L.qd_ratio_points[i], rv);
      L.qdd_ratio_points[i] = maxRatio(L.qdd_ratio_points[i], ratio(r.qdd(pt, i), -lim.qdd_max[i], lim.qdd_max[i]));
      L.qdd_max_abs[i] = std::max(L.qdd_max_abs[i], std::abs(r.qdd(pt, i)));
      if (rt >= 1 - 1e-6) ++L.saturated_tau[static_cast<std::size_t>(i)];
      if (rv >= 1 - 1e-6) ++L.saturated_qd[static_cast<std::size_t>(i)];
    }
  L.tau_ratio_between_points = L.tau_ratio_points;
  L.qd_ratio_between_points = L.qd_ratio_points;
  L.qdd_ratio_between_points = L.qdd_ratio_points;
  {
    VecX q, qd, qdd;
    DynamicsWorkspace ws(*p.robot);
    VecX tau(n);
    for (int k = 0; k < tr.numIntervals(); ++k) {
      const double h = fn.step(x.data(), tr.phaseOfInterval(k));
      const double* A = block(tr.pointOfNode(k));
      const double* B = block(tr.pointOfNode(k + 1));
      const double* C = p.scheme == Scheme::HermiteSimpson ? block(tr.midpointOf(k)) : A;
      for (int s = 1; s <= 10; ++s) {
        interpolate(p.scheme, n, h, A, C, B, h * s / 10.0, q, qd, qdd);
        if (s == 10)
          for (int i = 0; i < n; ++i)
            L.max_node_mismatch = std::max({L.max_node_mismatch, std::abs(q[i] - B[i]), std::abs(qd[i] - B[n + i])});
        rnea(*p.robot, q, qd, qdd, ws, tau, p.dynamics);
        for (int i = 0; i < n; ++i) {
          L.tau_ratio_between_points[i] = maxRatio(L.tau_ratio_between_points[i], ratio(tau[i], lim.tau_min[i], lim.tau_max[i]));
          L.qd_ratio_between_points[i] = maxRatio(L.qd_ratio_between_points[i], ratio(qd[i], -lim.qd_max[i], lim.qd_max[i]));
          L.qdd_ratio_between_points[i] =
              maxRatio(L.qdd_ratio_between_points[i], ratio(qdd[i], -lim.qdd_max[i], lim.qdd_max[i]));
        }
      }
    }
    for (int i = 0; i < n; ++i)
      for (double v : {L.tau_ratio_between_points[i], L.qd_ratio_between_points[i], L.qdd_ratio_between_points[i]})
        if (v > 1 + 1e-6) L.exceeded_between_points = true;
  }

  // The message (§O5.4).
  Diagnosis d;
  d.iterations = r.summary.iterations;
  d.constraint_violation = r.summary.constraint_violation;
  d.time_budget = r.summary.time_budget_hit;
  if (r.summary.status == Status::Optimal || r.summary.status == Status::Acceptable)
    d.detail = "T = " + formatNumber(r.duration, 8) + " s, J = " + formatNumber(r.objective.value, 8);
  else if (!all.empty()) {
    const Violation& w = all.front();
    d.detail = w.kind + (w.joint >= 0 ? " joint " + std::to_string(w.joint + 1) : std::string()) +
               (w.point >= 0 ? " at t ≈ " + formatNumber(w.t, 4) + " s (point " + std::to_string(w.point) + ")" : std::string()) +
               " by " + formatNumber(w.amount, 3);
  }
  if (r.summary.status != Status::InvalidOption && r.summary.status != Status::InternalError)
    r.summary.message = describe(r.summary.status, d);
  return r;
}

SampledTrajectory CollocationResult::sample(double dt) const {
  SampledTrajectory s;
  const int n = static_cast<int>(q.cols());
  if (!robot || point_times.empty()) return s;
  // Node times (not midpoints) and multiples of dt, merged.
  std::vector<double> t;
  for (std::size_t pt = 0; pt < point_times.size(); ++pt)
    if (!point_is_midpoint[pt]) t.push_back(point_times[pt]);
  const std::vector<double> nodes = t;
  for (double x = dt; x < duration; x += dt) t.push_back(x);
  std::sort(t.begin(), t.end());
  std::vector<double> merged;
  for (double x : t)
    if (merged.empty() || x - merged.back() > 1e-9 * std::max(1.0, duration)) merged.push_back(x);
  const int m = static_cast<int>(merged.size());
  s.t = merged;
  s.q.resize(m, n), s.qd.resize(m, n), s.qdd.resize(m, n), s.tau.resize(m, n);
  const bool hs = scheme == Scheme::HermiteSimpson;
  DynamicsWorkspace ws(*robot);
  VecX qq, vv, aa, tau(n);
  std::vector<double> A(static_cast<std::size_t>(4 * n)), B(A.size()), C(A.size());
  const auto block = [&](int pt, std::vector<double>& out) {
    for (int i = 0; i < n; ++i)
      out[static_cast<std::size_t>(i)] = q(pt, i), out[static_cast<std::size_t>(n + i)] = qd(pt, i),
      out[static_cast<std::size_t>(2 * n + i)] = qdd(pt, i), out[static_cast<std::size_t>(3 * n + i)] = tau(pt, i);
  };
  for (int k = 0; k < m; ++k) {
    const double x = merged[static_cast<std::size_t>(k)];
    int iv = static_cast<int>(std::upper_bound(nodes.begin(), nodes.end(), x) - nodes.begin()) - 1;
    iv = std::clamp(iv, 0, static_cast<int>(nodes.size()) - 2);
    const int a = hs ? 2 * iv : iv, b = hs ? 2 * iv + 2 : iv + 1, c = hs ? 2 * iv + 1 : iv;
    block(a, A), block(b, B), block(c, C);
    const double h = nodes[static_cast<std::size_t>(iv + 1)] - nodes[static_cast<std::size_t>(iv)];
    interpolate(scheme, n, h, A.data(), C.data(), B.data(), x - nodes[static_cast<std::size_t>(iv)], qq, vv, aa);
    rnea(*robot, qq, vv, aa, ws, tau, dynamics);
    s.q.row(k) = qq.transpose(), s.qd.row(k) = vv.transpose(), s.qdd.row(k) = aa.transpose(), s.tau.row(k) = tau.transpose();
  }
  return s;
}

}  // namespace trajkit::optimize
