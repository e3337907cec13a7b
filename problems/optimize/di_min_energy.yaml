# spec/70 §O7 R-E1: double integrator, minimum ∫u² dt over d = 1 in T = 1 s (no limits).
# Continuous J* = 12; trapezoidal N = 50: J_N = 12N³/(N³ − 4N + 3) = 12.018941852.
kind: optimize.trajectory
robot:                                 # the 1-DOF double integrator of spec/70 §O7: τ = q̈
  name: double_integrator
  description: one revolute joint about the vertical axis, a disc with I_zz = 1 kg·m², no gravity torque
  joints:
    - dh: {theta: 0, d: 0, a: 0, alpha: 0}
      link: {mass: 1, com: [0, 0, 0], inertia: [0.5, 0.5, 1]}
start: {q: [0]}
goal: {q: [1]}
time: {mode: fixed, T: 1}
objective: {time: 0, energy: 1, normalise: none}
transcription: {scheme: trapezoidal, intervals: 50}
