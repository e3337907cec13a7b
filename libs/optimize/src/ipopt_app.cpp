// The only place trajkit talks to Ipopt (spec/70 §O6): a TNLP adapter over SparseNlp and
// solveNlp, which applies the options of §O6.3 and handles the pitfalls of §O6.4:
//   1. option_file_name "" — a stray ipopt.opt in the working directory must not change results;
//   2. sb yes, print_level 0 — stdout may carry --json;
//   3. a process-wide mutex — MUMPS is not thread-safe and 3.11 does not serialise it;
//   4. exceptions never cross Ipopt — stored, the solve stopped, rethrown afterwards;
//   5. Statistics() may be NULL when Ipopt aborts before iterating (Invalid_Option, ≤ −10).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <mutex>

#include "IpIpoptApplication.hpp"
#include "IpSolveStatistics.hpp"
#include "IpTNLP.hpp"
#include "trajkit/core/error.hpp"
#include "trajkit/optimize/nlp.hpp"

namespace trajkit::optimize {

namespace {

using Ipopt::Index;
using Ipopt::Number;
using Clock = std::chrono::steady_clock;

constexpr double kIpoptInf = 1e19;  // nlp_lower/upper_bound_inf defaults [IPOPT]

double toIpopt(double v) {
  if (v >= kIpoptInf || std::isinf(v)) return v > 0 ? kIpoptInf : -kIpoptInf;
  if (v <= -kIpoptInf) return -kIpoptInf;
  return v;
}

const char* solverReturnName(Ipopt::SolverReturn r) {
  switch (r) {
    case Ipopt::SUCCESS: return "SUCCESS";
    case Ipopt::MAXITER_EXCEEDED: return "MAXITER_EXCEEDED";
    case Ipopt::CPUTIME_EXCEEDED: return "CPUTIME_EXCEEDED";
    case Ipopt::STOP_AT_TINY_STEP: return "STOP_AT_TINY_STEP";
    case Ipopt::STOP_AT_ACCEPTABLE_POINT: return "STOP_AT_ACCEPTABLE_POINT";
    case Ipopt::LOCAL_INFEASIBILITY: return "LOCAL_INFEASIBILITY";
    case Ipopt::USER_REQUESTED_STOP: return "USER_REQUESTED_STOP";
    case Ipopt::FEASIBLE_POINT_FOUND: return "FEASIBLE_POINT_FOUND";
    case Ipopt::DIVERGING_ITERATES: return "DIVERGING_ITERATES";
    case Ipopt::RESTORATION_FAILURE: return "RESTORATION_FAILURE";
    case Ipopt::ERROR_IN_STEP_COMPUTATION: return "ERROR_IN_STEP_COMPUTATION";
    case Ipopt::INVALID_NUMBER_DETECTED: return "INVALID_NUMBER_DETECTED";
    case Ipopt::TOO_FEW_DEGREES_OF_FREEDOM: return "TOO_FEW_DEGREES_OF_FREEDOM";
    case Ipopt::INVALID_OPTION: return "INVALID_OPTION";
    case Ipopt::OUT_OF_MEMORY: return "OUT_OF_MEMORY";
    case Ipopt::INTERNAL_ERROR: return "INTERNAL_ERROR";
    case Ipopt::UNASSIGNED: return "UNASSIGNED";
  }
  return "UNASSIGNED";
}

std::mutex& ipoptMutex() {
  static std::mutex m;
  return m;
}

/// TNLP over a SparseNlp. Reference-counted by Ipopt: created with new, held in a SmartPtr.
class NlpAdapter final : public Ipopt::TNLP {
 public:
  NlpAdapter(SparseNlp& nlp, const SolverOptions& options, bool exact_hessian, ProgressSink* progress)
      : nlp_(nlp), options_(options), exact_(exact_hessian), progress_(progress), start_(Clock::now()) {}

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    return guard([&] {
      n = nlp_.numVariables();
      m = nlp_.numConstraints();
      nnz_jac_g = nlp_.jacobianNonzeros();
      nnz_h_lag = exact_ ? nlp_.hessianNonzeros() : 0;
      index_style = C_STYLE;
      return true;
    });
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l, Number* g_u) override {
    return guard([&] {
      nlp_.bounds(x_l, x_u, g_l, g_u);
      for (Index i = 0; i < n; ++i) x_l[i] = toIpopt(x_l[i]), x_u[i] = toIpopt(x_u[i]);
      for (Index i = 0; i < m; ++i) g_l[i] = toIpopt(g_l[i]), g_u[i] = toIpopt(g_u[i]);
      return true;
    });
  }

