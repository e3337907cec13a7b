#pragma once
// Per-call switches of the dynamics algorithms (spec/20 §3.5, §14).

namespace trajkit {

/// Which terms the dynamics functions include. All default to on; each call may switch them.
struct DynamicsOptions {
  bool gravity = true;   ///< include the gravity torques g(q)            (3.43, corrected sign)
  bool armature = true;  ///< include the reflected rotor inertia G²·Jm (and rotor gyroscopic terms)
  bool friction = true;  ///< include viscous G²·B·q̇ and Coulomb |G|·Tc friction (link side)
};

}  // namespace trajkit
