// Fourier excitation (spec/90 §4.1) and synthetic measurements (§7.3).
#include "trajkit/identify/data.hpp"

#include <cmath>

#include "trajkit/core/error.hpp"
#include "trajkit/identify/random.hpp"

namespace trajkit::identify {

VecX SampleSet::stackedTorque() const {
  const int n = static_cast<int>(tau.cols()), N = static_cast<int>(tau.rows());
  VecX y(N * n);
  for (int k = 0; k < N; ++k)
    for (int j = 0; j < n; ++j) y[n * k + j] = tau(k, j);
  return y;
}

void FourierExcitation::eval(double t, VecX& q, VecX& qd, VecX& qdd) const {
  const int n = dof();
  const double wf = 2 * M_PI / period;
  q = q0;
  qd = VecX::Zero(n);
  qdd = VecX::Zero(n);
  for (int l = 1; l <= harmonics; ++l) {
    const double w = l * wf, s = std::sin(w * t), c = std::cos(w * t);
    for (int i = 0; i < n; ++i) {
      const double A = a(i, l - 1), B = b(i, l - 1);
      q[i] += A / w * s - B / w * c;
      qd[i] += A * c + B * s;
      qdd[i] += w * (B * c - A * s);
    }
  }
}

MatX FourierExcitation::basis(double t) const {
  const int n = dof(), Nh = harmonics;
  const double wf = 2 * M_PI / period;
  MatX B = MatX::Zero(3 * n, n * (2 * Nh + 1));
  for (int i = 0; i < n; ++i) {
    B(i, i) = 1;
    for (int l = 1; l <= Nh; ++l) {
      const double w = l * wf, s = std::sin(w * t), c = std::cos(w * t);
      const int ca = n + i * Nh + (l - 1), cb = n + n * Nh + i * Nh + (l - 1);
      B(i, ca) = s / w;
      B(i, cb) = -c / w;
      B(n + i, ca) = c;
      B(n + i, cb) = s;
      B(2 * n + i, ca) = -w * s;
      B(2 * n + i, cb) = w * c;
    }
  }
  return B;
}

VecX FourierExcitation::pack() const {
  const int n = dof(), Nh = harmonics;
  VecX x(n * (2 * Nh + 1));
  x.head(n) = q0;
  for (int i = 0; i < n; ++i)
    for (int l = 0; l < Nh; ++l) {
      x[n + i * Nh + l] = a(i, l);
      x[n + n * Nh + i * Nh + l] = b(i, l);
    }
  return x;
}

FourierExcitation FourierExcitation::unpack(const VecX& x, int n, int harmonics, double period) {
  FourierExcitation f;
  f.period = period;
  f.harmonics = harmonics;
  f.q0 = x.head(n);
  f.a.resize(n, harmonics);
  f.b.resize(n, harmonics);
  for (int i = 0; i < n; ++i)
    for (int l = 0; l < harmonics; ++l) {
      f.a(i, l) = x[n + i * harmonics + l];
      f.b(i, l) = x[n + n * harmonics + i * harmonics + l];
    }
  return f;
}

SampleSet FourierExcitation::sample(double fs, int periods) const {
  const int n = dof();
  const int N = static_cast<int>(std::llround(periods * period * fs));
  SampleSet s;
  s.t.resize(N);
  s.q.resize(N, n);
  s.qd.resize(N, n);
  s.qdd.resize(N, n);
  VecX q, qd, qdd;
  for (int k = 0; k < N; ++k) {
    s.t[k] = k / fs;
    eval(s.t[k], q, qd, qdd);
    s.q.row(k) = q.transpose();
    s.qd.row(k) = qd.transpose();
    s.qdd.row(k) = qdd.transpose();
  }
  return s;
}

NoiseSpec NoiseSpec::level(const std::string& name, int n) {
  const double deg = M_PI / 180.0;
  double sq = 0, st = 0;
  if (name == "lowPosition") sq = 1e-4 * deg, st = 0.05;
  else if (name == "standard") sq = 1e-3 * deg, st = 0.05;
  else if (name == "highTorque") sq = 1e-3 * deg, st = 0.10;
  else if (name == "highPosition") sq = 1e-2 * deg, st = 0.05;
  else if (name == "highPositionTorque") sq = 1e-2 * deg, st = 0.10;
  else
    throwBadInput("unknown noise level '" + name +
                  "' (expected lowPosition, standard, highTorque, highPosition or highPositionTorque)");
  return {VecX::Constant(n, sq), VecX::Constant(n, st)};
}

MatX torquesOf(const Model& model, const VecX& p, const MatX& q, const MatX& qd, const MatX& qdd) {
  MatX tau(q.rows(), model.n);
  for (int k = 0; k < q.rows(); ++k)
    tau.row(k) = (fullRegressor<double>(model, q.row(k).transpose(), qd.row(k).transpose(), qdd.row(k).transpose()) * p)
                     .transpose();
  return tau;
}

MeasuredData simulateMeasurements(const Model& model, const VecX& pTrue, const FourierExcitation& x, double fs,
                                  int periods, const NoiseSpec& noise, std::uint64_t seed,
                                  const std::vector<Outlier>& outliers, MatX* noiseFreeTau) {
  const int n = model.n;
  if (x.dof() != n) throwBadInput("the excitation has " + std::to_string(x.dof()) + " joints, the robot " + std::to_string(n));
  const SampleSet s = x.sample(fs, periods);
  const int N = s.rows();
  MeasuredData d;
  d.t = s.t;
  d.tau = torquesOf(model, pTrue, s.q, s.qd, s.qdd);
  if (noiseFreeTau) *noiseFreeTau = d.tau;
  d.q = s.q;
  SplitMix64 rng(seed);
  const bool qNoise = (noise.sigmaQ.array() > 0).any();
  if (qNoise) {
    for (int k = 0; k < N; ++k)
      for (int j = 0; j < n; ++j) d.q(k, j) += noise.sigmaQ[j] * rng.normal();
  } else {  // exact positions: keep the exact derivatives (nothing to filter)
    d.qd = s.qd;
    d.qdd = s.qdd;
  }
  for (int k = 0; k < N; ++k)
    for (int j = 0; j < n; ++j) d.tau(k, j) += noise.sigmaTau[j] * rng.normal();
  for (const Outlier& o : outliers)
    for (int k = o.offset; k < N; k += o.every) d.tau(k, o.joint) += o.value;
  d.meta["period_s"] = std::to_string(x.period);
  d.source = "simulate";
  return d;
}

}  // namespace trajkit::identify