  // May be called more than once, first without duals [Ipopt #594]: answer every call.
  bool get_starting_point(Index, bool init_x, Number* x, bool init_z, Number* z_L, Number* z_U, Index,
                          bool init_lambda, Number* lambda) override {
    return guard([&] {
      if (init_x) nlp_.startingPoint(x);
      if (init_z || init_lambda) {
        std::vector<double> zl(static_cast<std::size_t>(nlp_.numVariables())),
            zu(zl.size()), lam(static_cast<std::size_t>(nlp_.numConstraints()));
        if (!nlp_.warmStartMultipliers(zl.data(), zu.data(), lam.data())) return false;
        if (init_z) std::copy(zl.begin(), zl.end(), z_L), std::copy(zu.begin(), zu.end(), z_U);
        if (init_lambda) std::copy(lam.begin(), lam.end(), lambda);
      }
      return true;
    });
  }

  bool get_scaling_parameters(Number& obj_scaling, bool& use_x_scaling, Index, Number* x_scaling,
                              bool& use_g_scaling, Index, Number* g_scaling) override {
    return guard([&] {
      use_x_scaling = use_g_scaling = nlp_.scaling(obj_scaling, x_scaling, g_scaling);
      if (!use_x_scaling) obj_scaling = 1;
      return true;
    });
  }

  bool eval_f(Index, const Number* x, bool new_x, Number& obj_value) override {
    ++counts_.f;
    return timed([&] { return nlp_.objective(x, new_x, obj_value); });
  }
  bool eval_grad_f(Index, const Number* x, bool new_x, Number* grad_f) override {
    ++counts_.grad_f;
    return timed([&] { return nlp_.gradient(x, new_x, grad_f); });
  }
  bool eval_g(Index, const Number* x, bool new_x, Index, Number* g) override {
    ++counts_.g;
    return timed([&] { return nlp_.constraints(x, new_x, g); });
  }
  bool eval_jac_g(Index, const Number* x, bool new_x, Index, Index, Index* iRow, Index* jCol,
                  Number* values) override {
    if (!values) return guard([&] { nlp_.jacobianStructure(iRow, jCol); return true; });
    ++counts_.jac_g;
    const auto t0 = Clock::now();
    const bool ok = timed([&] { return nlp_.jacobianValues(x, new_x, values); });
    jac_time_ += seconds(Clock::now() - t0);
    return ok;
  }
  bool eval_h(Index, const Number* x, bool new_x, Number obj_factor, Index, const Number* lambda,
              bool new_lambda, Index, Index* iRow, Index* jCol, Number* values) override {
    if (!exact_) return false;
    if (!values) return guard([&] { nlp_.hessianStructure(iRow, jCol); return true; });
    ++counts_.h;
    return timed([&] { return nlp_.hessianValues(x, new_x, obj_factor, lambda, new_lambda, values); });
  }

  Index get_number_of_nonlinear_variables() override {
    if (!nonlinear_) nonlinear_ = nlp_.nonlinearVariables();
    return *nonlinear_ ? static_cast<Index>((*nonlinear_)->size()) : -1;
  }
  bool get_list_of_nonlinear_variables(Index num, Index* pos) override {
    if (!nonlinear_ || !*nonlinear_) return false;
    for (Index i = 0; i < num; ++i) pos[i] = (**nonlinear_)[static_cast<std::size_t>(i)];
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn status, Index n, const Number* x, const Number* z_L,
                         const Number* z_U, Index m, const Number* g, const Number* lambda,
                         Number obj_value, const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    solver_return_ = solverReturnName(status);
    point_.x.assign(x, x + n);
    point_.z_L.assign(z_L, z_L + n);
    point_.z_U.assign(z_U, z_U + n);
    point_.g.assign(g, g + m);
    point_.lambda.assign(lambda, lambda + m);
    point_.objective = obj_value;
    guard([&] { nlp_.finalize(point_); return true; });
  }

  bool intermediate_callback(Ipopt::AlgorithmMode mode, Index iter, Number obj_value, Number inf_pr,
                             Number inf_du, Number mu, Number, Number, Number alpha_du, Number alpha_pr,
                             Index, const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    if (error_) return false;  // an exception is pending: stop (→ User_Requested_Stop)
    IterationRecord r{static_cast<int>(iter), obj_value, inf_pr, inf_du, mu, alpha_pr, alpha_du,
                      mode == Ipopt::RestorationPhaseMode};
    history_.push_back(r);
    if (progress_) {
      bool go = true;
      if (!guard([&] { go = progress_->iteration(r); return true; })) return false;
      if (!go) return false;
    }
    if (std::isfinite(options_.wall_time) && seconds(Clock::now() - start_) > options_.wall_time) {
      time_budget_hit_ = true;
      return false;
    }
    return true;
  }

