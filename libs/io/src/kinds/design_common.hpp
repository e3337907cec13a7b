#pragma once
// Pieces the control-design kinds (design.*) share: the `system:` reader, matrices in their
// three written forms, symmetric/definite checks on weights and covariances, pole lists,
// spectra in result.json, and the mapping of control-library errors to problem-file keys.
#include <optional>
#include <string>

#include "trajkit/control/riccati.hpp"
#include "trajkit/control/state_space.hpp"
#include "trajkit/core/error.hpp"
#include "trajkit/core/format.hpp"
#include "trajkit/io/problem.hpp"

namespace trajkit::io {

/// A matrix written as a list of rows [[..], [..]], a number (1x1) or {diag: [..]}.
MatX readDesignMatrix(const Value& v);

/// `system: {A, B, C, D, dt}`: A n×n, B n×r, C m×n, D m×r (default 0), dt > 0 makes the model
/// discrete (x_{k+1} = Ax_k + Bu_k). Sizes are checked here, each message at its own key.
struct SystemSpec {
  control::StateSpace sys;
  bool hasB = false, hasC = false;
  SourceLocation where;  ///< of the `system` key
};
SystemSpec readSystem(const Value& root, bool needB, bool needC);

/// Symmetric within 1e-10·max(1, ‖M‖_F); "expected a symmetric matrix" at v otherwise.
void requireSymmetric(const Value& v, const MatX& M, const std::string& what);
/// Symmetric and positive semidefinite (λ_min ≥ −1e-10·max(1, ‖M‖_2)).
void requirePositiveSemidefinite(const Value& v, const MatX& M, const std::string& what);
/// Symmetric and positive definite (λ_min > 1e-12·‖M‖_2).
void requirePositiveDefinite(const Value& v, const MatX& M, const std::string& what);
/// `M` must be rows×cols; message names `what` and the expected shape.
void requireShape(const Value& v, const MatX& M, Eigen::Index rows, Eigen::Index cols, const std::string& what);

/// Poles: a list of numbers and {re, im} maps; complex ones must come with their conjugates
/// (the gain is real), each unpaired one reported at its own entry.
control::CVec readPoles(const Value& v);

/// Eigenvalues as [re, im] pairs, ordered by real part, then imaginary part.
nlohmann::json spectrumJson(const control::CVec& v);

/// `method:` of the Riccati-based kinds: auto | schur | doubling | book_iteration.
control::RiccatiMethod readRiccatiMethod(const std::optional<Value>& v, bool discrete);
/// "schur", "doubling", "book_iteration".
std::string methodName(control::RiccatiMethod m);

/// The Riccati diagnostics of a solve: riccati_residual, riccati_relative_residual, iterations, ...
void addRiccatiSummary(nlohmann::json& result, const control::RiccatiSummary& s);

/// Runs a control-library call while parsing, so that `trajkit check` finds bad input too.
/// A BadInput without a file location is rethrown at `where`, keeping the library's message;
/// a Numerical failure is returned (the job rethrows it: only `solve` reports it).
template <class F>
std::optional<std::string> runDesign(const SourceLocation& where, F&& f) {
  try {
    f();
    return std::nullopt;
  } catch (const Error& e) {
    if (e.kind() == ErrorKind::Numerical) return e.message();
    if (!e.where().file.empty()) throw;
    throwBadInput(e.message(), where);
  }
}

}  // namespace trajkit::io
