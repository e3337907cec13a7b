#pragma once
// Kinetic energy (3.14) and potential energy (3.41) of the chain.
#include "trajkit/core/types.hpp"
#include "trajkit/dynamics/options.hpp"
#include "trajkit/dynamics/workspace.hpp"
#include "trajkit/model/robot.hpp"

namespace trajkit {

/// K = Σ_s ½ m_s |v_cs|² + ½ ω_sᵀ K_c̄s ω_s   (3.14), O(m); with options.armature it adds
/// the rotors' relative energy Σ_s [Jm G q̇_s (t_R·ω_{s−1}) + ½ Jm G² q̇_s²] (spec/20 §8.2), so
/// K = ½ q̇ᵀ H q̇ with H the crba matrix of the same options.
template <class S>
S kineticEnergy(const Robot& robot, const VecXT<S>& q, const VecXT<S>& qd,
                const DynamicsOptions& options = {});

/// P = −Σ_s m_s gᵀ r_cs   (3.41), r_cs the centre of mass of link s in the base frame K_B
/// (base frame included) and g the model's gravity in K_B; ∂P/∂q = computeGravity.
/// Zero when options.gravity is off.
template <class S>
S potentialEnergy(const Robot& robot, const VecXT<S>& q, const DynamicsOptions& options = {});

}  // namespace trajkit
