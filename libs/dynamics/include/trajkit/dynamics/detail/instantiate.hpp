#pragma once
// Explicit instantiation of every scalar-templated dynamics function for one scalar type S.
// Used by src/instantiate_double.cpp and src/instantiate_jet.cpp only.
#include "trajkit/dynamics/coriolis.hxx"
#include "trajkit/dynamics/crba.hxx"
#include "trajkit/dynamics/energy.hxx"
#include "trajkit/dynamics/forward_dynamics.hxx"
#include "trajkit/dynamics/regressor.hxx"
#include "trajkit/dynamics/rnea.hxx"

#define TRAJKIT_INSTANTIATE_DYNAMICS(S)                                                            \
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
  template trajkit::VecXT<S> trajkit::frictionTorques<S>(const Robot&, const VecXT<S>&);          \
  template trajkit::MatXT<S> trajkit::crba<S>(const Robot&, const VecXT<S>&, const DynamicsOptions&); \
  template void trajkit::crba<S>(const Robot&, const VecXT<S>&, DynamicsWorkspaceT<S>&, MatXT<S>&, \
                                 const DynamicsOptions&);                                          \
  template trajkit::MatXT<S> trajkit::computeCoriolisMatrix<S>(const Robot&, const VecXT<S>&,     \
                                                               const VecXT<S>&,                    \
                                                               const DynamicsOptions&);            \
  template void trajkit::computeCoriolisMatrix<S>(const Robot&, const VecXT<S>&, const VecXT<S>&,  \
                                                  DynamicsWorkspaceT<S>&, MatXT<S>&,               \
                                                  const DynamicsOptions&);                         \
  template S trajkit::kineticEnergy<S>(const Robot&, const VecXT<S>&, const VecXT<S>&,            \
                                       const DynamicsOptions&);                                    \
  template S trajkit::potentialEnergy<S>(const Robot&, const VecXT<S>&, const DynamicsOptions&);  \
  template trajkit::VecXT<S> trajkit::forwardDynamics<S>(const Robot&, const VecXT<S>&,           \
                                                         const VecXT<S>&, const VecXT<S>&,         \
                                                         const DynamicsOptions&);                  \
  template void trajkit::forwardDynamics<S>(const Robot&, const VecXT<S>&, const VecXT<S>&,        \
                                            const VecXT<S>&, DynamicsWorkspaceT<S>&, VecXT<S>&,    \
                                            const DynamicsOptions&);                               \
  template trajkit::MatXT<S> trajkit::regressor<S>(const Robot&, const VecXT<S>&, const VecXT<S>&, \
                                                   const VecXT<S>&, const DynamicsOptions&);       \
  template void trajkit::regressor<S>(const Robot&, const VecXT<S>&, const VecXT<S>&,              \
                                      const VecXT<S>&, DynamicsWorkspaceT<S>&, MatXT<S>&,          \
                                      const DynamicsOptions&);
