#pragma once
// Builders shared by the polynomial-matrix tests (E.1, E.3): polynomials and transfer matrices
// written inline, and random state-space plants.
#include <initializer_list>
#include <random>
#include <vector>

#include "trajkit/control/state_space.hpp"
#include "trajkit/control/transfer.hpp"

namespace trajkit::control::test {

/// c_0 + c_1 s + ... from the ascending coefficients.
inline Polynomial P(std::initializer_list<double> asc) { return Polynomial(std::vector<double>(asc)); }

/// A rows × cols transfer matrix from its entries in row-major order.
inline TransferMatrix tf(int rows, int cols, std::initializer_list<Rational> e) {
  TransferMatrix W(rows, cols);
  auto it = e.begin();
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) W(i, j) = *it++;
  return W;
}

/// n states, m outputs, r inputs, standard normal entries.
inline StateSpace randomSystem(std::mt19937& rng, int n, int m, int r) {
  std::normal_distribution<double> g(0.0, 1.0);
  Mat A(n, n), B(n, r), C(m, n);
  for (Eigen::Index i = 0; i < A.size(); ++i) A(i) = g(rng);
  for (Eigen::Index i = 0; i < B.size(); ++i) B(i) = g(rng);
  for (Eigen::Index i = 0; i < C.size(); ++i) C(i) = g(rng);
  return makeStateSpace(A, B, C);
}

}  // namespace trajkit::control::test
