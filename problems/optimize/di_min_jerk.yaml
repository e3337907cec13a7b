# spec/70 §O7 R-J1: double integrator, minimum ∫q⃛² dt, d = T = 1, q̈ = 0 at both ends.
# Continuous J* = 720 (the quintic); trapezoidal N = 20: 720N⁴/((N² − 1)(N² − 4)) = 729.09546594.
kind: optimize.trajectory
robot:                                 # the 1-DOF double integrator of spec/70 §O7: τ = q̈
  name: double_integrator
  description: one revolute joint about the vertical axis, a disc with I_zz = 1 kg·m², no gravity torque
  joints:
    - dh: {theta: 0, d: 0, a: 0, alpha: 0}
      link: {mass: 1, com: [0, 0, 0], inertia: [0.5, 0.5, 1]}
start: {q: [0], qdd: 0}
goal: {q: [1], qdd: 0}
time: {mode: fixed, T: 1}
objective: {time: 0, jerk: 1, normalise: none}
transcription: {scheme: trapezoidal, intervals: 20}
