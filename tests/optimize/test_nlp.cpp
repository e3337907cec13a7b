// solveNlp on Hock–Schittkowski problem 71 (known optimum), and the Ipopt integration rules of
// spec/70 §O6.4 / §O10 D: status mapping, ipopt.opt ignored, unavailable linear solver,
// exceptions from callbacks, max_iter, cancellation, wall budget, threads, warm start.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <thread>

#include "trajkit/core/error.hpp"
#include "trajkit/optimize/nlp.hpp"

namespace trajkit::optimize {
namespace {

// HS071: min x1 x4 (x1 + x2 + x3) + x3  s.t.  x1 x2 x3 x4 ≥ 25,  Σ x_i² = 40,  1 ≤ x ≤ 5.
// Optimum x* = (1, 4.74299963, 3.82114998, 1.37940829), f* = 17.0140173 (Ipopt's example).
class Hs071 : public SparseNlp {
 public:
  bool exact = true;
  bool throw_in_g = false;
  bool warm = false;
  NlpPoint warm_point;
  int g_calls = 0;

  int numVariables() const override { return 4; }
  int numConstraints() const override { return 2; }
  void bounds(double* xl, double* xu, double* gl, double* gu) const override {
    for (int i = 0; i < 4; ++i) xl[i] = 1, xu[i] = 5;
    gl[0] = 25, gu[0] = std::numeric_limits<double>::infinity();
    gl[1] = gu[1] = 40;
  }
  void startingPoint(double* x) const override {
    if (warm) {
      std::copy(warm_point.x.begin(), warm_point.x.end(), x);
      return;
    }
    x[0] = 1, x[1] = 5, x[2] = 5, x[3] = 1;
  }
  bool warmStartMultipliers(double* zl, double* zu, double* lam) const override {
    if (!warm) return false;
    std::copy(warm_point.z_L.begin(), warm_point.z_L.end(), zl);
    std::copy(warm_point.z_U.begin(), warm_point.z_U.end(), zu);
    std::copy(warm_point.lambda.begin(), warm_point.lambda.end(), lam);
    return true;
  }
  bool objective(const double* x, bool, double& f) override {
    f = x[0] * x[3] * (x[0] + x[1] + x[2]) + x[2];
    return true;
  }
  bool gradient(const double* x, bool, double* g) override {
    g[0] = x[0] * x[3] + x[3] * (x[0] + x[1] + x[2]);
    g[1] = x[0] * x[3];
    g[2] = x[0] * x[3] + 1;
    g[3] = x[0] * (x[0] + x[1] + x[2]);
    return true;
  }
  bool constraints(const double* x, bool, double* g) override {
    if (throw_in_g && ++g_calls > 3) throw std::runtime_error("model exploded");
    g[0] = x[0] * x[1] * x[2] * x[3];
    g[1] = x[0] * x[0] + x[1] * x[1] + x[2] * x[2] + x[3] * x[3];
    return true;
  }
  int jacobianNonzeros() const override { return 8; }
  void jacobianStructure(int* r, int* c) const override {
    for (int k = 0; k < 8; ++k) r[k] = k / 4, c[k] = k % 4;
  }
  bool jacobianValues(const double* x, bool, double* v) override {
    v[0] = x[1] * x[2] * x[3], v[1] = x[0] * x[2] * x[3], v[2] = x[0] * x[1] * x[3], v[3] = x[0] * x[1] * x[2];
    for (int i = 0; i < 4; ++i) v[4 + i] = 2 * x[i];
    return true;
  }
  bool hasExactHessian() const override { return exact; }
  int hessianNonzeros() const override { return 10; }
  void hessianStructure(int* r, int* c) const override {
    int k = 0;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j <= i; ++j) r[k] = i, c[k] = j, ++k;
  }
  bool hessianValues(const double* x, bool, double s, const double* l, bool, double* v) override {
    v[0] = s * 2 * x[3];                                         // (0,0)
    v[1] = s * x[3] + l[0] * x[2] * x[3];                        // (1,0)
    v[2] = 0;                                                    // (1,1)
    v[3] = s * x[3] + l[0] * x[1] * x[3];                        // (2,0)
    v[4] = l[0] * x[0] * x[3];                                   // (2,1)
    v[5] = 0;                                                    // (2,2)
    v[6] = s * (2 * x[0] + x[1] + x[2]) + l[0] * x[1] * x[2];    // (3,0)
    v[7] = s * x[0] + l[0] * x[0] * x[2];                        // (3,1)
    v[8] = s * x[0] + l[0] * x[0] * x[1];                        // (3,2)
    v[9] = 0;                                                    // (3,3)
    for (int i = 0; i < 4; ++i) v[i * (i + 1) / 2 + i] += l[1] * 2;
    return true;
  }
};

void expectHs071Optimum(const SolveSummary& s) {
  ASSERT_EQ(s.status, Status::Optimal) << s.message;
  ASSERT_EQ(s.solution.x.size(), 4u);
  EXPECT_NEAR(s.solution.x[0], 1.0, 1e-7);
  EXPECT_NEAR(s.solution.x[1], 4.74299963, 1e-7);
  EXPECT_NEAR(s.solution.x[2], 3.82114998, 1e-7);
  EXPECT_NEAR(s.solution.x[3], 1.37940829, 1e-7);
  EXPECT_NEAR(s.objective, 17.0140173, 1e-6);
  EXPECT_LT(s.constraint_violation, 1e-8);
}

TEST(SolveNlp, Hs071ExactHessian) {
  Hs071 nlp;
  SolverOptions o;
  o.hessian = Hessian::Exact;
  const SolveSummary s = solveNlp(nlp, o);
  expectHs071Optimum(s);
  EXPECT_EQ(s.return_code, 0);
  EXPECT_EQ(s.return_name, "Solve_Succeeded");
  EXPECT_EQ(s.solver_return, "SUCCESS");
  EXPECT_TRUE(s.statistics_available);
  EXPECT_GT(s.evals.h, 0);
  EXPECT_GT(s.iterations, 2);
  EXPECT_EQ(static_cast<int>(s.history.size()), s.iterations + 1);  // iterations 0..k
  EXPECT_EQ(s.solution.lambda.size(), 2u);
}

TEST(SolveNlp, Hs071LimitedMemory) {
  Hs071 nlp;
  SolverOptions o;
  o.hessian = Hessian::LimitedMemory;
  const SolveSummary s = solveNlp(nlp, o);
  expectHs071Optimum(s);
  EXPECT_EQ(s.evals.h, 0);
}

TEST(SolveNlp, DerivativeTestPasses) {
  Hs071 nlp;
  SolverOptions o;
  o.derivative_test = DerivativeTest::SecondOrder;
  expectHs071Optimum(solveNlp(nlp, o));
}

TEST(SolveNlp, WarmStartFromOwnMultipliersTakesFewIterations) {
  Hs071 cold;
  const SolveSummary first = solveNlp(cold, {});
  expectHs071Optimum(first);
  Hs071 nlp;
  nlp.warm = true;
  nlp.warm_point = first.solution;
  const SolveSummary again = solveNlp(nlp, {});
  expectHs071Optimum(again);
  EXPECT_LE(again.iterations, 3);
  EXPECT_LT(again.iterations, first.iterations);
}

TEST(SolveNlp, StrayIpoptOptFileIsIgnored) {  // T-I1
  const auto dir = std::filesystem::temp_directory_path() / "trajkit_ipopt_opt_test";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "ipopt.opt") << "max_iter 1\n";
  const auto old = std::filesystem::current_path();
  std::filesystem::current_path(dir);
  Hs071 nlp;
  const SolveSummary s = solveNlp(nlp, {});
  std::filesystem::current_path(old);
  std::filesystem::remove_all(dir);
  expectHs071Optimum(s);
}

