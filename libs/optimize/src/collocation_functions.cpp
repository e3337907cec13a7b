// Constraint, Jacobian, objective and gradient values of the collocation NLP
// (spec/70 §O2.3, §O2.8, §O2.9, §O3.1). Value order mirrors Transcription::defectEntries.
#include "trajkit/optimize/collocation_functions.hpp"

#include "trajkit/core/error.hpp"

namespace trajkit::optimize {

CollocationFunctions::CollocationFunctions(const Transcription& tr, const Robot& robot,
                                           const DynamicsOptions& dynamics, const ObjectiveWeights& weights,
                                           const ObjectiveScales& scales, int jet_size)
    : tr_(tr), robot_(robot), weights_(weights), scales_(scales), id_(robot, dynamics, jet_size, tr.forward()) {
  const int n = tr.dof();
  tau_.resize(static_cast<std::size_t>(n));
  dtau_.resize(static_cast<std::size_t>(n * 3 * n));
  if (tr.forward()) {
    acc_.resize(static_cast<std::size_t>(tr.numPoints() * n));
    dacc_.resize(static_cast<std::size_t>(tr.numPoints() * n * 3 * n));
  }
}

void CollocationFunctions::forwardAccelerations(const double* z, bool derivatives) {
  const int n = tr_.dof();
  for (int p = 0; p < tr_.numPoints(); ++p) {  // q̈_p = FD(q_p, qd_p, tau_p)   (§O2.4 FD form)
    const double* b = z + tr_.offset(p);
    double* a = acc_.data() + p * n;
    if (derivatives) id_.evaluate(b, b + n, b + 2 * n, a, dacc_.data() + p * n * 3 * n);
    else id_.value(b, b + n, b + 2 * n, a);
  }
}

void CollocationFunctions::setFrameTargets(std::vector<FrameTarget> targets) {
  if (targets.size() != tr_.frameRows().size()) throwBadInput("collocation: one frame target per frame row block expected");
  for (std::size_t f = 0; f < targets.size(); ++f)
    if (frameRowCount(targets[f]) != tr_.frameRows()[f].rows) throwBadInput("collocation: frame target rows do not match the transcription");
  frames_ = std::move(targets);
}

void CollocationFunctions::constraints(const double* z, double* g) {
  const int n = tr_.dof();
  if (tr_.forward()) {
    forwardAccelerations(z, false);
    for (int p = 0; p < tr_.numPoints() && tr_.hasDynamicsRows(); ++p)  // q̈-limit rows
      for (int i = 0; i < n; ++i) g[tr_.dynamicsRow(p) + i] = acc_[static_cast<std::size_t>(p * n + i)];
  }
  for (int p = 0; p < tr_.numPoints() && !tr_.forward(); ++p) {  // e_p = tau_p − ID(q_p, qd_p, qdd_p)   (§O2.4)
    const double* b = z + tr_.offset(p);
    id_.value(b, b + n, b + 2 * n, tau_.data());
    double* e = g + tr_.dynamicsRow(p);
    for (int i = 0; i < n; ++i) e[i] = b[3 * n + i] - tau_[static_cast<std::size_t>(i)];
  }
  for (int k = 0; k < tr_.numIntervals(); ++k) {
    const double h = step(z, tr_.phaseOfInterval(k));
    const double* A = z + tr_.offset(tr_.pointOfNode(k));
    const double* B = z + tr_.offset(tr_.pointOfNode(k + 1));
    double* r = g + tr_.defectRow(k);
    const int pa = tr_.pointOfNode(k), pb = tr_.pointOfNode(k + 1);
    for (int i = 0; i < n; ++i) {
      const double qa = A[i], qb = B[i], va = A[n + i], vb = B[n + i], aa = acc(z, pa, i), ab = acc(z, pb, i);
      switch (tr_.scheme()) {
        case Scheme::Trapezoidal:  // ζ   (§O2.3 T)
          r[i] = qb - qa - h / 2 * (va + vb);
          r[n + i] = vb - va - h / 2 * (aa + ab);
          break;
        case Scheme::LinearAcceleration:  // λ   (§O2.3 LA)
          r[i] = qb - qa - h * va - h * h / 6 * (2 * aa + ab);
          r[n + i] = vb - va - h / 2 * (aa + ab);
          break;
        case Scheme::HermiteSimpson: {  // ι, σ   (§O2.3 HS)
          const double* C = z + tr_.offset(tr_.midpointOf(k));
          const double qc = C[i], vc = C[n + i], ac = acc(z, tr_.midpointOf(k), i);
          r[i] = qc - (qa + qb) / 2 - h / 8 * (va - vb);
          r[n + i] = vc - (va + vb) / 2 - h / 8 * (aa - ab);
          r[2 * n + i] = qb - qa - h / 6 * (va + 4 * vc + vb);
          r[3 * n + i] = vb - va - h / 6 * (aa + 4 * ac + ab);
          break;
        }
      }
    }
  }
  for (std::size_t f = 0; f < frames_.size(); ++f)  // r_p, r_R, c_R   (§O2.6)
    frameResidual(robot_, frames_[f], z + tr_.offset(tr_.pointOfNode(tr_.frameRows()[f].node)),
                  g + tr_.frameRow(static_cast<int>(f)));
  int row = tr_.timeRow();
  for (int v : tr_.timedVias()) {
    double s = 0;
    for (int phi = 0; phi < v; ++phi) s += z[phi];
    g[row++] = s;
  }
  if (tr_.hasTotalTimeRow()) {
    double s = 0;
    for (int phi = 0; phi < tr_.numPhases(); ++phi) s += z[phi];
    g[row++] = s;
  }
}

void CollocationFunctions::jacobian(const double* z, double* values) {
  const int n = tr_.dof();
  const int dirs = 3 * n;
  if (tr_.forward()) {
    forwardJacobian(z, values);
  } else {
    idJacobian(z, values);
  }
  std::vector<double> r;
  for (std::size_t f = 0; f < frames_.size(); ++f) {  // ∂r/∂q from Jets, rows × n   (§O2.9)
    r.resize(static_cast<std::size_t>(tr_.frameRows()[f].rows));
    frameResidual(robot_, frames_[f], z + tr_.offset(tr_.pointOfNode(tr_.frameRows()[f].node)), r.data(),
                  values + tr_.frameValue(static_cast<int>(f)));
  }
  double* v = values + tr_.timeValue();
  for (int vv : tr_.timedVias())
    for (int phi = 0; phi < vv; ++phi) *v++ = 1.0;
  if (tr_.hasTotalTimeRow())
    for (int phi = 0; phi < tr_.numPhases(); ++phi) *v++ = 1.0;
  (void)dirs;
}

// FD form (§O2.8): q̈-limit rows = ∂FD/∂(q, qd, tau); defect rows in the order of
// Transcription::forwardDefectEntries: dense blocks (linear coefficient + c_p·∂FD_i/∂block_p),
// then the sparse columns, then T_φ.
void CollocationFunctions::forwardJacobian(const double* z, double* values) {
  const int n = tr_.dof();
  const int w = 3 * n;
  forwardAccelerations(z, true);
  const auto D = [&](int p, int i, int j) { return dacc_[static_cast<std::size_t>((p * n + i) * w + j)]; };
  for (int p = 0; p < tr_.numPoints() && tr_.hasDynamicsRows(); ++p) {
    double* v = values + tr_.dynamicsValue(p);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < w; ++j) *v++ = D(p, i, j);
  }
  for (int k = 0; k < tr_.numIntervals(); ++k) {
    const int phi = tr_.phaseOfInterval(k);
    const int Nphi = tr_.phaseIntervals(phi);
    const bool f = tr_.phaseTimeFree(phi);
    const double h = step(z, phi);
    const int a = tr_.pointOfNode(k), b = tr_.pointOfNode(k + 1);
    const double* A = z + tr_.offset(a);
    const double* B = z + tr_.offset(b);
    double* v = values + tr_.defectValue(k);
    const auto put = [&](std::initializer_list<double> entries, double dT) {
      for (double e : entries) *v++ = e;
      if (f) *v++ = dT;
    };
    // block p of row i: c·∂FD_i/∂(q, qd, tau)_p, plus dq on q_p,i and dv on qd_p,i
    const auto dense = [&](int p, int i, double c, double dq, double dv) {
      for (int j = 0; j < w; ++j) *v++ = c * D(p, i, j) + (j == i ? dq : 0.0) + (j == n + i ? dv : 0.0);
    };
    const auto Aa = [&](int i) { return acc_[static_cast<std::size_t>(a * n + i)]; };
    const auto Ab = [&](int i) { return acc_[static_cast<std::size_t>(b * n + i)]; };
    switch (tr_.scheme()) {
      case Scheme::Trapezoidal:
        for (int i = 0; i < n; ++i) put({1, -1, -h / 2, -h / 2}, -(A[n + i] + B[n + i]) / (2 * Nphi));
        for (int i = 0; i < n; ++i) {  // ζ^qd
          dense(a, i, -h / 2, 0, -1), dense(b, i, -h / 2, 0, 1);
          put({}, -(Aa(i) + Ab(i)) / (2 * Nphi));
        }
        break;
      case Scheme::LinearAcceleration:
        for (int i = 0; i < n; ++i) {  // λ^q
          dense(a, i, -h * h / 3, -1, -h), dense(b, i, -h * h / 6, 1, 0);
          put({}, -(A[n + i] + h * (2 * Aa(i) + Ab(i)) / 3) / Nphi);
        }
        for (int i = 0; i < n; ++i) {  // λ^qd
          dense(a, i, -h / 2, 0, -1), dense(b, i, -h / 2, 0, 1);
          put({}, -(Aa(i) + Ab(i)) / (2 * Nphi));
        }
        break;
      case Scheme::HermiteSimpson: {
        const int c = tr_.midpointOf(k);
        const double* C = z + tr_.offset(c);
        const auto Ac = [&](int i) { return acc_[static_cast<std::size_t>(c * n + i)]; };
        for (int i = 0; i < n; ++i) put({1, -0.5, -0.5, -h / 8, h / 8}, -(A[n + i] - B[n + i]) / (8 * Nphi));
        for (int i = 0; i < n; ++i) {  // ι^qd
          dense(a, i, -h / 8, 0, -0.5), dense(b, i, h / 8, 0, -0.5);
          put({1}, -(Aa(i) - Ab(i)) / (8 * Nphi));
        }
        for (int i = 0; i < n; ++i)
          put({1, -1, -h / 6, -4 * h / 6, -h / 6}, -(A[n + i] + 4 * C[n + i] + B[n + i]) / (6 * Nphi));
        for (int i = 0; i < n; ++i) {  // σ^qd
          dense(a, i, -h / 6, 0, -1), dense(c, i, -4 * h / 6, 0, 0), dense(b, i, -h / 6, 0, 1);
          put({}, -(Aa(i) + 4 * Ac(i) + Ab(i)) / (6 * Nphi));
        }
        break;
      }
    }
  }
}

