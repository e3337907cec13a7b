// Excitation design (spec/90 §4): criterion with exact gradient, feasibility scaling, and the
// Ipopt NLP of §4.4 (through optimize::solveNlp) from several seeded starts.
#include "trajkit/identify/excitation.hpp"

#include <Eigen/LU>
#include <Eigen/QR>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "trajkit/core/error.hpp"
#include "trajkit/dynamics/jet.hpp"
#include "trajkit/identify/random.hpp"
#include "trajkit/optimize/nlp.hpp"

namespace trajkit::identify {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// The model of the criterion: the same columns with tanh Coulomb of width vs (§4.1 defaults).
Model criterionModel(const Model& m, double vs) {
  ModelOptions o = m.options;
  if (o.coulomb != CoulombShape::none) o.coulomb = CoulombShape::tanh;
  o.vs = VecX::Constant(1, vs);
  return makeModel(m.robot, o);
}

/// z = (q, q̇, q̈) as Jets seeded on their own slots 0..3n−1.
template <int N>
void seedState(const VecX& z, int n, VecXT<JetN<N>>& q, VecXT<JetN<N>>& qd, VecXT<JetN<N>>& qdd) {
  using J = JetN<N>;
  q.resize(n);
  qd.resize(n);
  qdd.resize(n);
  for (int i = 0; i < n; ++i) {
    q[i] = J(z[i], i);
    qd[i] = J(z[n + i], n + i);
    qdd[i] = J(z[2 * n + i], 2 * n + i);
  }
}

/// ∂(uᵀ Y_b(z) v)/∂z for z = (q, q̇, q̈) (3n) with Jet<N>, N ≥ 3n.
template <int N>
void bilinearGradient(const Model& cm, const BaseParameterMap& base, const VecX& z, const std::vector<VecX>& us,
                      const std::vector<VecX>& vs, std::vector<VecX>& out) {
  using J = JetN<N>;
  const int n = cm.n;
  VecXT<J> q, qd, qdd;
  seedState<N>(z, n, q, qd, qdd);
  const MatXT<J> Y = fullRegressor<J>(cm, q, qd, qdd);
  out.assign(us.size(), VecX());
  for (std::size_t m = 0; m < us.size(); ++m) {
    J acc(0.0);
    for (int b = 0; b < base.size(); ++b) {
      if (vs[m][b] == 0) continue;
      for (int j = 0; j < n; ++j) acc += J(us[m][j] * vs[m][b]) * Y(j, base.independent[b]);
    }
    out[m] = acc.v.head(3 * n);
  }
}

void bilinearGradientAny(const Model& cm, const BaseParameterMap& base, const VecX& z, const std::vector<VecX>& us,
                         const std::vector<VecX>& vs, std::vector<VecX>& out) {
  const int n = cm.n;
  if (n <= 2) bilinearGradient<6>(cm, base, z, us, vs, out);
  else if (n <= 4) bilinearGradient<12>(cm, base, z, us, vs, out);
  else if (n <= 6) bilinearGradient<18>(cm, base, z, us, vs, out);
  else if (n <= 7) bilinearGradient<21>(cm, base, z, us, vs, out);
  else throwBadInput("excitation design supports robots with up to 7 joints");
}

/// τ(z) and ∂τ/∂z (n × 3n) with the nominal parameters.
template <int N>
void torqueJacobian(const Model& cm, const VecX& p, const VecX& z, VecX& tau, MatX& dtau) {
  using J = JetN<N>;
  const int n = cm.n;
  VecXT<J> q, qd, qdd;
  seedState<N>(z, n, q, qd, qdd);
  const VecXT<J> t = fullRegressor<J>(cm, q, qd, qdd) * p.cast<J>();
  tau.resize(n);
  dtau.resize(n, 3 * n);
  for (int i = 0; i < n; ++i) {
    tau[i] = t[i].a;
    dtau.row(i) = t[i].v.head(3 * n).transpose();
  }
}

void torqueJacobianAny(const Model& cm, const VecX& p, const VecX& z, VecX& tau, MatX& dtau) {
  const int n = cm.n;
  if (n <= 2) torqueJacobian<6>(cm, p, z, tau, dtau);
  else if (n <= 4) torqueJacobian<12>(cm, p, z, tau, dtau);
  else if (n <= 6) torqueJacobian<18>(cm, p, z, tau, dtau);
  else if (n <= 7) torqueJacobian<21>(cm, p, z, tau, dtau);
  else throwBadInput("excitation design supports robots with up to 7 joints");
}

FourierExcitation shapeOf(const Model& m, const ExcitationOptions& o) {
  FourierExcitation f;
  f.period = o.period;
  f.harmonics = o.harmonics;
  f.q0 = VecX::Zero(m.n);
  f.a = f.b = MatX::Zero(m.n, o.harmonics);
  return f;
}

/// Linear constraint data on the grid: z_k = B_k x within [lo, hi] (3n per point).
struct Grid {
  std::vector<MatX> B;
  VecX lo, hi;  ///< 3n bounds (±∞ where absent)
};

Grid constraintGrid(const Model& m, const ExcitationOptions& o) {
  const int n = m.n;
  Grid g;
  const FourierExcitation f = shapeOf(m, o);
  for (int k = 0; k < o.constraintSamples; ++k) g.B.push_back(f.basis(k * o.period / o.constraintSamples));
  g.lo = VecX::Constant(3 * n, -kInf);
  g.hi = VecX::Constant(3 * n, kInf);
  const ExcitationLimits& L = o.limits;
  for (int i = 0; i < n; ++i) {
    const double lo = L.qMin.size() ? L.qMin[i] : -kInf, hi = L.qMax.size() ? L.qMax[i] : kInf;
    const double margin = std::isfinite(lo) && std::isfinite(hi) ? L.qMargin * (hi - lo) : 0.0;
    g.lo[i] = lo + margin;
    g.hi[i] = hi - margin;
    if (L.qdMax.size()) g.lo[n + i] = -L.qdMax[i], g.hi[n + i] = L.qdMax[i];
    if (L.qddMax.size()) g.lo[2 * n + i] = -L.qddMax[i], g.hi[2 * n + i] = L.qddMax[i];
  }
  return g;
}

/// Equalities of `start: rest` as A x = c.
void restEqualities(const Model& m, const ExcitationOptions& o, MatX& A, VecX& c) {
  const int n = m.n;
  const FourierExcitation f = shapeOf(m, o);
  const MatX B0 = f.basis(0);
  const int rows = o.qStart ? 3 * n : 2 * n;
  A.resize(rows, B0.cols());
  c = VecX::Zero(rows);
  A.topRows(2 * n) = B0.bottomRows(2 * n);  // q̇(0) = 0, q̈(0) = 0
  if (o.qStart) {
    A.bottomRows(n) = B0.topRows(n);
    c.tail(n) = *o.qStart;
  }
}

/// max_k |τ(z_k)| per joint with the nominal parameters, and the largest excess over tauMax.
double torqueMaxima(const Model& cm, const VecX& pNominal, const Grid& g, const VecX& x, const std::optional<VecX>& tauMax,
                    VecX* maxAbs) {
  double worst = -kInf;
  VecX tau, m = VecX::Zero(cm.n);
  MatX dtau;
  for (const MatX& B : g.B) {
    torqueJacobianAny(cm, pNominal, B * x, tau, dtau);
    m = m.cwiseMax(tau.cwiseAbs());
    if (tauMax) worst = std::max(worst, (tau.cwiseAbs() - *tauMax).maxCoeff());
  }
  if (maxAbs) *maxAbs = m;
  return worst;
}

/// The excitation NLP of §4.4 for optimize::solveNlp: x = [q0; a; b] (§4.1 layout), the criterion
/// J(x) of §4.3 with its exact gradient, and the constraint rows
///   z_k = B_k x within the position / velocity / acceleration box (§4.2, one two-sided row per
///   grid point, joint and quantity; constant Jacobian holding only that joint's 2N_h + 1 columns),
///   the `start: rest` equalities q̇(0) = q̈(0) = 0 [, q(0) = q_start] (linear), and
///   −τ_max ≤ τ(z_k; p̂) ≤ τ_max with the nominal model (Jacobian ∂τ/∂z B_k by Jets).
class ExcitationNlp final : public optimize::SparseNlp {
 public:
  ExcitationNlp(const Model& model, const BaseParameterMap& base, const ExcitationOptions& o, const Grid& grid,
                const Model& cm, const VecX& pNominal, const VecX& start)
      : model_(model), base_(base), o_(o), grid_(grid), cm_(cm), pNominal_(pNominal), start_(start) {
    const int n = model.n, Nh = o.harmonics;
    nx_ = n * (2 * Nh + 1);
    // Columns of joint i: q0_i, a_i1..a_iNh, b_i1..b_iNh.
    auto columnsOf = [&](int i, bool withQ0) {
      std::vector<int> c;
      if (withQ0) c.push_back(i);
      for (int l = 0; l < Nh; ++l) c.push_back(n + i * Nh + l);
      for (int l = 0; l < Nh; ++l) c.push_back(n + n * Nh + i * Nh + l);
      return c;
    };
    auto addLinear = [&](const MatX& B, int r, double lo, double hi) {
      Row row;
      row.cols = columnsOf(r % n, r < n);
      for (int c : row.cols) row.coef.push_back(B(r, c));
      row.lo = lo;
      row.hi = hi;
      linear_.push_back(std::move(row));
    };
    for (const MatX& B : grid.B)
      for (int r = 0; r < 3 * n; ++r)
        if (std::isfinite(grid.lo[r]) || std::isfinite(grid.hi[r])) addLinear(B, r, grid.lo[r], grid.hi[r]);
    if (o.startAtRest) {  // §4.2 optional equalities
      FourierExcitation f;
      f.period = o.period;
      f.harmonics = Nh;
      f.q0 = VecX::Zero(n);
      f.a = f.b = MatX::Zero(n, Nh);
      const MatX B0 = f.basis(0);
      for (int r = n; r < 3 * n; ++r) addLinear(B0, r, 0, 0);
      if (o.qStart)
        for (int r = 0; r < n; ++r) addLinear(B0, r, (*o.qStart)[r], (*o.qStart)[r]);
    }
    torqueRows_ = o.limits.tauMax ? n * static_cast<int>(grid.B.size()) : 0;
    nnzLinear_ = 0;
    for (const Row& r : linear_) nnzLinear_ += static_cast<int>(r.cols.size());
  }

