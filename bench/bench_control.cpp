// Control design timings (design2): LQR by CARE (ordered Schur of the Hamiltonian) and by DARE
// (structure-preserving doubling, and the symplectic Schur method), and pole placement
// (design1's placePoles, robust KNV) on random systems with n = 6, 12, 24 states, r = n/3 inputs.
// main() first prints the relative Riccati residuals of the hard cases of tests/control.
// Run: bench_control --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "trajkit/control/lqr.hpp"
#include "trajkit/control/pole_placement.hpp"
#include "trajkit/control/riccati.hpp"

namespace {

using namespace trajkit::control;

struct Sys {
  Mat A, B;
};

Sys randomSystem(int n, bool discrete) {
  std::mt19937 g(1000u + unsigned(n));
  std::normal_distribution<double> d;
  const int r = std::max(1, n / 3);
  Sys s{Mat(n, n), Mat(n, r)};
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) s.A(i, j) = d(g) / std::sqrt(double(n));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < r; ++j) s.B(i, j) = d(g);
  if (discrete) s.A *= 1.2;  // some modes outside the unit circle
  return s;
}

void BM_LqrCare(benchmark::State& st) {
  const int n = int(st.range(0));
  const Sys s = randomSystem(n, false);
  const Mat Q = Mat::Identity(n, n), R = Mat::Identity(s.B.cols(), s.B.cols());
  double res = 0;
  for (auto _ : st) {
    auto r = lqr(s.A, s.B, Q, R);
    res = r.summary.relativeResidual;
    benchmark::DoNotOptimize(r.K.data());
  }
  st.counters["rel_residual"] = res;
}

void dlqrWith(benchmark::State& st, RiccatiMethod m) {
  const int n = int(st.range(0));
  const Sys s = randomSystem(n, true);
  const Mat Q = Mat::Identity(n, n), R = Mat::Identity(s.B.cols(), s.B.cols());
  RiccatiOptions o;
  o.method = m;
  double res = 0;
  for (auto _ : st) {
    auto r = dlqr(s.A, s.B, Q, R, Mat(), o);
    res = r.summary.relativeResidual;
    benchmark::DoNotOptimize(r.K.data());
  }
  st.counters["rel_residual"] = res;
}
void BM_LqrDareDoubling(benchmark::State& st) { dlqrWith(st, RiccatiMethod::Doubling); }
void BM_LqrDareSchur(benchmark::State& st) { dlqrWith(st, RiccatiMethod::Schur); }

void BM_PlacePolesRobust(benchmark::State& st) {
  const int n = int(st.range(0));
  const Sys s = randomSystem(n, false);
  CVec poles(n);
  for (int i = 0; i < n; ++i) poles(i) = -1.0 - 0.25 * i;
  double err = 0;
  for (auto _ : st) {
    auto r = placePoles(s.A, s.B, poles);
    err = r.poleError;
    benchmark::DoNotOptimize(r.K.data());
  }
  st.counters["pole_error"] = err;
}

BENCHMARK(BM_LqrCare)->Arg(6)->Arg(12)->Arg(24)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_LqrDareDoubling)->Arg(6)->Arg(12)->Arg(24)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_LqrDareSchur)->Arg(6)->Arg(12)->Arg(24)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PlacePolesRobust)->Arg(6)->Arg(12)->Arg(24)->Unit(benchmark::kMicrosecond);

Mat M2(double a, double b, double c, double d) {
  Mat m(2, 2);
  m << a, b, c, d;
  return m;
}

void printHardCases() {
  std::printf("hard cases: relative Riccati residual ‖Res‖_F/(1+‖Q‖_F+‖P‖_F)\n");
  const Mat I2 = Mat::Identity(2, 2), one = Mat::Identity(1, 1);
  Mat e2(2, 1);
  e2 << 0, 1;
  auto c = care(M2(0, 1, 100, 0), e2, I2, one);
  std::printf("  CARE A=[0 1;100 0]                 %.3e\n", c.summary.relativeResidual);
  struct D { const char* name; Mat A, B, Q, R; };
  Mat b1(2, 1), b2(2, 1);
  b1 << 0, 1e-3;
  b2 << 1e-6, 1;
  const D cases[] = {
      {"DARE near unit circle (1±1e-6)", M2(1 + 1e-6, 1, 0, 1 - 1e-6), b1, I2, one},
      {"DARE nearly uncontrollable", M2(1.5, 0, 0, 0.5), b2, I2, one},
      {"DARE cheap control R=1e-8", M2(0.9, 1, 0, 1.1), e2, M2(1e8, 0, 0, 1e-8), 1e-8 * one},
      {"DARE Jordan coupling 1e4", M2(1, 1e4, 0, 1), e2, M2(1, 0, 0, 0), one},
  };
  for (const auto& d : cases) {
    for (RiccatiMethod m : {RiccatiMethod::Doubling, RiccatiMethod::Schur}) {
      RiccatiOptions o;
      o.method = m;
      try {
        auto s = dare(d.A, d.B, d.Q, d.R, Mat(), o);
        std::printf("  %-34s %-9s %.3e  (‖P‖=%.3e, %d steps)\n", d.name, toString(m),
                    s.summary.relativeResidual, s.P.norm(), s.summary.iterations);
      } catch (const std::exception& e) {
        std::printf("  %-34s %-9s failed: %s\n", d.name, toString(m), e.what());
      }
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  printHardCases();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