  std::exception_ptr error_;
  EvalCounts counts_;
  double eval_time_ = 0, jac_time_ = 0;
  bool time_budget_hit_ = false;
  std::string solver_return_;
  NlpPoint point_;
  std::vector<IterationRecord> history_;

 private:
  static double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

  template <class F>
  bool guard(F&& f) {
    if (error_) return false;
    try {
      return f();
    } catch (...) {
      error_ = std::current_exception();
      return false;
    }
  }
  template <class F>
  bool timed(F&& f) {
    const auto t0 = Clock::now();
    const bool ok = guard(std::forward<F>(f));
    eval_time_ += seconds(Clock::now() - t0);
    return ok;
  }

  SparseNlp& nlp_;
  const SolverOptions& options_;
  bool exact_;
  ProgressSink* progress_;
  Clock::time_point start_;
  std::optional<std::optional<std::vector<int>>> nonlinear_;
};

void setOption(Ipopt::OptionsList& o, const std::string& name, const OptionValue& v) {
  bool ok = true;
  if (const int* i = std::get_if<int>(&v)) ok = o.SetIntegerValue(name, *i);
  else if (const double* d = std::get_if<double>(&v)) ok = o.SetNumericValue(name, *d);
  else ok = o.SetStringValue(name, std::get<std::string>(v));
  if (!ok) throwBadInput("solver option " + name + ": value not accepted by Ipopt");
}

void applyOptions(Ipopt::IpoptApplication& app, const SolverOptions& s, bool exact, bool warm,
                  bool linear) {
  Ipopt::OptionsList& o = *app.Options();
  o.SetStringValue("option_file_name", "");  // §O6.4: ignore a stray ipopt.opt
  o.SetStringValue("sb", "yes");
  o.SetIntegerValue("print_level", 0);
  if (!s.log_file.empty()) {
    o.SetStringValue("output_file", s.log_file);
    o.SetIntegerValue("file_print_level", s.file_print_level);
  }
  o.SetNumericValue("tol", s.tol);
  o.SetNumericValue("constr_viol_tol", s.constr_viol_tol);
  o.SetIntegerValue("max_iter", s.max_iter);
  o.SetNumericValue("max_cpu_time", s.max_cpu_time);
  o.SetStringValue("hessian_approximation", exact ? "exact" : "limited-memory");
  if (!exact) o.SetIntegerValue("limited_memory_max_history", s.limited_memory_max_history);
  o.SetStringValue("mu_strategy", s.mu_strategy == MuStrategy::Adaptive ? "adaptive" : "monotone");
  o.SetStringValue("linear_solver", s.linear_solver);
  if (s.mumps_pivot_order >= 0) o.SetIntegerValue("mumps_pivot_order", s.mumps_pivot_order);
  o.SetStringValue("nlp_scaling_method", s.scaling == Scaling::User ? "user-scaling" : "gradient-based");
  if (s.bound_relax_factor >= 0) o.SetNumericValue("bound_relax_factor", s.bound_relax_factor);
  if (linear) {
    o.SetStringValue("jac_c_constant", "yes");
    o.SetStringValue("jac_d_constant", "yes");
  }
  switch (s.derivative_test) {
    case DerivativeTest::None: break;
    case DerivativeTest::FirstOrder: o.SetStringValue("derivative_test", "first-order"); break;
    case DerivativeTest::SecondOrder: o.SetStringValue("derivative_test", "second-order"); break;
  }
  if (s.derivative_test != DerivativeTest::None)
    o.SetNumericValue("derivative_test_tol", s.derivative_test_tol);
  if (s.check_derivatives_for_naninf) o.SetStringValue("check_derivatives_for_naninf", "yes");
  if (warm) {  // §O5.2
    o.SetStringValue("warm_start_init_point", "yes");
    o.SetNumericValue("warm_start_bound_push", s.warm_start.bound_push);
    o.SetNumericValue("warm_start_bound_frac", s.warm_start.bound_frac);
    o.SetNumericValue("warm_start_slack_bound_push", s.warm_start.slack_bound_push);
    o.SetNumericValue("warm_start_slack_bound_frac", s.warm_start.slack_bound_frac);
    o.SetNumericValue("warm_start_mult_bound_push", s.warm_start.mult_bound_push);
    if (s.warm_start.mu_init > 0) o.SetNumericValue("mu_init", s.warm_start.mu_init);
  }
  for (const auto& [name, value] : s.extra) setOption(o, name, value);
}

}  // namespace

