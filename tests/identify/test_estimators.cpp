// spec/90 §9 E: OLS, WLS and validation on the 2R reference case A (§7.5).
#include <gtest/gtest.h>

#include <Eigen/LU>

#include "fixtures.hpp"
#include "trajkit/core/error.hpp"
#include "trajkit/identify/estimators.hpp"

namespace trajkit::identify {
namespace {

struct Case2R {
  Model model;
  BaseParameterMap base;
  VecX pTrue, betaTrue;
  MatX Wb;
  VecX y, yClean;
};

NoiseSpec torqueNoise(double s1, double s2) {
  return {VecX::Zero(2), (VecX(2) << s1, s2).finished()};
}

Case2R make2R(std::uint64_t seed, const FourierExcitation& x = test::excitation2R(), NoiseSpec noise = torqueNoise(0.2, 0.05)) {
  Case2R c{makeModel(test::robotFile("planar2r_ident")), {}, {}, {}, {}, {}, {}};
  c.base = computeBaseParameters(c.model);
  c.pTrue = standardFromRobot(c.model);
  c.betaTrue = c.base.toBase(c.pTrue);
  MatX clean;
  const MeasuredData d = simulateMeasurements(c.model, c.pTrue, x, 100, 1, noise, seed, {}, &clean);
  c.Wb = c.base.reduce(observationMatrix(c.model, d.q, *d.qd, *d.qdd));
  SampleSet s;
  s.tau = d.tau;
  s.t = d.t;
  c.y = s.stackedTorque();
  s.tau = clean;
  c.yClean = s.stackedTorque();
  return c;
}

void expectRel(double got, double want, double rel, const std::string& what) {
  EXPECT_NEAR(got, want, rel * std::abs(want)) << what;
}

TEST(Estimators, TwoRGoldenOlsAndWls) {  // §7.5 results table, §9 E.23
  const Case2R c = make2R(42);
  ASSERT_EQ(c.base.size(), 11);
  const double beta[11] = {-2.7482, 2.5, 0.06, -0.6194, 0.6, -0.03, 0.03, 0.8, 0.4, 0.5, 0.3};
  for (int i = 0; i < 11; ++i) EXPECT_NEAR(c.betaTrue[i], beta[i], 1e-12);
  expectRel(c.yClean[0], 27.701750945244, 1e-11, "F1(t0)");
  expectRel(c.yClean[1], 3.830722513915, 1e-11, "F2(t0)");
  const double y0[4] = {27.784694895331, 3.863356575023, 27.525981906542, 3.898460108135};
  for (int i = 0; i < 4; ++i) expectRel(c.y[i], y0[i], 1e-11, "y" + std::to_string(i));
  const RegressorDiagnostics dg = diagnose(c.Wb);
  expectRel(dg.cond, 17.5533390283, 1e-9, "cond");
  expectRel(dg.sigmaMin, 17.5930928172, 1e-9, "sigma_min");
  expectRel(dg.sigmaMax, 308.817522776, 1e-9, "sigma_max");
  EXPECT_NEAR(dg.condNormalised, 2.6827, 1e-4);

  const LinearEstimate ols = estimateOLS(c.Wb, c.y, 2, c.base);
  expectRel(ols.sigmaPooled, 0.146185902865, 1e-9, "pooled sigma");
  const double olsB[11] = {-2.755300843, 2.498442214, 0.060169289, -0.618721838, 0.600455939, -0.029581224,
                           0.029587450, 0.804146213, 0.400515704, 0.487720738, 0.301396023};
  const double olsS[11] = {4.591e-3, 6.020e-4, 1.423e-3, 2.802e-3, 6.420e-4, 5.697e-4,
                           4.883e-3, 7.069e-3, 6.920e-3, 5.889e-3, 6.047e-3};
  const VecX sigma = jointSigmasGautier(c.Wb, c.y, 2);
  expectRel(sigma[0], 0.200675812002, 1e-9, "sigma1");
  expectRel(sigma[1], 0.0500197428939, 1e-9, "sigma2");
  const LinearEstimate wls = estimateWLS(c.Wb, c.y, 2, sigma, c.base);
  expectRel(wls.s2w, 0.999509244354, 1e-9, "s2w");
  const double wlsB[11] = {-2.754862834, 2.498546485, 0.059846434, -0.619065450, 0.600079446, -0.029781778,
                           0.030150875, 0.804153336, 0.400002217, 0.488565173, 0.301360753};
  const double wlsS[11] = {5.543e-3, 7.956e-4, 1.701e-3, 1.267e-3, 2.478e-4, 2.997e-4,
                           2.157e-3, 9.654e-3, 2.375e-3, 7.901e-3, 2.094e-3};
  for (int i = 0; i < 11; ++i) {
    // β̂ to the 10 digits tabulated (1e-7 relative for the smallest), sd to its 4 digits.
    EXPECT_NEAR(ols.beta[i], olsB[i], 1e-7 * std::abs(olsB[i]) + 1e-9) << c.base.names[i];
    EXPECT_NEAR(wls.beta[i], wlsB[i], 1e-7 * std::abs(wlsB[i]) + 1e-9) << c.base.names[i];
    EXPECT_NEAR(ols.sd[i], olsS[i], 6e-4 * olsS[i]) << c.base.names[i];
    EXPECT_NEAR(wls.sd[i], wlsS[i], 6e-4 * wlsS[i]) << c.base.names[i];
    EXPECT_LE(std::abs(wls.beta[i] - c.betaTrue[i]), 3 * wls.sd[i]) << c.base.names[i];
    EXPECT_LE(std::abs(ols.beta[i] - c.betaTrue[i]), 3 * ols.sd[i]) << c.base.names[i];
  }
  EXPECT_NEAR(wls.residualRms[0], 0.20007, 1e-5);
  EXPECT_NEAR(wls.residualRms[1], 0.04987, 1e-5);
}

TEST(Estimators, WlsEqualsOlsForEqualNoise) {  // §9 E.25
  const Case2R c = make2R(7, test::excitation2R(), torqueNoise(0.1, 0.1));
  const LinearEstimate ols = estimateOLS(c.Wb, c.y, 2, c.base);
  const LinearEstimate wls = estimateWLS(c.Wb, c.y, 2, VecX::Constant(2, 0.37), c.base);
  EXPECT_LT((ols.beta - wls.beta).norm(), 1e-10 * ols.beta.norm());
}

TEST(Estimators, InsufficientExcitationNamesTheParameters) {  // §9 E.26
  FourierExcitation x = test::excitation2R();
  x.a.row(1).setZero();
  x.b.row(1).setZero();  // joint 2 held at a constant angle
  const Case2R c = make2R(1, x);
  try {
    estimateOLS(c.Wb, c.y, 2, c.base);
    FAIL() << "expected insufficient excitation";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("insufficient excitation"), std::string::npos) << m;
    for (const char* p : {"fv2", "fc2", "Ia2"}) EXPECT_NE(m.find(p), std::string::npos) << m;
  }
}

TEST(Estimators, HeldOutValidation) {  // §7.5 item 6
  const Case2R c = make2R(42);
  const LinearEstimate wls = estimateWLS(c.Wb, c.y, 2, jointSigmasGautier(c.Wb, c.y, 2), c.base);
  const Case2R v = make2R(43, test::heldOut2R());
  const ValidationMetrics m = validate(v.Wb, v.y, wls.beta, &wls.cov, 2, &v.yClean);
  EXPECT_NEAR(m.rms[0], 0.207336, 2e-6);
  EXPECT_NEAR(m.rms[1], 0.050172, 2e-6);
  EXPECT_NEAR(m.rmsVsNoiseFree[0], 0.016368, 2e-6);
  EXPECT_NEAR(m.rmsVsNoiseFree[1], 0.003130, 2e-6);
  EXPECT_NEAR(m.rmsPredicted[0], 0.01439, 1e-5);
  EXPECT_NEAR(m.rmsPredicted[1], 0.00409, 1e-5);
  EXPECT_NEAR(m.relative[0], 0.0094097, 1e-7);
  EXPECT_NEAR(m.relative[1], 0.0131498, 1e-7);
  EXPECT_NEAR(m.totalRelative, 0.0095393, 1e-7);
  for (int j = 0; j < 2; ++j) {
    EXPECT_NEAR(m.rms[j], wls.sigmaJoint[j], 0.05 * wls.sigmaJoint[j]);
    EXPECT_LE(m.rmsVsNoiseFree[j], 2 * m.rmsPredicted[j]);
  }
}

TEST(Estimators, TwoRMonteCarloCoverage) {  // §7.5 item 3, §9 E.24 (200 runs, exact q)
  const int runs = 200;
  const Case2R ref = make2R(1000);
  const int Pb = ref.base.size();
  // sd from the true σ
  VecX w(ref.y.size());
  for (int k = 0; k < w.size(); ++k) w[k] = k % 2 == 0 ? 1 / 0.2 : 1 / 0.05;
  const MatX Ww = w.asDiagonal() * ref.Wb;
  const VecX sdTrue = MatX((Ww.transpose() * Ww).inverse()).diagonal().cwiseSqrt();
  MatX est(runs, Pb);
  VecX cover2 = VecX::Zero(Pb), cover2ols = VecX::Zero(Pb);
  int all3 = 0;
  for (int m = 0; m < runs; ++m) {
    SampleSet s;
    MeasuredData d = simulateMeasurements(ref.model, ref.pTrue, test::excitation2R(), 100, 1, torqueNoise(0.2, 0.05), 1000 + m);
    s.tau = d.tau;
    const VecX y = s.stackedTorque();
    const LinearEstimate e = estimateWLS(ref.Wb, y, 2, jointSigmasGautier(ref.Wb, y, 2), ref.base);
    const LinearEstimate o = estimateOLS(ref.Wb, y, 2, ref.base);
    est.row(m) = e.beta.transpose();
    bool in3 = true;
    for (int i = 0; i < Pb; ++i) {
      const double z = (e.beta[i] - ref.betaTrue[i]) / e.sd[i];
      cover2[i] += std::abs(z) <= 2;
      cover2ols[i] += std::abs(o.beta[i] - ref.betaTrue[i]) <= 2 * o.sd[i];
      in3 = in3 && std::abs(z) <= 3;
    }
    all3 += in3;
  }
  cover2 /= runs;
  cover2ols /= runs;
  const VecX mean = est.colwise().mean().transpose();
  bool olsOutside = false;
  for (int i = 0; i < Pb; ++i) {
    const double sdEmp = std::sqrt((est.col(i).array() - mean[i]).square().sum() / (runs - 1));
    EXPECT_NEAR(sdEmp / sdTrue[i], 1.0, 0.15) << ref.base.names[i];
    EXPECT_GE(cover2[i], 0.90) << ref.base.names[i];
    EXPECT_LE(cover2[i], 0.99) << ref.base.names[i];
    EXPECT_LE(std::abs(mean[i] - ref.betaTrue[i]), 3 * sdTrue[i] / std::sqrt(double(runs))) << ref.base.names[i];
    olsOutside = olsOutside || cover2ols[i] < 0.90 || cover2ols[i] > 0.99;
  }
  EXPECT_GE(all3 / double(runs), 0.93);
  EXPECT_TRUE(olsOutside) << "the OLS pooled-sigma coverage should be off for some parameter";
}

}  // namespace
}  // namespace trajkit::identify
