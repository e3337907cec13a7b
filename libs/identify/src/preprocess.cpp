// Preprocessing (spec/90 §5): Butterworth design, filtfilt, differences, period averaging.
#include "trajkit/identify/preprocess.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

#include "trajkit/core/error.hpp"

namespace trajkit::identify {
namespace {

using cd = std::complex<double>;

/// Coefficients of Π (z − r_k), highest power first.
std::vector<cd> polyFromRoots(const std::vector<cd>& roots) {
  std::vector<cd> c{1.0};
  for (const cd& r : roots) {
    std::vector<cd> next(c.size() + 1, 0.0);
    for (std::size_t i = 0; i < c.size(); ++i) {
      next[i] += c[i];
      next[i + 1] -= r * c[i];
    }
    c = next;
  }
  return c;
}

VecX reversed(const VecX& x) { return x.reverse(); }

}  // namespace

IirCoeffs butterworthLowpass(int order, double fc, double fs) {
  if (order < 1) throwBadInput("Butterworth order must be at least 1");
  if (!(fc > 0) || !(fc < fs / 2)) throwBadInput("Butterworth cut-off must lie in (0, fs/2)");
  // Analog prototype poles, pre-warped cut-off (scipy: fs = 2, warped = 4 tan(π Wn / 2)).
  const double Wn = fc / (fs / 2);
  const double warped = 4.0 * std::tan(M_PI * Wn / 2.0);
  std::vector<cd> poles;
  for (int k = 0; k < order; ++k) {
    const double m = -order + 1 + 2 * k;
    poles.push_back(-std::exp(cd(0, M_PI * m / (2.0 * order))) * warped);
  }
  // Bilinear transform z = (4 + s)/(4 − s); all zeros at z = −1.
  cd gain = std::pow(warped, order);
  std::vector<cd> zpoles, zzeros(order, cd(-1, 0));
  cd den = 1.0;
  for (const cd& p : poles) {
    zpoles.push_back((4.0 + p) / (4.0 - p));
    den *= (4.0 - p);
  }
  gain = gain / den;
  const std::vector<cd> bc = polyFromRoots(zzeros), ac = polyFromRoots(zpoles);
  IirCoeffs f;
  f.b.resize(order + 1);
  f.a.resize(order + 1);
  for (int i = 0; i <= order; ++i) {
    f.b[i] = (gain * bc[i]).real();
    f.a[i] = ac[i].real();
  }
  return f;
}

VecX lfilter(const IirCoeffs& f, const VecX& x, const VecX& zi) {
  const int m = static_cast<int>(std::max(f.a.size(), f.b.size()));
  VecX b = VecX::Zero(m), a = VecX::Zero(m);
  b.head(f.b.size()) = f.b / f.a[0];
  a.head(f.a.size()) = f.a / f.a[0];
  VecX z = zi.size() == m - 1 ? zi : VecX(VecX::Zero(m - 1));
  VecX y(x.size());
  for (int k = 0; k < x.size(); ++k) {
    const double yk = b[0] * x[k] + (m > 1 ? z[0] : 0.0);
    for (int i = 0; i < m - 2; ++i) z[i] = b[i + 1] * x[k] - a[i + 1] * yk + z[i + 1];
    if (m > 1) z[m - 2] = b[m - 1] * x[k] - a[m - 1] * yk;
    y[k] = yk;
  }
  return y;
}

VecX lfilterZi(const IirCoeffs& f) {
  const int m = static_cast<int>(std::max(f.a.size(), f.b.size()));
  VecX b = VecX::Zero(m), a = VecX::Zero(m);
  b.head(f.b.size()) = f.b / f.a[0];
  a.head(f.a.size()) = f.a / f.a[0];
  // (I − Cᵀ) zi = b[1:] − a[1:] b[0], C the companion matrix of a (scipy.signal.lfilter_zi)
  MatX IminusA = MatX::Identity(m - 1, m - 1);
  for (int i = 0; i < m - 1; ++i) IminusA(i, 0) += a[i + 1];
  for (int i = 0; i + 1 < m - 1; ++i) IminusA(i, i + 1) -= 1;
  const VecX B = b.tail(m - 1) - a.tail(m - 1) * b[0];
  return IminusA.partialPivLu().solve(B);
}

MatX filtfilt(const IirCoeffs& f, const MatX& x, Padding padding, int padlen) {
  const int N = static_cast<int>(x.rows());
  MatX out(x.rows(), x.cols());
  if (padding == Padding::Periodic) {
    for (int c = 0; c < x.cols(); ++c) {
      VecX ext(3 * N);
      ext << x.col(c), x.col(c), x.col(c);
      VecX y = lfilter(f, ext);
      y = reversed(lfilter(f, reversed(y)));
      out.col(c) = y.segment(N, N);
    }
    return out;
  }
  const int m = static_cast<int>(std::max(f.a.size(), f.b.size()));
  const int pl = padlen < 0 ? 3 * m : std::min(padlen, N - 1);
  const VecX zi = lfilterZi(f);
  for (int c = 0; c < x.cols(); ++c) {
    const VecX v = x.col(c);
    VecX ext(N + 2 * pl);
    for (int i = 0; i < pl; ++i) ext[i] = 2 * v[0] - v[pl - i];
    ext.segment(pl, N) = v;
    for (int i = 0; i < pl; ++i) ext[pl + N + i] = 2 * v[N - 1] - v[N - 2 - i];
    VecX y = lfilter(f, ext, zi * ext[0]);
    VecX yr = reversed(y);
    yr = lfilter(f, yr, zi * yr[0]);
    y = reversed(yr);
    out.col(c) = y.segment(pl, N);
  }
  return out;
}

void centralDifferences(const MatX& q, double dt, bool periodic, MatX& qd, MatX& qdd) {
  const int N = static_cast<int>(q.rows());
  if (N < 4) throwBadInput("too few samples to differentiate");
  qd.resize(q.rows(), q.cols());
  qdd.resize(q.rows(), q.cols());
  for (int k = 1; k + 1 < N; ++k) {
    qd.row(k) = (q.row(k + 1) - q.row(k - 1)) / (2 * dt);
    qdd.row(k) = (q.row(k + 1) - 2 * q.row(k) + q.row(k - 1)) / (dt * dt);
  }
  if (periodic) {
    qd.row(0) = (q.row(1) - q.row(N - 1)) / (2 * dt);
    qdd.row(0) = (q.row(1) - 2 * q.row(0) + q.row(N - 1)) / (dt * dt);
    qd.row(N - 1) = (q.row(0) - q.row(N - 2)) / (2 * dt);
    qdd.row(N - 1) = (q.row(0) - 2 * q.row(N - 1) + q.row(N - 2)) / (dt * dt);
  } else {  // one-sided, second order
    qd.row(0) = (-3 * q.row(0) + 4 * q.row(1) - q.row(2)) / (2 * dt);
    qdd.row(0) = (2 * q.row(0) - 5 * q.row(1) + 4 * q.row(2) - q.row(3)) / (dt * dt);
    qd.row(N - 1) = (3 * q.row(N - 1) - 4 * q.row(N - 2) + q.row(N - 3)) / (2 * dt);
    qdd.row(N - 1) = (2 * q.row(N - 1) - 5 * q.row(N - 2) + 4 * q.row(N - 3) - q.row(N - 4)) / (dt * dt);
  }
}

PeriodAverage averagePeriods(const MeasuredData& d, double period) {
  const int N = d.rows();
  if (N < 2) throwBadInput("period averaging: too few samples");
  const double dt = (d.t[N - 1] - d.t[0]) / (N - 1);
  const int L = static_cast<int>(std::llround(period / dt));
  if (L < 2 || std::abs(L * dt - period) > dt / 2)
    throwBadInput("period averaging: the period is not a whole number of samples");
  const int M = N / L;
  if (M < 2) throwBadInput("period averaging needs at least two whole periods (got " + std::to_string(M) + ")");
  PeriodAverage r;
  r.periods = M;
  r.samplesPerPeriod = L;
  auto average = [&](const MatX& c, VecX& sigma) {
    MatX mean = MatX::Zero(L, c.cols());
    for (int m = 0; m < M; ++m) mean += c.middleRows(m * L, L);
    mean /= M;
    sigma = VecX::Zero(c.cols());
    for (int m = 0; m < M; ++m) sigma += (c.middleRows(m * L, L) - mean).colwise().squaredNorm().transpose();
    sigma = (sigma / (double(L) * (M - 1))).cwiseSqrt();   // (5.1)
    return mean;
  };
  r.averaged.t = d.t.head(L);
  r.averaged.q = average(d.q, r.sigmaQ);
  r.averaged.tau = average(d.tau, r.sigmaTau);
  VecX unused;
  if (d.qd) r.averaged.qd = average(*d.qd, unused);
  if (d.qdd) r.averaged.qdd = average(*d.qdd, unused);
  r.averaged.meta = d.meta;
  r.averaged.source = d.source;
  return r;
}

SampleSet preprocess(const MeasuredData& data, const PreprocessOptions& o, PreprocessReport* report) {
  PreprocessReport rep;
  MeasuredData d = data;
  const int N0 = d.rows();
  if (N0 < 4) throwBadInput("too few samples");
  const double dt = (d.t[N0 - 1] - d.t[0]) / (N0 - 1), fs = 1.0 / dt;
  bool periodic = o.periodic;
  if (o.period) {
    const int L = static_cast<int>(std::llround(*o.period / dt));
    const bool whole = L >= 2 && std::abs(L * dt - *o.period) <= dt / 2 && N0 % L == 0;
    periodic = periodic || whole;
    const bool canAverage = whole && N0 / L >= 2;
    if (o.averagePeriods == 1 && !canAverage)
      throwBadInput("average_periods: the record does not hold at least two whole periods of " + std::to_string(*o.period) + " s");
    if (o.averagePeriods == 1 || (o.averagePeriods == -1 && canAverage)) {
      const PeriodAverage pa = averagePeriods(d, *o.period);
      d = pa.averaged;
      rep.averaged = true;
      rep.periods = pa.periods;
      rep.sigmaPeriodTau = pa.sigmaTau;
    }
  } else if (o.averagePeriods == 1) {
    throwBadInput("average_periods: true needs the excitation period (period_s)");
  }
  rep.periodic = periodic;
  SampleSet s;
  s.t = d.t;
  s.tau = d.tau;
  const int N = d.rows();
  int edge = 0;
  if (o.filter == PreprocessOptions::Filter::None) {
    s.q = d.q;
    if (d.qd && d.qdd) {
      s.qd = *d.qd;
      s.qdd = *d.qdd;
    } else if (d.qd) {
      s.qd = *d.qd;
      MatX unused;
      centralDifferences(s.qd, dt, periodic, s.qdd, unused);
    } else {
      centralDifferences(s.q, dt, periodic, s.qd, s.qdd);
    }
  } else {
    double fc = o.cutoffHz > 0 ? o.cutoffHz : (o.period && o.harmonics > 0 ? 10.0 * o.harmonics / *o.period : 10.0);
    fc = std::clamp(fc, 1.0, 0.25 * fs);
    rep.filter = "butterworth";
    rep.cutoffHz = fc;
    const IirCoeffs f = butterworthLowpass(o.order, fc, fs);
    const Padding pad = periodic ? Padding::Periodic : Padding::Odd;
    const int padlen = std::min(3 * static_cast<int>(std::ceil(fs / fc)), N - 1);
    s.q = filtfilt(f, d.q, pad, padlen);
    if (d.qd) {
      s.qd = filtfilt(f, *d.qd, pad, padlen);
      MatX unused;
      centralDifferences(s.qd, dt, periodic, s.qdd, unused);
    } else {
      centralDifferences(s.q, dt, periodic, s.qd, s.qdd);
    }
    edge = o.edgeSamples >= 0 ? o.edgeSamples : (periodic ? 0 : static_cast<int>(std::ceil(2 * fs / fc)));
  }
  if (2 * edge >= N) throwBadInput("too few samples: " + std::to_string(N) + " samples, " + std::to_string(edge) + " dropped at each end");
  if (edge > 0) {
    const int M = N - 2 * edge;
    SampleSet c;
    c.t = s.t.segment(edge, M);
    c.q = s.q.middleRows(edge, M);
    c.qd = s.qd.middleRows(edge, M);
    c.qdd = s.qdd.middleRows(edge, M);
    c.tau = s.tau.middleRows(edge, M);
    s = c;
  }
  rep.edgeSamplesDropped = edge;
  if (report) *report = rep;
  return s;
}

void parallelFilterAndDecimate(MatX& W, VecX& y, int n, const IirCoeffs& f, bool periodic, double fs, double fc) {
  const int N = static_cast<int>(y.size()) / n;
  const int r = std::max(1, static_cast<int>(std::floor(fs / (4 * fc))));
  const Padding pad = periodic ? Padding::Periodic : Padding::Odd;
  const int padlen = std::min(3 * static_cast<int>(std::ceil(fs / fc)), N - 1);
  const int Nd = (N + r - 1) / r;
  MatX Wd(n * Nd, W.cols());
  VecX yd(n * Nd);
  for (int j = 0; j < n; ++j) {
    MatX block(N, W.cols() + 1);
    for (int k = 0; k < N; ++k) {
      block.row(k).head(W.cols()) = W.row(n * k + j);
      block(k, W.cols()) = y[n * k + j];
    }
    const MatX fb = filtfilt(f, block, pad, padlen);
    for (int k = 0, kd = 0; k < N; k += r, ++kd) {
      Wd.row(n * kd + j) = fb.row(k).head(W.cols());
      yd[n * kd + j] = fb(k, W.cols());
    }
  }
  W = Wd;
  y = yd;
}

}  // namespace trajkit::identify
