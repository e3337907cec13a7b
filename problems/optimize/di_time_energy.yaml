# spec/70 §O7 R-E3: J = T + ∫u² dt, T free, no limits, d = 1: T* = 36^(1/4) = 2.449489743 s,
# J* = (4/3)T* = 3.265986324; Hermite–Simpson reproduces both for any N.
kind: optimize.trajectory
robot:                                 # the 1-DOF double integrator of spec/70 §O7: τ = q̈
  name: double_integrator
  description: one revolute joint about the vertical axis, a disc with I_zz = 1 kg·m², no gravity torque
  joints:
    - dh: {theta: 0, d: 0, a: 0, alpha: 0}
      link: {mass: 1, com: [0, 0, 0], inertia: [0.5, 0.5, 1]}
start: {q: [0]}
goal: {q: [1]}
objective: {time: 1, energy: 1, normalise: none}
regularisation: {torque: 0}
transcription: {scheme: hermite_simpson, intervals: 10}
