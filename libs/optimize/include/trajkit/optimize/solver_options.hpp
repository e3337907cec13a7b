#pragma once
// Options of an Ipopt solve (spec/70 §O6.3, §O9.1 `solver:`), with trajkit's defaults for
// collocation. Every field is documented with its default; the TOPP solve overrides a few
// (tol 1e-9, constr_viol_tol 1e-9, max_iter 200, max_cpu_time 60, exact Hessian).
#include <limits>
#include <map>
#include <string>
#include <variant>

namespace trajkit::optimize {

enum class Hessian {
  Auto,           ///< exact if the NLP provides it, else limited-memory (collocation resolves Auto itself, §O2.10)
  LimitedMemory,  ///< L-BFGS (`hessian_approximation limited-memory`)
  Exact,          ///< the NLP's eval_h; an error if the NLP has none
};
enum class MuStrategy { Adaptive, Monotone };
enum class Scaling {
  Gradient,  ///< `nlp_scaling_method gradient-based`
  User,      ///< `nlp_scaling_method user-scaling` with the NLP's scaling factors
};
enum class DerivativeTest { None, FirstOrder, SecondOrder };

/// Value of a pass-through Ipopt option (integer, number or string, as Ipopt registers it).
using OptionValue = std::variant<int, double, std::string>;

/// Warm-start pushes (§O5.2); used only when the NLP supplies multipliers.
struct WarmStartOptions {
  double bound_push = 1e-6;       ///< warm_start_bound_push (Ipopt default 1e-3 moves the point)
  double bound_frac = 1e-6;       ///< warm_start_bound_frac
  double slack_bound_push = 1e-6; ///< warm_start_slack_bound_push
  double slack_bound_frac = 1e-6; ///< warm_start_slack_bound_frac
  double mult_bound_push = 1e-6;  ///< warm_start_mult_bound_push
  double mu_init = -1;            ///< mu_init when > 0 (effective with mu_strategy monotone only)
};

struct SolverOptions {
  static constexpr double inf = std::numeric_limits<double>::infinity();

  double tol = 1e-8;              ///< `tol`
  double constr_viol_tol = 1e-6;  ///< `constr_viol_tol` (absolute, unscaled)
  int max_iter = 1000;            ///< `max_iter`
  double max_cpu_time = 300;      ///< `max_cpu_time`, CPU seconds
  double wall_time = inf;         ///< wall-clock budget, s, enforced by trajkit (→ Status::Cancelled)
  Hessian hessian = Hessian::Auto;
  int limited_memory_max_history = 6;  ///< `limited_memory_max_history`
  MuStrategy mu_strategy = MuStrategy::Adaptive;
  Scaling scaling = Scaling::Gradient;
  DerivativeTest derivative_test = DerivativeTest::None;  ///< Ipopt's `derivative_test`
  double derivative_test_tol = 1e-4;                      ///< `derivative_test_tol`
  /// `bound_relax_factor` when ≥ 0 (Ipopt default 1e-8; TOPP uses 0).
  double bound_relax_factor = -1;
  /// `linear_solver`: only "mumps" exists in Debian's Ipopt; any other value is passed on and
  /// yields Status::InvalidOption (callers validate input first).
  std::string linear_solver = "mumps";
  /// `mumps_pivot_order` (MUMPS ICNTL(7)) when ≥ 0; −1 keeps Ipopt's 7 (automatic choice).
  /// 0 (AMD) suits KKT systems with many short rows on few variables, where the automatic
  /// choice switches to METIS above ~10 000 rows and factorises ~8x slower.
  int mumps_pivot_order = -1;
  /// Whitelisted pass-through options (isWhitelistedOption); applied last, so they win.
  std::map<std::string, OptionValue> extra;
  /// Ipopt's log: print_level 0 on stdout always; when log_file is not empty, Ipopt writes
  /// its iteration log there at file_print_level.
  std::string log_file;
  int file_print_level = 5;
  WarmStartOptions warm_start;
  /// Check the NLP's derivatives for NaN/Inf (`check_derivatives_for_naninf`).
  bool check_derivatives_for_naninf = false;
  /// Progress: one line every `progress_every` iterations (see ProgressSink).
  int progress_every = 10;
};

/// The kind of value a whitelisted option takes.
enum class OptionType { Integer, Number, String };

/// Options a problem file may pass to Ipopt (`solver.options`, §O6.3): the table's names,
/// acceptable_*, mu_init, mu_oracle, limited_memory_*, bound_push, bound_frac,
/// nlp_scaling_max_gradient, print_frequency_iter. Returns false for any other name;
/// otherwise sets `type`.
bool isWhitelistedOption(const std::string& name, OptionType* type = nullptr);

}  // namespace trajkit::optimize
