// spec/90 §9 D: Butterworth design, zero-phase filtering, differentiation, period averaging.
#include <gtest/gtest.h>

#include <complex>

#include "fixtures.hpp"
#include "trajkit/core/error.hpp"
#include "trajkit/identify/preprocess.hpp"
#include "trajkit/identify/random.hpp"

namespace trajkit::identify {
namespace {

TEST(Preprocess, ButterworthGoldenCoefficients) {  // §5.2, §9 D.18
  const IirCoeffs f = butterworthLowpass(4, 5, 100);
  const double b[5] = {0.0004165992044066, 0.0016663968176264, 0.0024995952264396, 0.0016663968176264, 0.0004165992044066};
  const double a[5] = {1, -3.180638548874719, 3.8611943489942133, -2.1121553551109686, 0.43826514226197977};
  for (int i = 0; i < 5; ++i) {
    EXPECT_NEAR(f.b[i], b[i], 1e-14);
    EXPECT_NEAR(f.a[i], a[i], 1e-14);
  }
  const IirCoeffs g = butterworthLowpass(4, 10, 1000);
  const double b2[5] = {8.9848614639706458e-07, 3.5939445855882583e-06, 5.3909168783823870e-06, 3.5939445855882583e-06,
                        8.9848614639706458e-07};
  const double a2[5] = {1, -3.835825540647348, 5.520819136622228, -3.5335352194630145, 0.848555999266477};
  for (int i = 0; i < 5; ++i) {
    EXPECT_NEAR(g.b[i], b2[i], 1e-14 * 1e-0);
    EXPECT_NEAR(g.a[i], a2[i], 1e-14 * 10);
  }
  EXPECT_THROW(butterworthLowpass(4, 60, 100), Error);
}

TEST(Preprocess, PeriodicFiltfiltIsZeroPhase) {  // §9 D.19
  const IirCoeffs f = butterworthLowpass(4, 5, 100);
  const int N = 1000;
  MatX x(N, 1);
  for (int k = 0; k < N; ++k) x(k, 0) = std::sin(2 * M_PI * 0.5 * k / 100.0);
  // |H(e^{iω})|² at f = 0.5 Hz
  const std::complex<double> z = std::exp(std::complex<double>(0, 2 * M_PI * 0.5 / 100));
  std::complex<double> num = 0, den = 0;
  for (int i = 0; i < 5; ++i) {
    num += f.b[i] * std::pow(z, -i);
    den += f.a[i] * std::pow(z, -i);
  }
  const double H2 = std::norm(num / den);
  const MatX y = filtfilt(f, x, Padding::Periodic);
  EXPECT_LT((y - H2 * x).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(Preprocess, NoiseFreeExcitationAccelerations) {  // §9 D.20
  const FourierExcitation x = test::excitation2R();
  const SampleSet s = x.sample(100, 1);
  MeasuredData d;
  d.t = s.t;
  d.q = s.q;
  d.tau = MatX::Zero(s.rows(), 2);
  PreprocessOptions o;
  o.period = 10;
  o.harmonics = 5;
  PreprocessReport rep;
  const SampleSet p = preprocess(d, o, &rep);
  EXPECT_TRUE(rep.periodic);
  EXPECT_EQ(rep.cutoffHz, 5);
  const double amax = s.qdd.cwiseAbs().maxCoeff();
  EXPECT_LT((p.qdd - s.qdd).cwiseAbs().maxCoeff(), 5e-4 * amax);
  // Non-periodic: 0.8 of the record, odd padding, n_e = ⌈2 fs/fc⌉ = 40 dropped at each end.
  MeasuredData part;
  part.t = s.t.head(800);
  part.q = s.q.topRows(800);
  part.tau = MatX::Zero(800, 2);
  PreprocessOptions np;
  np.cutoffHz = 5;
  const SampleSet pn = preprocess(part, np, &rep);
  EXPECT_FALSE(rep.periodic);
  EXPECT_EQ(rep.edgeSamplesDropped, 40);
  ASSERT_EQ(pn.rows(), 720);
  EXPECT_LT((pn.qdd - s.qdd.middleRows(40, 720)).cwiseAbs().maxCoeff(), 0.01 * amax);
}

TEST(Preprocess, FourierDerivativesMatchDifferences) {  // §9 C.13
  const FourierExcitation x = test::excitation2R();
  const VecX xv = x.pack();
  EXPECT_EQ(FourierExcitation::unpack(xv, 2, 5, 10).pack(), xv);
  for (double t : {0.0, 1.3, 7.7}) {
    VecX q, qd, qdd, qa, qda, qdda, qb, qdb, qddb;
    x.eval(t, q, qd, qdd);
    const double h = 1e-5;
    x.eval(t + h, qa, qda, qdda);
    x.eval(t - h, qb, qdb, qddb);
    EXPECT_LT(((qa - qb) / (2 * h) - qd).norm(), 1e-7);
    EXPECT_LT(((qda - qdb) / (2 * h) - qdd).norm(), 1e-7);
    VecX z(6);
    z << q, qd, qdd;
    EXPECT_LT((x.basis(t) * xv - z).norm(), 1e-14);
  }
}

TEST(Preprocess, PeriodAveragingNoiseEstimate) {  // §9 D.21
  const FourierExcitation x = test::excitation2R();
  const Model m = makeModel(test::robotFile("planar2r_ident"));
  const NoiseSpec noise{VecX::Zero(2), VecX::Constant(2, 0.2)};
  MatX clean;
  const MeasuredData d = simulateMeasurements(m, standardFromRobot(m), x, 100, 5, noise, 9, {}, &clean);
  const PeriodAverage pa = averagePeriods(d, 10);
  EXPECT_EQ(pa.periods, 5);
  for (int j = 0; j < 2; ++j) EXPECT_NEAR(pa.sigmaTau[j], 0.2, 0.02);
  const double rms = std::sqrt((pa.averaged.tau - clean.topRows(1000)).squaredNorm() / 2000.0);
  EXPECT_NEAR(rms, 0.2 / std::sqrt(5.0), 0.15 * 0.2 / std::sqrt(5.0));
}

}  // namespace
}  // namespace trajkit::identify
