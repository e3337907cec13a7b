#pragma once
// Shared assertions for the control tests (spec/50 §11.0 conventions).
#include <gtest/gtest.h>

#include <initializer_list>
#include <string>

#include <Eigen/Dense>

#include "trajkit/control/linalg.hpp"
#include "trajkit/core/error.hpp"

namespace trajkit::control::test {

/// Row-major matrix literal: M(2, 2, {1, 2, 3, 4}).
inline Mat M(int rows, int cols, std::initializer_list<double> v) {
  Mat m(rows, cols);
  auto it = v.begin();
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) m(i, j) = *it++;
  return m;
}
inline Vec V(std::initializer_list<double> v) {
  Vec x(static_cast<Eigen::Index>(v.size()));
  int i = 0;
  for (double d : v) x(i++) = d;
  return x;
}
inline CVec CV(std::initializer_list<Complex> v) {
  CVec x(static_cast<Eigen::Index>(v.size()));
  int i = 0;
  for (Complex d : v) x(i++) = d;
  return x;
}

/// ‖X − Ref‖_∞ ≤ tol·max(1, ‖Ref‖_∞) (§11.0).
inline ::testing::AssertionResult MatNear(const Mat& X, const Mat& Ref, double tol = 1e-9) {
  if (X.rows() != Ref.rows() || X.cols() != Ref.cols())
    return ::testing::AssertionFailure() << "size " << X.rows() << "x" << X.cols() << " vs "
                                         << Ref.rows() << "x" << Ref.cols();
  const double scale = std::max(1.0, Ref.cwiseAbs().rowwise().sum().maxCoeff());
  const double err = (X - Ref).cwiseAbs().rowwise().sum().maxCoeff();
  if (err <= tol * scale) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "error " << err << " > " << tol * scale << "\nX=\n"
                                       << X << "\nRef=\n" << Ref;
}

inline ::testing::AssertionResult SpectrumNear(const CVec& a, const CVec& b, double tol = 1e-8) {
  const double e = spectrumMismatch(a, b);
  if (e <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "spectrum mismatch " << e << ": got "
                                       << formatSpectrum(a) << ", want " << formatSpectrum(b);
}

inline CVec realPoles(std::initializer_list<double> v) {
  CVec x(static_cast<Eigen::Index>(v.size()));
  int i = 0;
  for (double d : v) x(i++) = d;
  return x;
}

/// Runs f, expects trajkit::Error of the given kind whose message contains `needle`.
template <class F>
::testing::AssertionResult ThrowsError(F&& f, ErrorKind kind, const std::string& needle = "") {
  try {
    f();
  } catch (const Error& e) {
    if (e.kind() != kind)
      return ::testing::AssertionFailure() << "wrong error kind: " << e.what();
    if (!needle.empty() && e.message().find(needle) == std::string::npos)
      return ::testing::AssertionFailure() << "message '" << e.message() << "' lacks '"
                                           << needle << "'";
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure() << "no trajkit::Error thrown";
}

}  // namespace trajkit::control::test
