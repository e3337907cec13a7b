// Identification (spec/90) on the PUMA 560 of §7.6:
//   regressor     fullRegressor per sample (6 DOF, 78 columns)
//   wls           WLS (Gautier σ + weighted QR) on 10 s of 200 Hz data (12 000 x 52)
//   nls           consistent Ceres fit, compressed residuals (mode A) on the same data
//   nls_rows      the same with one residual per sample and joint (mode B), Huber loss
//   excitation    excitation design, one start of (up to) 300 iterations at K_g = 200 and 400
// and, after the timings, the Monte Carlo accuracy of §7.6 (40 runs per level, WLS) printed
// next to the figures the spec states.
// Run: bench_identify --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "trajkit/identify/excitation.hpp"
#include "trajkit/identify/nls.hpp"
#include "trajkit/identify/preprocess.hpp"
#include "trajkit/identify/random.hpp"
#include "trajkit/io/robot_file.hpp"

namespace {

using namespace trajkit;
using namespace trajkit::identify;

struct Puma {
  Model model;
  BaseParameterMap base;
  VecX pTrue;
  FourierExcitation ident, heldOut;
};

const Puma& puma() {
  static const Puma p = [] {
    // data/identification/ next to bench/ in the source tree
    const std::string here = __FILE__;
    const std::string robot = here.substr(0, here.rfind('/')) + "/../data/identification/puma560_ident.yaml";
    Puma r{makeModel(loadRobot(robot)), {}, {}, {}, {}};
    r.base = computeBaseParameters(r.model);
    r.pTrue = standardFromRobot(r.model);
    const double q0[6] = {-0.0904, 1.6126, -1.3399, 0.8022, -0.0973, -0.3847};
    const double a[30] = {-0.5948, 0.3708, 0.2243, -0.2077, 0.7645, -0.7565, -0.7602, -0.006, -0.0432, -0.1731,
                          -1.0387, -0.0762, 0.4261, -0.166,  0.3852, -0.5222, -0.2078, -0.2016, 0.0837,  0.2229,
                          -0.4291, -0.1158, 0.0661, 0.9215,  0.0752, 1.4557,  0.0556,  0.9767, 0.5173,  -0.6799};
    const double b[30] = {-0.1225, -0.4173, -0.4952, 0.1709,  0.2287,  0.1617,  0.3948,  0.6405,  0.3349,  -0.4765,
                          0.1551,  0.0419,  -0.5222, -0.0528, -0.5721, -0.9715, 1.1792,  -0.3088, -0.4845, 0.3146,
                          -0.7136, -0.9512, 0.5135,  0.0112,  0.4416,  -1.1331, -0.6394, 0.337,   -0.2171, -0.2488};
    r.ident.period = 10;
    r.ident.harmonics = 5;
    r.ident.q0 = Eigen::Map<const VecX>(q0, 6);
    r.ident.a = Eigen::Map<const Eigen::Matrix<double, 6, 5, Eigen::RowMajor>>(a);
    r.ident.b = Eigen::Map<const Eigen::Matrix<double, 6, 5, Eigen::RowMajor>>(b);
    r.heldOut = r.ident;
    r.heldOut.q0 = (VecX(6) << 0, 90, -90, 30, 0, 0).finished() * M_PI / 180;
    SplitMix64 rng(77);
    VecX x = r.heldOut.pack();
    for (int i = 6; i < 66; ++i) x[i] = 0.5 * rng.uniform() - 0.25;
    r.heldOut = FourierExcitation::unpack(x, 6, 5, 10);
    return r;
  }();
  return p;
}

struct Data {
  MatX Wb;
  VecX y;
};

Data data10s() {
  const Puma& p = puma();
  const NoiseSpec noise{VecX::Zero(6), VecX::Constant(6, 0.05)};
  const MeasuredData d = simulateMeasurements(p.model, p.pTrue, p.ident, 200, 1, noise, 42);
  SampleSet s;
  s.tau = d.tau;
  return {p.base.reduce(observationMatrix(p.model, d.q, *d.qd, *d.qdd)), s.stackedTorque()};
}

void BM_Regressor(benchmark::State& state) {
  const Puma& p = puma();
  SplitMix64 rng(1);
  VecX q(6), qd(6), qdd(6);
  for (int i = 0; i < 6; ++i) q[i] = rng.uniform(-2, 2), qd[i] = rng.uniform(-2, 2), qdd[i] = rng.uniform(-5, 5);
  for (auto _ : state) benchmark::DoNotOptimize(fullRegressor<double>(p.model, q, qd, qdd));
}
BENCHMARK(BM_Regressor)->Unit(benchmark::kMicrosecond);

void BM_Wls10s200Hz(benchmark::State& state) {
  const Puma& p = puma();
  const Data d = data10s();
  for (auto _ : state) {
    const VecX s = jointSigmasGautier(d.Wb, d.y, 6);
    benchmark::DoNotOptimize(estimateWLS(d.Wb, d.y, 6, s, p.base));
  }
}
BENCHMARK(BM_Wls10s200Hz)->Unit(benchmark::kMillisecond);

void BM_Nls10s200Hz(benchmark::State& state) {
  const Puma& p = puma();
  const Data d = data10s();
  const LinearEstimate wls = estimateWLS(d.Wb, d.y, 6, jointSigmasGautier(d.Wb, d.y, 6), p.base);
  NlsOptions o;
  o.residuals = state.range(0) ? NlsOptions::Residuals::Rows : NlsOptions::Residuals::Compressed;
  if (state.range(0)) o.loss = Loss::Huber;
  o.numThreads = static_cast<int>(state.range(1));
  for (auto _ : state) {
    const NlsResult r = estimateConsistentNLS(p.model, p.base, d.Wb, d.y, wls, o);
    state.counters["iterations"] = r.iterations;
    state.counters["converged"] = r.status == "ok";
    state.counters["newton"] = r.convexIterations;
    state.counters["cost"] = r.finalCost;
  }
}
// Args: mode (0 = A, 1 = B with Huber), Ceres threads
BENCHMARK(BM_Nls10s200Hz)->Args({0, 1})->Args({1, 1})->Args({1, 2})->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_ExcitationOneStart(benchmark::State& state) {
  const Puma& p = puma();
  ExcitationOptions o;
  o.limits = limitsFromRobot(p.model.robot);
  o.starts = 1;
  o.maxIterations = 300;  // spec/90 §10: one start of 300 iterations ≤ 60 s
  // K_g = 200 and spec/90's default 400 constraint samples; with MUMPS' automatic ordering
  // (METIS above ~10 000 KKT rows) K_g = 400 cost ~8x more per iteration than with AMD.
  o.constraintSamples = static_cast<int>(state.range(0));
  for (auto _ : state) {
    const ExcitationResult r = optimizeExcitation(p.model, p.base, o);
    state.counters["cond"] = r.cond;
    state.counters["cond0"] = r.initialCond;
    state.counters["iterations"] = r.starts[0].iterations;
  }
}
BENCHMARK(BM_ExcitationOneStart)->Arg(200)->Arg(400)->Unit(benchmark::kSecond)->Iterations(1);

/// §7.6 Monte Carlo: 40 runs per level, WLS, Butterworth 5 Hz periodic.
void monteCarloReport() {
  const Puma& p = puma();
  const VecX beta = p.base.toBase(p.pTrue);
  const double maxBeta = beta.cwiseAbs().maxCoeff();
  const SampleSet hv = p.heldOut.sample(200, 1);
  const MatX Wv = p.base.reduce(observationMatrix(p.model, hv.q, hv.qd, hv.qdd));
  const VecX yv = Wv * beta;
  std::printf("\nMonte Carlo (spec/90 §7.6), 40 runs per level, WLS:\n");
  std::printf("%-20s %-22s %-10s %-10s %-14s %-8s %-22s\n", "level", "eps_beta mean/max", "median", "p90", "cov2/cov3",
              "|zbar|", "held-out eps mean/max");
  for (const char* level : {"lowPosition", "standard", "highTorque", "highPosition", "highPositionTorque"}) {
    const NoiseSpec noise = NoiseSpec::level(level, 6);
    std::vector<double> eps, rel, val;
    double c2 = 0, c3 = 0, cnt = 0;
    MatX z(40, p.base.size());
    for (int m = 0; m < 40; ++m) {
      const MeasuredData d = simulateMeasurements(p.model, p.pTrue, p.ident, 200, 1, noise, 5000 + m);
      PreprocessOptions po;
      po.period = 10;
      po.harmonics = 5;
      po.cutoffHz = 5;
      const SampleSet s = preprocess(d, po);
      const MatX Wb = p.base.reduce(observationMatrix(p.model, s.q, s.qd, s.qdd));
      const VecX y = s.stackedTorque();
      const LinearEstimate e = estimateWLS(Wb, y, 6, jointSigmasGautier(Wb, y, 6), p.base);
      eps.push_back((e.beta - beta).norm() / beta.norm());
      for (int i = 0; i < p.base.size(); ++i) {
        z(m, i) = (e.beta[i] - beta[i]) / e.sd[i];
        c2 += std::abs(z(m, i)) <= 2;
        c3 += std::abs(z(m, i)) <= 3;
        cnt += 1;
        if (std::abs(beta[i]) >= 1e-4 * maxBeta) rel.push_back(std::abs(e.beta[i] - beta[i]) / std::abs(beta[i]));
      }
      val.push_back((yv - Wv * e.beta).norm() / yv.norm());
    }
    auto q = [](std::vector<double> v, double f) {
      std::sort(v.begin(), v.end());
      const double pos = f * (v.size() - 1);
      const std::size_t i = static_cast<std::size_t>(pos);
      return i + 1 < v.size() ? v[i] + (pos - i) * (v[i + 1] - v[i]) : v[i];
    };
    double me = 0, mv = 0;
    for (double e : eps) me += e / eps.size();
    for (double v : val) mv += v / val.size();
    std::printf("%-20s %.3g / %-12.3g %-10.3g %-10.3g %.3f / %-6.3f %-8.2f %.3g / %.3g\n", level, me,
                *std::max_element(eps.begin(), eps.end()), q(rel, 0.5), q(rel, 0.9), c2 / cnt, c3 / cnt,
                z.colwise().mean().cwiseAbs().mean(), mv, *std::max_element(val.begin(), val.end()));
  }
  std::printf("spec/90 §7.6 (✔): standard 2.28e-4/3.26e-4, median 1.13e-3, p90 1.63e-2, 0.952/1.000, 0.13, 1.80e-4/2.93e-4;\n"
              "                  highPosition 2.11e-3/8.04e-3, 2.80e-3, 4.22e-2, 0.945/0.996, 0.32, 1.25e-3/4.54e-3\n");
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  monteCarloReport();
  return 0;
}
