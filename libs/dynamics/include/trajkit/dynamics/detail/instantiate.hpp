#pragma once
// Explicit instantiation of every scalar-templated dynamics function for one scalar type S, in
// four groups so that the Jet instantiations (the costliest code of the tree to compile) are
// four translation units that build in parallel: src/instantiate_jet_{rnea,crba,forward,
// energy_regressor}.cpp, one group each for every Jet size. src/instantiate_double.cpp
// instantiates all of them (TRAJKIT_INSTANTIATE_DYNAMICS). Used by those files only.
#include "trajkit/dynamics/coriolis.hxx"
#include "trajkit/dynamics/crba.hxx"
#include "trajkit/dynamics/energy.hxx"
#include "trajkit/dynamics/forward_dynamics.hxx"
#include "trajkit/dynamics/regressor.hxx"
#include "trajkit/dynamics/rnea.hxx"

// The workspace, rnea, nonLinearEffects, computeGravity and frictionTorques (rnea.hxx).
#define TRAJKIT_INSTANTIATE_DYNAMICS_RNEA(S)                                                       \
  template struct trajkit::DynamicsWorkspaceT<S>;                                                  \
  template trajkit::VecXT<S> trajkit::rnea<S>(const Robot&, const VecXT<S>&, const VecXT<S>&,     \
                                              const VecXT<S>&, const DynamicsOptions&);            \
  template void trajkit::rnea<S>(const Robot&, const VecXT<S>&, const VecXT<S>&, const VecXT<S>&,  \
                                 DynamicsWorkspaceT<S>&, VecXT<S>&, const DynamicsOptions&);       \
  template trajkit::VecXT<S> trajkit::nonLinearEffects<S>(const Robot&, const VecXT<S>&,          \
                                                          const VecXT<S>&, const DynamicsOptions&); \
  template void trajkit::nonLinearEffects<S>(const Robot&, const VecXT<S>&, const VecXT<S>&,       \
                                             DynamicsWorkspaceT<S>&, VecXT<S>&,                    \
                                             const DynamicsOptions&);                              \
  template trajkit::VecXT<S> trajkit::computeGravity<S>(const Robot&, const VecXT<S>&);           \
  template void trajkit::computeGravity<S>(const Robot&, const VecXT<S>&, DynamicsWorkspaceT<S>&,  \
                                           VecXT<S>&);                                             \
  template trajkit::VecXT<S> trajkit::frictionTorques<S>(const Robot&, const VecXT<S>&);

// crba and computeCoriolisMatrix (crba.hxx, coriolis.hxx).
#define TRAJKIT_INSTANTIATE_DYNAMICS_CRBA(S)                                                       \
  template trajkit::MatXT<S> trajkit::crba<S>(const Robot&, const VecXT<S>&, const DynamicsOptions&); \
  template void trajkit::crba<S>(const Robot&, const VecXT<S>&, DynamicsWorkspaceT<S>&, MatXT<S>&, \
                                 const DynamicsOptions&);                                          \
  template trajkit::MatXT<S> trajkit::computeCoriolisMatrix<S>(const Robot&, const VecXT<S>&,     \
                                                               const VecXT<S>&,                    \
                                                               const DynamicsOptions&);            \
  template void trajkit::computeCoriolisMatrix<S>(const Robot&, const VecXT<S>&, const VecXT<S>&,  \
                                                  DynamicsWorkspaceT<S>&, MatXT<S>&,               \
                                                  const DynamicsOptions&);

// forwardDynamics (forward_dynamics.hxx).
#define TRAJKIT_INSTANTIATE_DYNAMICS_FORWARD(S)                                                    \
  template trajkit::VecXT<S> trajkit::forwardDynamics<S>(const Robot&, const VecXT<S>&,           \
                                                         const VecXT<S>&, const VecXT<S>&,         \
                                                         const DynamicsOptions&);                  \
  template void trajkit::forwardDynamics<S>(const Robot&, const VecXT<S>&, const VecXT<S>&,        \
                                            const VecXT<S>&, DynamicsWorkspaceT<S>&, VecXT<S>&,    \
                                            const DynamicsOptions&);

// kineticEnergy, potentialEnergy and regressor (energy.hxx, regressor.hxx).
#define TRAJKIT_INSTANTIATE_DYNAMICS_ENERGY_REGRESSOR(S)                                           \
  template S trajkit::kineticEnergy<S>(const Robot&, const VecXT<S>&, const VecXT<S>&,            \
                                       const DynamicsOptions&);                                    \
  template S trajkit::potentialEnergy<S>(const Robot&, const VecXT<S>&, const DynamicsOptions&);  \
  template trajkit::MatXT<S> trajkit::regressor<S>(const Robot&, const VecXT<S>&, const VecXT<S>&, \
                                                   const VecXT<S>&, const DynamicsOptions&);       \
  template void trajkit::regressor<S>(const Robot&, const VecXT<S>&, const VecXT<S>&,              \
                                      const VecXT<S>&, DynamicsWorkspaceT<S>&, MatXT<S>&,          \
                                      const DynamicsOptions&);

#define TRAJKIT_INSTANTIATE_DYNAMICS(S)                                                            \
  TRAJKIT_INSTANTIATE_DYNAMICS_RNEA(S)                                                             \
  TRAJKIT_INSTANTIATE_DYNAMICS_CRBA(S)                                                             \
  TRAJKIT_INSTANTIATE_DYNAMICS_FORWARD(S)                                                          \
  TRAJKIT_INSTANTIATE_DYNAMICS_ENERGY_REGRESSOR(S)