  int numVariables() const override { return nx_; }
  int numConstraints() const override { return static_cast<int>(linear_.size()) + torqueRows_; }
  void bounds(double* xl, double* xu, double* gl, double* gu) const override {
    const int n = model_.n;
    for (int i = 0; i < nx_; ++i) xl[i] = -kInf, xu[i] = kInf;
    for (int i = 0; i < n; ++i) xl[i] = grid_.lo[i], xu[i] = grid_.hi[i];  // q0 inside the position box
    int r = 0;
    for (const Row& row : linear_) gl[r] = row.lo, gu[r] = row.hi, ++r;
    for (int t = 0; t < torqueRows_; ++t, ++r) {
      const double m = (*o_.limits.tauMax)[t % n];
      gl[r] = -m, gu[r] = m;
    }
  }
  void startingPoint(double* x) const override { std::copy(start_.data(), start_.data() + nx_, x); }

  // Ipopt's new_x is relative to the last call of any callback (eval_g may have seen x first),
  // so the criterion cache compares x itself.
  bool objective(const double* x, bool, double& f) override {
    if (!cached(x)) evaluate(x, false);
    f = value_;
    return std::isfinite(f);
  }
  bool gradient(const double* x, bool, double* g) override {
    if (!cached(x) || !haveGradient_) evaluate(x, true);
    std::copy(grad_.data(), grad_.data() + nx_, g);
    return grad_.allFinite();
  }
  bool constraints(const double* x, bool, double* g) override {
    int r = 0;
    for (const Row& row : linear_) {
      double v = 0;
      for (std::size_t c = 0; c < row.cols.size(); ++c) v += row.coef[c] * x[row.cols[c]];
      g[r++] = v;
    }
    torqueRows(x, [&](const VecX& tau, const MatX&, const MatX&) {
      for (int j = 0; j < model_.n; ++j) g[r++] = tau[j];
    });
    return true;
  }
  int jacobianNonzeros() const override { return nnzLinear_ + torqueRows_ * nx_; }
  void jacobianStructure(int* rows, int* cols) const override {
    int e = 0, r = 0;
    for (const Row& row : linear_) {
      for (int c : row.cols) rows[e] = r, cols[e++] = c;
      ++r;
    }
    for (int t = 0; t < torqueRows_; ++t, ++r)
      for (int c = 0; c < nx_; ++c) rows[e] = r, cols[e++] = c;
  }
  bool jacobianValues(const double* x, bool, double* values) override {
    int e = 0;
    for (const Row& row : linear_)
      for (double c : row.coef) values[e++] = c;
    torqueRows(x, [&](const VecX&, const MatX& dtau, const MatX& B) {
      const MatX J = dtau * B;  // ∂τ/∂x = ∂τ/∂z B_k
      for (int j = 0; j < model_.n; ++j)
        for (int c = 0; c < nx_; ++c) values[e++] = J(j, c);
    });
    return true;
  }
  bool constraintsLinear() const override { return torqueRows_ == 0; }

