// Exact Hessian of the collocation Lagrangian (spec/70 §O2.10); see collocation_hessian.hpp.
// The defect and objective terms differentiate the formulas of collocation_functions.cpp
// (§O2.3, §O3.1) twice; tests check the whole against finite differences of the exact gradient
// of the Lagrangian and against Ipopt's second-order derivative test.
#include "trajkit/optimize/collocation_hessian.hpp"

#include <algorithm>
#include <cmath>

#include "trajkit/core/error.hpp"

namespace trajkit::optimize {

namespace {

std::uint64_t key(int r, int c) { return (static_cast<std::uint64_t>(r) << 32) | static_cast<std::uint32_t>(c); }

// Lower-triangle index of (i, j), j ≤ i, inside a point's 3n×3n block.
int tri(int i, int j) { return i * (i + 1) / 2 + j; }

}  // namespace

// Registers pairs (structure) or adds values into their slots.
struct CollocationHessian::Sink {
  CollocationHessian* self = nullptr;  // structure mode when values == nullptr
  double* values = nullptr;
  void add(int r, int c, double v) {
    if (!values) self->reg(r, c);
    else values[self->slot(r, c)] += v;
  }
};

int CollocationHessian::reg(int r, int c) {
  if (r < c) std::swap(r, c);
  const auto [it, added] = slots_.try_emplace(key(r, c), nonzeros());
  if (added) rows_.push_back(r), cols_.push_back(c);
  return it->second;
}

int CollocationHessian::slot(int r, int c) const {
  if (r < c) std::swap(r, c);
  return slots_.at(key(r, c));
}

CollocationHessian::CollocationHessian(const Transcription& tr, const Robot& robot, const DynamicsOptions& dynamics,
                                       const ObjectiveWeights& weights, const ObjectiveScales& scales)
    : tr_(tr), robot_(robot), dynamics_(dynamics), weights_(weights), scales_(scales) {
  if (!supports(tr))
    throwBadInput("solver.hessian: the exact Hessian covers dynamics: inverse with joint-space goals and vias only; "
                  "expected hessian: limited_memory or auto");
  const int n = tr.dof();
  const int w = 3 * n;
  for (int p = 0; p < tr.numPoints(); ++p)  // the (q, q̇, q̈) blocks first, contiguous, in tri() order
    for (int i = 0; i < w; ++i)
      for (int j = 0; j <= i; ++j) reg(tr.offset(p) + i, tr.offset(p) + j);
  std::vector<double> ones(static_cast<std::size_t>(tr.numVariables()), 1.0);
  std::vector<double> lambda(static_cast<std::size_t>(tr.numConstraints()), 1.0);
  Sink s{this, nullptr};
  exactTerms(ones.data(), 1.0, lambda.data(), s);
  ws_.resize(n);
  M_.resize(w, 2 * n);
}

template <class S>
void CollocationHessian::exactTerms(const double* z, double sigma, const double* lambda, S& sink) const {
  const int n = tr_.dof();
  const Scheme sc = tr_.scheme();
  const bool hs = sc == Scheme::HermiteSimpson;
  const int to = tr_.tauOffset();
  const double cE = sigma * (weights_.energy + weights_.reg_torque), cA = sigma * weights_.acceleration,
               cJ = sigma * (weights_.jerk + weights_.reg_jerk);
  for (int k = 0; k < tr_.numIntervals(); ++k) {
    const int phi = tr_.phaseOfInterval(k);
    const bool f = tr_.phaseTimeFree(phi);
    const double N = tr_.phaseIntervals(phi), T = z[phi], h = T / N;
    const int a = tr_.offset(tr_.pointOfNode(k)), b = tr_.offset(tr_.pointOfNode(k + 1));
    const int c = hs ? tr_.offset(tr_.midpointOf(k)) : -1;
    const double* L = lambda + tr_.defectRow(k);
    // Defects (§O2.3): bilinear in T_φ (through h = T_φ/N_φ) and q̇ / q̈; (LA) also h².
    if (f) {
      for (int i = 0; i < n; ++i) {
        const int va = a + n + i, vb = b + n + i, aa = a + 2 * n + i, ab = b + 2 * n + i;
        switch (sc) {
          case Scheme::Trapezoidal:
            sink.add(va, phi, -L[i] / (2 * N)), sink.add(vb, phi, -L[i] / (2 * N));
            sink.add(aa, phi, -L[n + i] / (2 * N)), sink.add(ab, phi, -L[n + i] / (2 * N));
            break;
          case Scheme::LinearAcceleration:  // λ^q = qb − qa − h va − h²/6 (2 aa + ab)
            sink.add(va, phi, -L[i] / N);
            sink.add(aa, phi, -L[i] * 2 * T / (3 * N * N)), sink.add(ab, phi, -L[i] * T / (3 * N * N));
            sink.add(phi, phi, -L[i] * (2 * z[aa] + z[ab]) / (3 * N * N));
            sink.add(aa, phi, -L[n + i] / (2 * N)), sink.add(ab, phi, -L[n + i] / (2 * N));
            break;
          case Scheme::HermiteSimpson: {
            const int vc = c + n + i, ac = c + 2 * n + i;
            sink.add(va, phi, -L[i] / (8 * N)), sink.add(vb, phi, L[i] / (8 * N));
            sink.add(aa, phi, -L[n + i] / (8 * N)), sink.add(ab, phi, L[n + i] / (8 * N));
            sink.add(va, phi, -L[2 * n + i] / (6 * N)), sink.add(vc, phi, -4 * L[2 * n + i] / (6 * N));
            sink.add(vb, phi, -L[2 * n + i] / (6 * N));
            sink.add(aa, phi, -L[3 * n + i] / (6 * N)), sink.add(ac, phi, -4 * L[3 * n + i] / (6 * N));
            sink.add(ab, phi, -L[3 * n + i] / (6 * N));
            break;
          }
        }
      }
    }
    // Quadratures h·Q(v) (§O3.1): ∂²/∂v² = h ∇²Q, ∂²/∂T∂v = ∇Q/N (Q quadratic, T linear).
    const auto quadrature = [&](double coef, const VecX& W, int off) {
      if (!(coef > 0)) return;
      for (int i = 0; i < n; ++i) {
        const int ia = a + off + i, ib = b + off + i;
        const double wi = coef * W[i];
        switch (sc) {
          case Scheme::Trapezoidal:
            sink.add(ia, ia, wi * h), sink.add(ib, ib, wi * h);
            if (f) sink.add(ia, phi, wi * z[ia] / N), sink.add(ib, phi, wi * z[ib] / N);
            break;
          case Scheme::HermiteSimpson: {
            const int ic = c + off + i;
            sink.add(ia, ia, wi * h / 3), sink.add(ic, ic, 4 * wi * h / 3), sink.add(ib, ib, wi * h / 3);
            if (f)
              sink.add(ia, phi, wi * z[ia] / (3 * N)), sink.add(ic, phi, 4 * wi * z[ic] / (3 * N)),
                  sink.add(ib, phi, wi * z[ib] / (3 * N));
            break;
          }
          case Scheme::LinearAcceleration:
            sink.add(ia, ia, 2 * wi * h / 3), sink.add(ib, ib, 2 * wi * h / 3), sink.add(ib, ia, wi * h / 3);
            if (f)
              sink.add(ia, phi, wi * (2 * z[ia] + z[ib]) / (3 * N)), sink.add(ib, phi, wi * (2 * z[ib] + z[ia]) / (3 * N));
            break;
        }
      }
    };
    quadrature(cE, scales_.w_tau, to);
    quadrature(cA, scales_.w_acc, 2 * n);
    // Jerk R(q̈)/h (§O3.1), R quadratic: ∂² = ∇²R/h, ∂²/∂T∂q̈ = −∇R/(hT), ∂²/∂T² = 2R/(hT²).
    if (cJ > 0) {
      for (int i = 0; i < n; ++i) {
        const int ia = a + 2 * n + i, ib = b + 2 * n + i;
        const double wi = cJ * scales_.w_jerk[i];
        if (!hs) {  // R = W (b − a)²
          const double d = z[ib] - z[ia];
          sink.add(ia, ia, 2 * wi / h), sink.add(ib, ib, 2 * wi / h), sink.add(ib, ia, -2 * wi / h);
          if (f) {
            sink.add(ia, phi, 2 * wi * d / (h * T)), sink.add(ib, phi, -2 * wi * d / (h * T));
            sink.add(phi, phi, 2 * wi * d * d / (h * T * T));
          }
        } else {  // R = W (j0² + 4 jm² + j1²)/6, j0 = −3a + 4c − b, jm = b − a, j1 = a − 4c + 3b
          const int ic = c + 2 * n + i;
          const double A = z[ia], C = z[ic], B = z[ib];
          const double j0 = -3 * A + 4 * C - B, jm = B - A, j1 = A - 4 * C + 3 * B;
          const double k2 = 2 * wi / 6;
          sink.add(ia, ia, 14 * k2 / h), sink.add(ic, ic, 32 * k2 / h), sink.add(ib, ib, 14 * k2 / h);
          sink.add(ic, ia, -16 * k2 / h), sink.add(ib, ia, 2 * k2 / h), sink.add(ib, ic, -16 * k2 / h);
          if (f) {
            const double ga = k2 * (-3 * j0 - 4 * jm + j1), gc = k2 * (4 * j0 - 4 * j1), gb = k2 * (-j0 + 4 * jm + 3 * j1);
            sink.add(ia, phi, -ga / (h * T)), sink.add(ic, phi, -gc / (h * T)), sink.add(ib, phi, -gb / (h * T));
            const double R = wi * (j0 * j0 + 4 * jm * jm + j1 * j1) / 6;
            sink.add(phi, phi, 2 * R / (h * T * T));
          }
        }
      }
    }
  }
}

// −Σ_i λ_{p,i} ∇²ID_i per point: columns j ∈ (q, q̇) of ∇(λᵀID) by central differences of the
// exact gradient (λᵀ∂ID/∂q, λᵀ∂ID/∂q̇, λᵀH), the (q, q̇) block symmetrised; the q̈ rows of those
// columns give the (q̈, q) entries; (q̈, q̇) and (q̈, q̈) are 0 since ID = H(q) q̈ + h(q, q̇).
void CollocationHessian::dynamicsBlocks(const double* z, const double* lambda, double* values) {
  const int n = tr_.dof(), w = 3 * n;
  const auto gradient = [&](Eigen::Ref<VecX> g, const Eigen::Map<const VecX>& lam) {
    rneaDerivatives(robot_, q_, qd_, qdd_, ws_, dq_, dqd_, dqdd_, dynamics_);
    g.segment(0, n) = dq_.transpose() * lam;
    g.segment(n, n) = dqd_.transpose() * lam;
    g.segment(2 * n, n) = dqdd_.transpose() * lam;
  };
  gp_.resize(w), gm_.resize(w);
  for (int p = 0; p < tr_.numPoints(); ++p) {
    const double* x = z + tr_.offset(p);
    const Eigen::Map<const VecX> lam(lambda + tr_.dynamicsRow(p), n);
    if (lam.isZero(0)) continue;
    q_ = Eigen::Map<const VecX>(x, n), qd_ = Eigen::Map<const VecX>(x + n, n), qdd_ = Eigen::Map<const VecX>(x + 2 * n, n);
    for (int j = 0; j < 2 * n; ++j) {
      double& v = j < n ? q_[j] : qd_[j - n];
      const double x0 = v, step = kStep * std::max(1.0, std::abs(x0));
      v = x0 + step;
      gradient(gp_, lam);
      v = x0 - step;
      gradient(gm_, lam);
      v = x0;
      M_.col(j) = (gp_ - gm_) / (2 * step);
    }
    double* block = values + p * (w * (w + 1) / 2);  // registered first, point by point
    for (int i = 0; i < w; ++i)
      for (int j = 0; j <= i; ++j) {
        double v = 0;
        if (i < 2 * n) v = (M_(i, j) + M_(j, i)) / 2;
        else if (j < 2 * n) v = M_(i, j);
        block[tri(i, j)] -= v;  // e_p = tau_p − ID
      }
  }
}

void CollocationHessian::values(const double* z, double sigma, const double* lambda, double* values) {
  std::fill(values, values + nonzeros(), 0.0);
  dynamicsBlocks(z, lambda, values);
  Sink s{this, values};
  exactTerms(z, sigma, lambda, s);
}

}  // namespace trajkit::optimize