void CollocationFunctions::idJacobian(const double* z, double* values) {
  const int n = tr_.dof();
  const int dirs = 3 * n;
  for (int p = 0; p < tr_.numPoints(); ++p) {  // −∂ID/∂(q, qd, qdd), then +1 on tau_p,i   (§O2.9)
    const double* b = z + tr_.offset(p);
    id_.evaluate(b, b + n, b + 2 * n, tau_.data(), dtau_.data());
    double* v = values + tr_.dynamicsValue(p);
    for (int i = 0; i < n; ++i) {
      for (int d = 0; d < dirs; ++d) *v++ = -dtau_[static_cast<std::size_t>(i * dirs + d)];
      *v++ = 1.0;
    }
  }
  for (int k = 0; k < tr_.numIntervals(); ++k) {
    const int phi = tr_.phaseOfInterval(k);
    const int Nphi = tr_.phaseIntervals(phi);
    const bool f = tr_.phaseTimeFree(phi);
    const double h = step(z, phi);
    const double* A = z + tr_.offset(tr_.pointOfNode(k));
    const double* B = z + tr_.offset(tr_.pointOfNode(k + 1));
    double* v = values + tr_.defectValue(k);
    const auto put = [&](std::initializer_list<double> entries, double dT) {
      for (double e : entries) *v++ = e;
      if (f) *v++ = dT;
    };
    switch (tr_.scheme()) {
      case Scheme::Trapezoidal:
        for (int i = 0; i < n; ++i) put({1, -1, -h / 2, -h / 2}, -(A[n + i] + B[n + i]) / (2 * Nphi));
        for (int i = 0; i < n; ++i) put({1, -1, -h / 2, -h / 2}, -(A[2 * n + i] + B[2 * n + i]) / (2 * Nphi));
        break;
      case Scheme::LinearAcceleration:
        for (int i = 0; i < n; ++i)
          put({1, -1, -h, -h * h / 3, -h * h / 6},
              -(A[n + i] + h * (2 * A[2 * n + i] + B[2 * n + i]) / 3) / Nphi);
        for (int i = 0; i < n; ++i) put({1, -1, -h / 2, -h / 2}, -(A[2 * n + i] + B[2 * n + i]) / (2 * Nphi));
        break;
      case Scheme::HermiteSimpson: {
        const double* C = z + tr_.offset(tr_.midpointOf(k));
        for (int i = 0; i < n; ++i) put({1, -0.5, -0.5, -h / 8, h / 8}, -(A[n + i] - B[n + i]) / (8 * Nphi));
        for (int i = 0; i < n; ++i)
          put({1, -0.5, -0.5, -h / 8, h / 8}, -(A[2 * n + i] - B[2 * n + i]) / (8 * Nphi));
        for (int i = 0; i < n; ++i)
          put({1, -1, -h / 6, -4 * h / 6, -h / 6}, -(A[n + i] + 4 * C[n + i] + B[n + i]) / (6 * Nphi));
        for (int i = 0; i < n; ++i)
          put({1, -1, -h / 6, -4 * h / 6, -h / 6},
              -(A[2 * n + i] + 4 * C[2 * n + i] + B[2 * n + i]) / (6 * Nphi));
        break;
      }
    }
  }
}

