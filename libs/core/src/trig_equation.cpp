#include "trajkit/core/trig_equation.hpp"

#include <cmath>

#include "trajkit/core/angle.hpp"

namespace trajkit {

const char* toString(TrigStatus status) {
  switch (status) {
    case TrigStatus::TwoRoots: return "two roots";
    case TrigStatus::DoubleRoot: return "double root";
    case TrigStatus::NoSolution: return "no solution";
    case TrigStatus::AnyAngle: return "any angle";
  }
  return "?";
}

TrigSolution solveTrigLinear(double A, double B, double D, const TrigEquationOptions& options) {
  TrigSolution out;
  const double r2 = A * A + B * B;
  if (std::sqrt(r2) <= options.zero_tol) {  // 0 = D: an identity or a contradiction
    out.status = std::abs(D) <= options.zero_tol ? TrigStatus::AnyAngle : TrigStatus::NoSolution;
    return out;
  }
  const double disc = r2 - D * D;  // (A² + B²) − D², the radicand of (A.4)
  if (disc < -options.tangency_tol * r2) {
    out.status = TrigStatus::NoSolution;
    return out;
  }
  const double beta = std::atan2(B, A);
  if (disc <= options.tangency_tol * r2) {
    // Tangency: D = ±√(A² + B²), α = β (D > 0) or β + π (D < 0), i.e. atan2(0, D) added.
    out.status = TrigStatus::DoubleRoot;
    out.count = 1;
    out.roots[0] = {wrapAngle(beta + std::atan2(0.0, D)), +1};
    return out;
  }
  // (A.4)–(A.6) with (δ_α, γ_α) = (+1, −1) or (−1, +1): the pair of S_α, C_α is the rotation
  // of (A, B)/r by ±γ with cos γ = D/r, sin γ = √disc/r, i.e. α = β ± γ.
  const double gamma = std::atan2(std::sqrt(disc), D);
  out.status = TrigStatus::TwoRoots;
  out.count = 2;
  out.roots[0] = {wrapAngle(beta + gamma), +1};
  out.roots[1] = {wrapAngle(beta - gamma), -1};
  return out;
}

}  // namespace trajkit
