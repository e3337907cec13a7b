#pragma once
// Per-call switches of the dynamics algorithms (spec/20 §3.5, §14).
#include <string>

namespace trajkit {

/// The rotor (armature) model of the actuators (spec/20 §3.5, §8.3; spec/90 §1.2):
///   full      — G²Jm on the diagonal plus the rotor's gyroscopic couplings with the links
///               before it: H^R of (3.131) and h^R of (3.132a) (the 1/ν couplings included);
///   reflected — G²Jm on the diagonal only, H^R ≈ diag(ν² K_R): the model of the Robotics
///               Toolbox, Pinocchio's `armature` and most of the identification literature;
///   none      — no rotor terms.
enum class Armature { none, reflected, full };

/// "none", "reflected", "full".
const char* armatureName(Armature a);
/// Inverse of armatureName; false when `text` is none of the three names.
bool parseArmature(const std::string& text, Armature& a);

/// Which terms the dynamics functions include. All default to on; each call may switch them.
struct DynamicsOptions {
  bool gravity = true;                ///< include the gravity torques g(q)            (3.43, corrected sign)
  Armature armature = Armature::full; ///< rotor model: G²Jm with or without the gyroscopic couplings
  bool friction = true;               ///< include viscous G²·B·q̇ and Coulomb |G|·Tc friction (link side)
};

/// True when the rotor terms are there at all (reflected or full).
inline bool hasArmature(const DynamicsOptions& o) { return o.armature != Armature::none; }
/// True when the rotor's gyroscopic couplings are there (full only).
inline bool hasRotorCouplings(const DynamicsOptions& o) { return o.armature == Armature::full; }

}  // namespace trajkit