namespace {

// Σ_i W_i a_i b_i over n entries.
double wdot(const VecX& W, const double* a, const double* b, int n) {
  double s = 0;
  for (int i = 0; i < n; ++i) s += W[i] * a[i] * b[i];
  return s;
}

// Quadrature of ∫‖v‖²_W over one interval divided by h (§O2.3), and its gradient
// (also divided by h) w.r.t. v_a, v_c, v_b accumulated with factor `s`.
double quadratureOverH(Scheme scheme, const VecX& W, const double* a, const double* c, const double* b, int n) {
  switch (scheme) {
    case Scheme::Trapezoidal: return (wdot(W, a, a, n) + wdot(W, b, b, n)) / 2;
    case Scheme::HermiteSimpson: return (wdot(W, a, a, n) + 4 * wdot(W, c, c, n) + wdot(W, b, b, n)) / 6;
    case Scheme::LinearAcceleration: return (wdot(W, a, a, n) + wdot(W, a, b, n) + wdot(W, b, b, n)) / 3;
  }
  return 0;
}

void quadratureGradient(Scheme scheme, const VecX& W, const double* a, const double* c, const double* b, int n,
                        double s, double* ga, double* gc, double* gb) {
  for (int i = 0; i < n; ++i) {
    switch (scheme) {
      case Scheme::Trapezoidal:
        ga[i] += s * W[i] * a[i];
        gb[i] += s * W[i] * b[i];
        break;
      case Scheme::HermiteSimpson:
        ga[i] += s * W[i] * a[i] / 3;
        gc[i] += s * W[i] * c[i] * 4 / 3;
        gb[i] += s * W[i] * b[i] / 3;
        break;
      case Scheme::LinearAcceleration:
        ga[i] += s * W[i] * (2 * a[i] + b[i]) / 3;
        gb[i] += s * W[i] * (2 * b[i] + a[i]) / 3;
        break;
    }
  }
}

// h · ∫‖q⃛‖²_W over one interval (jerk of the q̈ interpolant; (HS): q̈ quadratic through
// qdd_a, qdd_c, qdd_b, Simpson on the square: (1/6)(‖ĵ₀‖² + 4‖ĵ_m‖² + ‖ĵ₁‖²) with ĵ = h·j).
double jerkTimesH(Scheme scheme, const VecX& W, const double* a, const double* c, const double* b, int n) {
  double s = 0;
  for (int i = 0; i < n; ++i) {
    if (scheme == Scheme::HermiteSimpson) {
      const double j0 = -3 * a[i] + 4 * c[i] - b[i], jm = b[i] - a[i], j1 = a[i] - 4 * c[i] + 3 * b[i];
      s += W[i] * (j0 * j0 + 4 * jm * jm + j1 * j1) / 6;
    } else {
      const double d = b[i] - a[i];
      s += W[i] * d * d;
    }
  }
  return s;
}

void jerkGradient(Scheme scheme, const VecX& W, const double* a, const double* c, const double* b, int n, double s,
                  double* ga, double* gc, double* gb) {
  for (int i = 0; i < n; ++i) {
    if (scheme == Scheme::HermiteSimpson) {
      const double j0 = -3 * a[i] + 4 * c[i] - b[i], jm = b[i] - a[i], j1 = a[i] - 4 * c[i] + 3 * b[i];
      const double k = s * W[i] * 2 / 6;
      ga[i] += k * (-3 * j0 - 4 * jm + j1);
      gc[i] += k * (4 * j0 - 4 * j1);
      gb[i] += k * (-j0 + 4 * jm + 3 * j1);
    } else {
      const double d = 2 * s * W[i] * (b[i] - a[i]);
      ga[i] -= d;
      gb[i] += d;
    }
  }
}

}  // namespace

