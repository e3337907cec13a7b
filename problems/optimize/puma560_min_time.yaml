# spec/70 §O7 R-M1 / §O8.1 C1: Puma 560 (catalogue model, armature on, friction off), minimum time
# with torque and velocity limits, trapezoidal N = 100, torque regularisation ρ_τ = 1e-2 (auto).
# trajkit: T = 0.7996447 s, τ saturated at 27 / 6 / 3 nodes on joints 1–3 (the spec's active sets);
# the spec's prototype gives 0.7995960 s — 6e-5 apart (trajkit's Puma includes the rotors' gyroscopic terms).
kind: optimize.trajectory
robot: puma560
model: {gravity: true, armature: full, friction: none}
limits:
  q_min: null                          # the reference move leaves the manufacturer's joint-3 range
  q_max: null
  qd_max: [3, 3, 3, 6, 6, 6]
  qdd_max: null
  tau_max: [97.6, 186.4, 89.4, 24.2, 20.1, 21.3]
start:
  q: [-1.0471975512, -0.5235987756, 0.5235987756, -0.7853981634, 0.7853981634, -1.5707963268]
goal:
  q: {deg: [60, 30, -60, 45, -45, 90]}
objective: {time: 1}
transcription: {scheme: trapezoidal, intervals: 100}
