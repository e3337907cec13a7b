# spec/70 §O7 R-D1: double integrator, minimum time with |u| ≤ 1 over d = 1.
# Continuous T* = 2 s; trapezoidal N = 50: T_N = 2N/√(N² − 2) = 2.0008004803 s.
kind: optimize.trajectory
robot:                                 # the 1-DOF double integrator of spec/70 §O7: τ = q̈
  name: double_integrator
  description: one revolute joint about the vertical axis, a disc with I_zz = 1 kg·m², no gravity torque
  joints:
    - dh: {theta: 0, d: 0, a: 0, alpha: 0}
      link: {mass: 1, com: [0, 0, 0], inertia: [0.5, 0.5, 1]}
limits: {tau_max: 1}
start: {q: [0]}
goal: {q: [1]}
objective: {time: 1}
regularisation: {torque: 0}
transcription: {scheme: trapezoidal, intervals: 50}