MatX CollocationFunctions::accelerations(const double* z) {
  const int n = tr_.dof();
  if (tr_.forward()) forwardAccelerations(z, false);
  MatX a(tr_.numPoints(), n);
  for (int p = 0; p < tr_.numPoints(); ++p)
    for (int i = 0; i < n; ++i) a(p, i) = acc(z, p, i);
  return a;
}

ObjectiveTerms CollocationFunctions::objectiveTerms(const double* z) const {
  const int n = tr_.dof();
  const Scheme sc = tr_.scheme();
  const bool hs = sc == Scheme::HermiteSimpson;
  const int to = tr_.tauOffset();
  ObjectiveTerms t;
  double T = 0;
  for (int phi = 0; phi < tr_.numPhases(); ++phi) T += z[phi];
  double E = 0, A = 0, Jk = 0;
  const bool needE = weights_.energy + weights_.reg_torque > 0, needA = weights_.acceleration > 0,
             needJ = weights_.jerk + weights_.reg_jerk > 0;
  for (int k = 0; k < tr_.numIntervals(); ++k) {
    const double h = step(z, tr_.phaseOfInterval(k));
    const double* a = z + tr_.offset(tr_.pointOfNode(k));
    const double* b = z + tr_.offset(tr_.pointOfNode(k + 1));
    const double* c = hs ? z + tr_.offset(tr_.midpointOf(k)) : a;
    if (needE) E += h * quadratureOverH(sc, scales_.w_tau, a + to, c + to, b + to, n);
    if (needA) A += h * quadratureOverH(sc, scales_.w_acc, a + 2 * n, c + 2 * n, b + 2 * n, n);
    if (needJ) Jk += jerkTimesH(sc, scales_.w_jerk, a + 2 * n, c + 2 * n, b + 2 * n, n) / h;
  }
  t.time = weights_.time * T;
  t.energy = weights_.energy * E;
  t.acceleration = weights_.acceleration * A;
  t.jerk = weights_.jerk * Jk;
  t.regularisation = weights_.reg_torque * E + weights_.reg_jerk * Jk;
  t.energy_integral = E;
  t.value = t.time + t.energy + t.acceleration + t.jerk + t.regularisation;
  return t;
}