TEST(SolveNlp, UnavailableLinearSolverIsInvalidOptionWithoutStatistics) {  // T-I2, §O6.4 item 2
  Hs071 nlp;
  SolverOptions o;
  o.linear_solver = "ma27";
  const SolveSummary s = solveNlp(nlp, o);
  EXPECT_EQ(s.status, Status::InvalidOption);
  EXPECT_EQ(s.return_code, -12);
  EXPECT_EQ(exitCode(s.status), 2);
  EXPECT_NE(s.message.find("ma27"), std::string::npos) << s.message;
}

TEST(SolveNlp, MaxIterations) {  // T-I3
  Hs071 nlp;
  SolverOptions o;
  o.max_iter = 2;
  const SolveSummary s = solveNlp(nlp, o);
  EXPECT_EQ(s.status, Status::MaxIterations);
  EXPECT_EQ(s.iterations, 2);
  EXPECT_EQ(exitCode(s.status), 1);
  EXPECT_NE(s.message.find("did not converge in 2 iterations"), std::string::npos) << s.message;
}

TEST(SolveNlp, ExceptionInCallbackIsRethrownAfterTheSolve) {  // T-I6
  Hs071 nlp;
  nlp.throw_in_g = true;
  EXPECT_THROW(
      {
        try {
          solveNlp(nlp, {});
        } catch (const std::runtime_error& e) {
          EXPECT_STREQ(e.what(), "model exploded");
          throw;
        }
      },
      std::runtime_error);
  Hs071 fine;  // Ipopt and the mutex are usable afterwards
  expectHs071Optimum(solveNlp(fine, {}));
}

struct StopAfter final : ProgressSink {
  int stop_at, seen = 0;
  explicit StopAfter(int k) : stop_at(k) {}
  bool iteration(const IterationRecord& r) override {
    seen = r.iter;
    return r.iter < stop_at;
  }
};

TEST(SolveNlp, ProgressSinkCancels) {  // T-I3 cancellation
  Hs071 nlp;
  StopAfter sink(2);
  const SolveSummary s = solveNlp(nlp, {}, &sink);
  EXPECT_EQ(s.status, Status::Cancelled);
  EXPECT_EQ(sink.seen, 2);
  EXPECT_FALSE(s.time_budget_hit);
  EXPECT_NE(s.message.find("cancelled by user after 2 iterations"), std::string::npos) << s.message;
}