 private:
  struct Row {
    std::vector<int> cols;
    std::vector<double> coef;
    double lo = 0, hi = 0;
  };
  /// Calls use(τ_k, ∂τ/∂z_k, B_k) for every constraint-grid point when torque rows exist.
  template <class Use>
  void torqueRows(const double* x, Use&& use) const {
    if (!torqueRows_) return;
    const Eigen::Map<const VecX> xv(x, nx_);
    VecX tau;
    MatX dtau;
    for (const MatX& B : grid_.B) {
      torqueJacobianAny(cm_, pNominal_, B * xv, tau, dtau);
      use(tau, dtau, B);
    }
  }
  bool cached(const double* x) const {
    return haveValue_ && std::equal(x, x + nx_, xCached_.data());
  }
  void evaluate(const double* x, bool withGradient) {
    xCached_ = Eigen::Map<const VecX>(x, nx_);
    value_ = excitationCriterion(model_, base_, xCached_, o_, withGradient ? &grad_ : nullptr);
    haveValue_ = true;
    haveGradient_ = withGradient;
  }

  const Model& model_;
  const BaseParameterMap& base_;
  const ExcitationOptions& o_;
  const Grid& grid_;
  const Model& cm_;
  const VecX& pNominal_;
  VecX start_;
  int nx_ = 0, torqueRows_ = 0, nnzLinear_ = 0;
  std::vector<Row> linear_;
  double value_ = 0;
  VecX xCached_, grad_;
  bool haveValue_ = false, haveGradient_ = false;
};

double maxLinearViolation(const Grid& g, const VecX& x, VecX* maxQ = nullptr, VecX* maxQd = nullptr,
                          VecX* maxQdd = nullptr) {
  double worst = -kInf;
  const int n = static_cast<int>(g.lo.size()) / 3;
  VecX mq = VecX::Zero(n), mqd = VecX::Zero(n), mqdd = VecX::Zero(n);
  for (const MatX& B : g.B) {
    const VecX z = B * x;
    for (int r = 0; r < 3 * n; ++r) {
      if (std::isfinite(g.hi[r])) worst = std::max(worst, z[r] - g.hi[r]);
      if (std::isfinite(g.lo[r])) worst = std::max(worst, g.lo[r] - z[r]);
    }
    mq = mq.cwiseMax(z.head(n).cwiseAbs());
    mqd = mqd.cwiseMax(z.segment(n, n).cwiseAbs());
    mqdd = mqdd.cwiseMax(z.tail(n).cwiseAbs());
  }
  if (maxQ) *maxQ = mq;
  if (maxQd) *maxQd = mqd;
  if (maxQdd) *maxQdd = mqdd;
  return worst;
}

}  // namespace