void CollocationFunctions::gradient(const double* z, double* grad) const {
  const int n = tr_.dof();
  const Scheme sc = tr_.scheme();
  const bool hs = sc == Scheme::HermiteSimpson;
  const int to = tr_.tauOffset();
  std::fill(grad, grad + tr_.numVariables(), 0.0);
  for (int phi = 0; phi < tr_.numPhases(); ++phi) grad[phi] = weights_.time;
  const double cE = weights_.energy + weights_.reg_torque, cA = weights_.acceleration,
               cJ = weights_.jerk + weights_.reg_jerk;
  std::vector<double> dummy(static_cast<std::size_t>(n));
  for (int k = 0; k < tr_.numIntervals(); ++k) {
    const int phi = tr_.phaseOfInterval(k);
    const double h = step(z, phi), Nphi = tr_.phaseIntervals(phi);
    const int ia = tr_.offset(tr_.pointOfNode(k)), ib = tr_.offset(tr_.pointOfNode(k + 1));
    const int ic = hs ? tr_.offset(tr_.midpointOf(k)) : -1;
    const double *a = z + ia, *b = z + ib, *c = hs ? z + ic : a;
    double* gc = hs ? grad + ic : dummy.data();
    // d/dT_φ of h·q = q/N_φ; of r/h = −r/(h T_φ)   (§O3.1)
    if (cE > 0) {
      grad[phi] += cE * quadratureOverH(sc, scales_.w_tau, a + to, c + to, b + to, n) / Nphi;
      quadratureGradient(sc, scales_.w_tau, a + to, c + to, b + to, n, cE * h, grad + ia + to,
                         hs ? gc + to : gc, grad + ib + to);
    }
    if (cA > 0) {
      grad[phi] += cA * quadratureOverH(sc, scales_.w_acc, a + 2 * n, c + 2 * n, b + 2 * n, n) / Nphi;
      quadratureGradient(sc, scales_.w_acc, a + 2 * n, c + 2 * n, b + 2 * n, n, cA * h, grad + ia + 2 * n,
                         hs ? gc + 2 * n : gc, grad + ib + 2 * n);
    }
    if (cJ > 0) {
      const double r = jerkTimesH(sc, scales_.w_jerk, a + 2 * n, c + 2 * n, b + 2 * n, n);
      grad[phi] -= cJ * r / (h * z[phi]);
      jerkGradient(sc, scales_.w_jerk, a + 2 * n, c + 2 * n, b + 2 * n, n, cJ / h, grad + ia + 2 * n,
                   hs ? gc + 2 * n : gc, grad + ib + 2 * n);
    }
    if (!hs) std::fill(dummy.begin(), dummy.end(), 0.0);
  }
  // Fixed phase durations keep their gradient entries: Ipopt ignores fixed variables.
}

}  // namespace trajkit::optimize