TEST(SolveNlp, WallBudgetCancels) {
  Hs071 nlp;
  SolverOptions o;
  o.wall_time = 0;  // exceeded at the first callback
  const SolveSummary s = solveNlp(nlp, o);
  EXPECT_EQ(s.status, Status::Cancelled);
  EXPECT_TRUE(s.time_budget_hit);
  EXPECT_NE(s.message.find("time budget"), std::string::npos);
}

TEST(SolveNlp, OptionsOutsideTheWhitelistAreBadInput) {
  Hs071 nlp;
  SolverOptions o;
  o.extra["linear_solver"] = std::string("ma57");
  EXPECT_THROW(solveNlp(nlp, o), Error);
  o.extra.clear();
  o.extra["acceptable_iter"] = 5;
  o.extra["bound_push"] = 0.001;
  expectHs071Optimum(solveNlp(nlp, o));
  OptionType t{};
  EXPECT_TRUE(isWhitelistedOption("limited_memory_max_history", &t));
  EXPECT_EQ(t, OptionType::Integer);
  EXPECT_FALSE(isWhitelistedOption("option_file_name"));
}

TEST(SolveNlp, ExactHessianRequestedButMissingIsBadInput) {
  Hs071 nlp;
  nlp.exact = false;
  SolverOptions o;
  o.hessian = Hessian::Exact;
  EXPECT_THROW(solveNlp(nlp, o), Error);
  o.hessian = Hessian::Auto;  // falls back to L-BFGS
  const SolveSummary s = solveNlp(nlp, o);
  expectHs071Optimum(s);
  EXPECT_EQ(s.evals.h, 0);
}

TEST(SolveNlp, TwoThreadsSolveCorrectly) {  // T-I5
  SolveSummary a, b;
  std::thread ta([&] { Hs071 n; a = solveNlp(n, {}); });
  std::thread tb([&] { Hs071 n; b = solveNlp(n, {}); });
  ta.join();
  tb.join();
  expectHs071Optimum(a);
  expectHs071Optimum(b);
}

TEST(Status, MapsEveryIpoptReturnStatus) {  // T-I3, §O5.4 table
  struct Row { int code; Status status; const char* name; const char* ipopt; int exit; };
  const Row rows[] = {
      {0, Status::Optimal, "optimal", "Solve_Succeeded", 0},
      {1, Status::Acceptable, "acceptable", "Solved_To_Acceptable_Level", 0},
      {2, Status::Infeasible, "infeasible", "Infeasible_Problem_Detected", 1},
      {3, Status::Stalled, "stalled", "Search_Direction_Becomes_Too_Small", 1},
      {4, Status::Diverged, "diverged", "Diverging_Iterates", 1},
      {5, Status::Cancelled, "cancelled", "User_Requested_Stop", 1},
      {6, Status::Feasible, "feasible", "Feasible_Point_Found", 0},
      {-1, Status::MaxIterations, "max_iterations", "Maximum_Iterations_Exceeded", 1},
      {-2, Status::RestorationFailed, "restoration_failed", "Restoration_Failed", 1},
      {-3, Status::NumericalError, "numerical_error", "Error_In_Step_Computation", 1},
      {-4, Status::TimeLimit, "time_limit", "Maximum_CpuTime_Exceeded", 1},
      {-10, Status::OverConstrained, "over_constrained", "Not_Enough_Degrees_Of_Freedom", 2},
      {-11, Status::InternalError, "internal_error", "Invalid_Problem_Definition", 1},
      {-12, Status::InvalidOption, "invalid_option", "Invalid_Option", 2},
      {-13, Status::InvalidNumber, "invalid_number", "Invalid_Number_Detected", 1},
      {-100, Status::InternalError, "internal_error", "Unrecoverable_Exception", 1},
      {-101, Status::InternalError, "internal_error", "NonIpopt_Exception_Thrown", 1},
      {-102, Status::InternalError, "internal_error", "Insufficient_Memory", 1},
      {-199, Status::InternalError, "internal_error", "Internal_Error", 1},
  };
  for (const Row& r : rows) {
    SCOPED_TRACE(r.code);
    EXPECT_EQ(fromIpopt(r.code), r.status);
    EXPECT_EQ(name(r.status), r.name);
    EXPECT_EQ(ipoptReturnName(r.code), r.ipopt);
    EXPECT_EQ(exitCode(r.status), r.exit);
    EXPECT_FALSE(describe(r.status, {}).empty());
  }
  EXPECT_EQ(fromIpopt(42), Status::InternalError);
  Diagnosis d;
  d.detail = "torque bound joint 2 at t ≈ 0.31 s (node 40) by 1.2";
  EXPECT_EQ(describe(Status::Infeasible, d),
            "no trajectory satisfies the constraints: most violated at the returned point: torque bound "
            "joint 2 at t ≈ 0.31 s (node 40) by 1.2");
}

}  // namespace
}  // namespace trajkit::optimize