const char* criterionName(ExcitationCriterion c) {
  switch (c) {
    case ExcitationCriterion::Cond: return "cond";
    case ExcitationCriterion::CondSigma: return "cond_sigma";
    case ExcitationCriterion::Birdy: return "birdy";
    case ExcitationCriterion::LogDet: return "logdet";
  }
  return "cond";
}

ExcitationLimits limitsFromRobot(const Robot& robot) {
  ExcitationLimits L;
  const int n = robot.dof();
  L.qMin.resize(n);
  L.qMax.resize(n);
  L.qdMax.resize(n);
  L.qddMax.resize(n);
  for (int i = 0; i < n; ++i) {
    const JointLimits& j = robot.joints[i].limits;
    L.qMin[i] = j.q_min;
    L.qMax[i] = j.q_max;
    L.qdMax[i] = j.qd_max;
    L.qddMax[i] = j.qdd_max;
  }
  return L;
}

double excitationCriterion(const Model& model, const BaseParameterMap& base, const VecX& x,
                           const ExcitationOptions& o, VecX* gradient, double* condOut, double* sigmaMinOut) {
  const int n = model.n, Pb = base.size(), Kc = o.criterionSamples;
  if (n * Kc < Pb) throwBadInput("criterion_samples: n K_c must be at least P_b");
  const Model cm = criterionModel(model, o.vs);
  const FourierExcitation f = FourierExcitation::unpack(x, n, o.harmonics, o.period);
  VecX scale = VecX::Ones(Pb);
  if (o.nominalScaling) {  // §4.3 scaling: nominal
    const VecX bh = base.toBase(standardFromRobot(cm));
    const double eps = 1e-3 * bh.cwiseAbs().maxCoeff();
    for (int i = 0; i < Pb; ++i) scale[i] = std::max(std::abs(bh[i]), eps);
  }
  MatX Wb(n * Kc, Pb);
  std::vector<VecX> zs(Kc);
  VecX q, qd, qdd;
  for (int k = 0; k < Kc; ++k) {
    f.eval(k * o.period / Kc, q, qd, qdd);
    zs[k].resize(3 * n);
    zs[k] << q, qd, qdd;
    const MatX Y = fullRegressor<double>(cm, q, qd, qdd);
    for (int b = 0; b < Pb; ++b) Wb.block(n * k, b, n, 1) = Y.col(base.independent[b]) * scale[b];
  }
  Eigen::BDCSVD<MatX> svd(Wb, gradient ? (Eigen::ComputeThinU | Eigen::ComputeThinV) : 0);
  const VecX s = svd.singularValues();
  const double s1 = s[0], sP = s[Pb - 1], kappa = s1 / sP;
  if (condOut) *condOut = kappa;
  if (sigmaMinOut) *sigmaMinOut = sP;
  double J = 0;
  switch (o.criterion) {
    case ExcitationCriterion::Cond: J = kappa; break;
    case ExcitationCriterion::CondSigma: J = kappa + o.k2 / sP; break;
    case ExcitationCriterion::Birdy: J = kappa * kappa + o.k2 / sP; break;
    case ExcitationCriterion::LogDet: J = -2 * s.array().log().sum(); break;
  }
  if (!gradient) return J;
  // dJ/dσ_m for the singular values involved (§4.3 "Gradient").
  std::vector<int> which;
  std::vector<double> weight;
  const double dk1 = 1 / sP, dkP = -kappa / sP;  // ∂κ/∂σ1, ∂κ/∂σP
  switch (o.criterion) {
    case ExcitationCriterion::Cond: which = {0, Pb - 1}, weight = {dk1, dkP}; break;
    case ExcitationCriterion::CondSigma: which = {0, Pb - 1}, weight = {dk1, dkP - o.k2 / (sP * sP)}; break;
    case ExcitationCriterion::Birdy:
      which = {0, Pb - 1}, weight = {2 * kappa * dk1, 2 * kappa * dkP - o.k2 / (sP * sP)};
      break;
    case ExcitationCriterion::LogDet:
      for (int m = 0; m < Pb; ++m) which.push_back(m), weight.push_back(-2 / s[m]);
      break;
  }
  const MatX& U = svd.matrixU();
  const MatX& V = svd.matrixV();
  std::vector<VecX> vs;
  for (int m : which) vs.push_back(V.col(m).cwiseProduct(scale));
  gradient->setZero(x.size());
  std::vector<VecX> us(which.size()), gz;
  for (int k = 0; k < Kc; ++k) {
    for (std::size_t m = 0; m < which.size(); ++m) us[m] = U.block(n * k, which[m], n, 1);
    bilinearGradientAny(cm, base, zs[k], us, vs, gz);
    VecX g = VecX::Zero(3 * n);
    for (std::size_t m = 0; m < which.size(); ++m) g += weight[m] * gz[m];
    *gradient += f.basis(k * o.period / Kc).transpose() * g;
  }
  return J;
}