bool StderrProgress::iteration(const IterationRecord& r) {
  if (r.iter % every_ == 0)
    std::fprintf(stderr, "  ipopt iter %4d  objective %.6e  violation %.2e%s\n", r.iter, r.obj, r.inf_pr,
                 r.restoration ? "  (restoration)" : "");
  return true;
}

const char* ipoptVersion() { return IPOPT_VERSION; }

SolveSummary solveNlp(SparseNlp& nlp, const SolverOptions& options, ProgressSink* progress) {
  for (const auto& [name, value] : options.extra)
    if (!isWhitelistedOption(name))
      throwBadInput("solver.options." + name + ": not an option trajkit passes to Ipopt; allowed: tol, "
                    "constr_viol_tol, max_iter, max_cpu_time, acceptable_*, hessian_approximation, "
                    "mu_strategy, mu_init, mu_oracle, nlp_scaling_method, nlp_scaling_max_gradient, "
                    "bound_relax_factor, bound_push, bound_frac, limited_memory_*, warm_start_*, "
                    "derivative_test, derivative_test_tol, print_frequency_iter, honor_original_bounds, "
                    "fixed_variable_treatment, jac_c_constant, jac_d_constant, mumps_permuting_scaling, mumps_scaling, "
                    "mumps_pivtol");
  if (options.hessian == Hessian::Exact && !nlp.hasExactHessian())
    throwBadInput("solver.hessian: exact second derivatives are not available for this problem; "
                  "expected limited_memory or auto");
  const bool exact = options.hessian != Hessian::LimitedMemory && nlp.hasExactHessian();

  bool warm = false;
  {
    std::vector<double> zl(static_cast<std::size_t>(nlp.numVariables())), zu(zl.size()),
        lam(static_cast<std::size_t>(nlp.numConstraints()));
    warm = nlp.warmStartMultipliers(zl.data(), zu.data(), lam.data());
  }

  std::lock_guard<std::mutex> lock(ipoptMutex());
  const auto t0 = Clock::now();
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->RethrowNonIpoptException(false);
  applyOptions(*app, options, exact, warm, nlp.constraintsLinear());

  SolveSummary s;
  auto* adapter = new NlpAdapter(nlp, options, exact, progress);
  Ipopt::SmartPtr<Ipopt::TNLP> tnlp = adapter;
  Ipopt::ApplicationReturnStatus rc = app->Initialize("");
  if (rc == Ipopt::Solve_Succeeded) rc = app->OptimizeTNLP(tnlp);
  s.wall_time = std::chrono::duration<double>(Clock::now() - t0).count();

  if (adapter->error_) std::rethrow_exception(adapter->error_);

  s.return_code = static_cast<int>(rc);
  s.return_name = std::string(ipoptReturnName(s.return_code));
  s.status = fromIpopt(s.return_code);
  s.solver_return = adapter->solver_return_;
  s.evals = adapter->counts_;
  s.eval_time = adapter->eval_time_;
  s.jac_time = adapter->jac_time_;
  s.time_budget_hit = adapter->time_budget_hit_;
  s.history = std::move(adapter->history_);
  s.solution = std::move(adapter->point_);
  s.objective = s.solution.objective;
  // §O6.4 item 2: no statistics when Ipopt aborted before the algorithm ran.
  if (Ipopt::IsValid(app->Statistics())) {
    Ipopt::SmartPtr<Ipopt::SolveStatistics> st = app->Statistics();
    s.statistics_available = true;
    s.iterations = st->IterationCount();
    s.cpu_time = st->TotalCpuTime();
    st->Infeasibilities(s.dual_infeasibility, s.constraint_violation, s.complementarity, s.kkt_error);
    s.objective = st->FinalObjective();
  } else {
    s.iterations = s.history.empty() ? 0 : s.history.back().iter;
  }

  Diagnosis d;
  d.iterations = s.iterations;
  d.constraint_violation = s.constraint_violation;
  d.time_budget = s.time_budget_hit;
  if (s.status == Status::InternalError || s.status == Status::InvalidOption)
    d.detail = s.return_name + (s.status == Status::InvalidOption ? " (linear_solver " + options.linear_solver + ")" : "");
  s.message = describe(s.status, d);
  return s;
}

}  // namespace trajkit::optimize
