# spec/70 §O7 R-M1: Puma 560 minimum energy ∫‖τ‖² dt (unnormalised, N²m²s) in T = 1.2 s fixed,
# R-M1 limits, trapezoidal N = 50. trajkit: 2081.67086; the spec's prototype 2077.91077 (1.8e-3 apart,
# the same model difference as puma560_min_time).
kind: optimize.trajectory
robot: puma560
model: {gravity: true, armature: full, friction: none}
limits:
  q_min: null
  q_max: null
  qd_max: [3, 3, 3, 6, 6, 6]
  qdd_max: null
  tau_max: [97.6, 186.4, 89.4, 24.2, 20.1, 21.3]
start:
  q: [-1.0471975512, -0.5235987756, 0.5235987756, -0.7853981634, 0.7853981634, -1.5707963268]
goal:
  q: {deg: [60, 30, -60, 45, -45, 90]}
time: {mode: fixed, T: 1.2}
objective: {time: 0, energy: 1, normalise: none}
transcription: {scheme: trapezoidal, intervals: 50}