double feasibilityScale(const Model& model, const VecX& x, const ExcitationOptions& o) {
  const Grid g = constraintGrid(model, o);
  const int n = model.n;
  const VecX q0 = x.head(n);
  for (int i = 0; i < n; ++i)
    if (!(q0[i] > g.lo[i]) || !(q0[i] < g.hi[i]))
      throwBadInput("excitation: q0 of joint " + std::to_string(i + 1) + " (" + std::to_string(q0[i]) +
                    ") is outside its position box [" + std::to_string(g.lo[i]) + ", " + std::to_string(g.hi[i]) +
                    "] (limits with the margin)");
  VecX dx = x;
  dx.head(n).setZero();
  double s = 1;
  for (const MatX& B : g.B) {
    const VecX dz = B * dx;
    for (int r = 0; r < 3 * n; ++r) {
      const double base = r < n ? q0[r] : 0.0;
      if (dz[r] > 0 && std::isfinite(g.hi[r])) s = std::min(s, (g.hi[r] - base) / dz[r]);
      if (dz[r] < 0 && std::isfinite(g.lo[r])) s = std::min(s, (g.lo[r] - base) / dz[r]);
    }
  }
  return s;
}

ExcitationResult optimizeExcitation(const Model& model, const BaseParameterMap& base, const ExcitationOptions& o) {
  const int n = model.n, Nh = o.harmonics, nx = n * (2 * Nh + 1);
  if (Nh < 1) throwBadInput("harmonics must be at least 1");
  if (o.criterionSamples * n < 4 * base.size())
    throwBadInput("criterion_samples must be at least 4 P_b / n = " + std::to_string((4 * base.size() + n - 1) / n));
  const Grid grid = constraintGrid(model, o);
  const Model cm = criterionModel(model, o.vs);
  const VecX pNominal = standardFromRobot(cm);
  // `start: rest`: each start is projected onto the equalities A x = c before scaling (§4.2).
  MatX A;
  VecX c;
  if (o.startAtRest) restEqualities(model, o, A, c);
  const Eigen::CompleteOrthogonalDecomposition<MatX> cod = o.startAtRest ? Eigen::CompleteOrthogonalDecomposition<MatX>(A)
                                                                          : Eigen::CompleteOrthogonalDecomposition<MatX>();
  VecX qMid(n);
  for (int i = 0; i < n; ++i) {
    const double lo = o.limits.qMin.size() ? o.limits.qMin[i] : -kInf, hi = o.limits.qMax.size() ? o.limits.qMax[i] : kInf;
    qMid[i] = std::isfinite(lo) && std::isfinite(hi) ? 0.5 * (lo + hi) : 0.0;
  }
  optimize::SolverOptions so;  // §4.4 options
  so.hessian = optimize::Hessian::LimitedMemory;
  // L-BFGS memory 6 (Ipopt's default): each iteration costs 2 × memory extra KKT solves, and a
  // memory of 20 did not reach lower κ on the 2R case (20.85 against 20.26 after 300 iterations).
  so.limited_memory_max_history = 6;
  so.mu_strategy = optimize::MuStrategy::Adaptive;
  so.tol = o.tol;
  so.max_iter = o.maxIterations;
  so.bound_relax_factor = 0;  // the limits are hard: no relaxation of g_l, g_u
  // The KKT matrix holds 2·3n·K_g short rows (each on one joint's 2N_h + 1 variables) over only
  // n(2N_h + 1) variables. MUMPS' automatic ordering picks METIS above ~10 000 rows (PUMA,
  // K_g ≥ 300) and factorises ~8x slower than with AMD, whose fill here is only the
  // per-joint (2N_h + 1)² blocks (bench_identify: 2.3 → 0.3 s per iteration at K_g = 400).
  so.mumps_pivot_order = 0;
  so.extra["acceptable_tol"] = o.acceptableTol;
  so.progress_every = 10;
  optimize::StderrProgress progress(so.progress_every);

  ExcitationResult result;
  result.value = kInf;
  for (int r = 0; r < std::max(1, o.starts); ++r) {
    VecX x(nx);
    if (r == 0 && o.x0) {
      x = o.x0->pack();
    } else {  // §4.4: q0 at mid-range, a, b ~ U(−0.1, 0.1) from SplitMix64(seed + r) in layout order
      SplitMix64 rng(o.seed + r);
      x.head(n) = qMid;
      for (int i = n; i < nx; ++i) x[i] = rng.uniform(-0.1, 0.1);
    }
    if (o.startAtRest) x -= cod.solve(A * x - c);
    x.tail(nx - n) *= feasibilityScale(model, x, o);  // §4.2 feasible start
    ExcitationStart st;
    double c0 = 0;
    st.initialValue = excitationCriterion(model, base, x, o, nullptr, &c0);
    if (r == 0) result.initialCond = c0;
    if (o.progress)
      std::fprintf(stderr, "identify: excitation start %d of %d, %s %.6g\n", r + 1, std::max(1, o.starts),
                   criterionName(o.criterion), st.initialValue);
    ExcitationNlp nlp(model, base, o, grid, cm, pNominal, x);
    const optimize::SolveSummary sum = optimize::solveNlp(nlp, so, o.progress ? &progress : nullptr);
    st.iterations = sum.iterations;
    st.ipoptStatus = sum.return_name;
    st.message = sum.message;
    if (sum.solution.x.size() != static_cast<std::size_t>(nx)) {
      st.status = sum.return_name;
      st.feasible = false;
      result.starts.push_back(st);
      continue;
    }
    x = Eigen::Map<const VecX>(sum.solution.x.data(), nx);
    // Ipopt meets the linear rows to its constraint tolerance; the closed-form scaling of §4.2
    // makes the returned point exactly feasible on the grid (s = 1 when it already is).
    x.tail(nx - n) *= std::min(1.0, feasibilityScale(model, x, o));
    st.feasible = maxLinearViolation(grid, x) <= 1e-9 &&
                  (!o.limits.tauMax || torqueMaxima(cm, pNominal, grid, x, o.limits.tauMax, nullptr) <= 1e-6);
    const bool converged = optimize::succeeded(sum.status);
    st.status = converged ? sum.return_name
                : sum.status == optimize::Status::MaxIterations && st.feasible ? "max_iter_feasible"
                                                                               : sum.return_name;
    st.converged = converged;
    if (st.status == "max_iter_feasible")
      st.message = "stopped at the iteration limit (" + std::to_string(sum.iterations) +
                   ") at a feasible point; raise ipopt.max_iter for a lower criterion";
    st.value = excitationCriterion(model, base, x, o);
    if (o.progress)
      std::fprintf(stderr, "identify: excitation start %d: %s %.6g after %d iterations (%s)\n", r + 1,
                   criterionName(o.criterion), st.value, st.iterations, st.status.c_str());
    result.starts.push_back(st);
    if (st.feasible && st.value < result.value) {
      result.value = st.value;
      result.bestStart = r;
      result.best = FourierExcitation::unpack(x, n, Nh, o.period);
    }
  }
  if (!std::isfinite(result.value)) {
    std::string why;
    for (std::size_t r = 0; r < result.starts.size(); ++r)
      why += "; start " + std::to_string(r) + ": " + result.starts[r].status + " (" + result.starts[r].message + ")";
    throwNumerical("excitation: no start ended at a feasible point" + why);
  }
  const VecX xb = result.best.pack();
  excitationCriterion(model, base, xb, o, nullptr, &result.cond, &result.sigmaMin);
  // κ of the column-normalised base regressor (reported with every criterion).
  {
    MatX Wb(n * o.criterionSamples, base.size());
    VecX q, qd, qdd;
    for (int k = 0; k < o.criterionSamples; ++k) {
      result.best.eval(k * o.period / o.criterionSamples, q, qd, qdd);
      Wb.middleRows(n * k, n) = base.reduce(fullRegressor<double>(cm, q, qd, qdd));
    }
    VecX c(base.size());
    for (int i = 0; i < base.size(); ++i) c[i] = Wb.col(i).norm() > 0 ? 1 / Wb.col(i).norm() : 1;
    const VecX sv = Eigen::BDCSVD<MatX>(Wb * c.asDiagonal()).singularValues();
    result.condNormalised = sv[0] / sv[sv.size() - 1];
  }
  result.maxViolation = maxLinearViolation(grid, xb, &result.maxAbsQ, &result.maxAbsQd, &result.maxAbsQdd);
  {  // the same rows between the grid points: 8 K_g points (limits are enforced at K_g only)
    ExcitationOptions fine = o;
    fine.constraintSamples = 8 * o.constraintSamples;
    result.maxViolationBetween = std::max(0.0, maxLinearViolation(constraintGrid(model, fine), xb));
  }
  if (o.limits.tauMax) {
    VecX m;
    result.maxViolation = std::max(result.maxViolation, torqueMaxima(cm, pNominal, grid, xb, o.limits.tauMax, &m));
    result.maxAbsTau = m;
  }
  return result;
}

}  // namespace trajkit::identify
