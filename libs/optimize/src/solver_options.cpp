// The whitelist of Ipopt options a problem file may pass through (spec/70 §O6.3).
#include "trajkit/optimize/solver_options.hpp"

#include <array>
#include <string_view>
#include <utility>

namespace trajkit::optimize {

namespace {

using Entry = std::pair<std::string_view, OptionType>;
constexpr OptionType I = OptionType::Integer, N = OptionType::Number, S = OptionType::String;

// Names as registered by Ipopt 3.11.9 (print_options_documentation yes), with their types.
constexpr std::array<Entry, 43> kWhitelist{{
    {"tol", N}, {"constr_viol_tol", N}, {"max_iter", I}, {"max_cpu_time", N},
    {"acceptable_tol", N}, {"acceptable_iter", I}, {"acceptable_constr_viol_tol", N},
    {"acceptable_dual_inf_tol", N}, {"acceptable_compl_inf_tol", N}, {"acceptable_obj_change_tol", N},
    {"hessian_approximation", S}, {"mu_strategy", S}, {"mu_init", N}, {"mu_oracle", S},
    {"nlp_scaling_method", S}, {"nlp_scaling_max_gradient", N}, {"bound_relax_factor", N},
    {"honor_original_bounds", S}, {"fixed_variable_treatment", S}, {"jac_c_constant", S},
    {"jac_d_constant", S}, {"bound_push", N}, {"bound_frac", N}, {"print_frequency_iter", I},
    {"limited_memory_max_history", I}, {"limited_memory_update_type", S},
    {"limited_memory_initialization", S}, {"limited_memory_init_val", N},
    {"limited_memory_init_val_max", N}, {"limited_memory_init_val_min", N},
    {"limited_memory_max_skipping", I}, {"limited_memory_special_for_resto", S},
    {"warm_start_init_point", S}, {"warm_start_bound_push", N}, {"warm_start_bound_frac", N},
    {"warm_start_slack_bound_push", N}, {"warm_start_slack_bound_frac", N},
    {"warm_start_mult_bound_push", N}, {"derivative_test", S}, {"derivative_test_tol", N},
    {"mumps_permuting_scaling", I}, {"mumps_scaling", I}, {"mumps_pivtol", N},
}};

}  // namespace

bool isWhitelistedOption(const std::string& name, OptionType* type) {
  for (const auto& [n, t] : kWhitelist)
    if (n == name) {
      if (type) *type = t;
      return true;
    }
  return false;
}

}  // namespace trajkit::optimize
