#pragma once
// ceres::Jet support: include this header (and only this one pulls in Ceres) to call the
// dynamics templates with S = ceres::Jet<double, N> and get exact derivatives, e.g.
//   using J = trajkit::Jet18;  // q, q̇, q̈ of a 6-DOF arm
//   VecXT<J> q = ..., qd = ..., qdd = ...;  // seed q[i].v[i] = 1, qd[i].v[6+i] = 1, ...
//   VecXT<J> tau = trajkit::rnea(robot, q, qd, qdd);   // tau[i].v = ∂τ_i/∂(q, q̇, q̈)
// Explicitly instantiated N: TRAJKIT_DYNAMICS_JET_SIZES below. To add a size, append it there
// (and only there): src/instantiate_jet_*.cpp instantiate every listed N.
#include <ceres/jet.h>

#include "trajkit/dynamics/dynamics.hpp"

/// Jet sizes N for which rnea, crba, nonLinearEffects, computeGravity, computeCoriolisMatrix,
/// forwardDynamics, kineticEnergy, potentialEnergy and regressor are instantiated:
///   6 (one 6-vector), 12 (q, q̇ or q, τ of 6 DOF), 18 (q, q̇, q̈ of 6 DOF), 21 (q, q̇, q̈ of 7 DOF).
#define TRAJKIT_DYNAMICS_JET_SIZES(X) X(6) X(12) X(18) X(21)

namespace trajkit {

template <int N>
using JetN = ceres::Jet<double, N>;
using Jet6 = JetN<6>;
using Jet12 = JetN<12>;
using Jet18 = JetN<18>;
using Jet21 = JetN<21>;

}  // namespace trajkit
