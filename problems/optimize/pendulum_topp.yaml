# R-P2 (spec/70 §O7): a pendulum (uniform rod m = 1 kg, L = 1 m about a horizontal axis,
# τ = I q̈ + G cos q with I = 1/3, G = 4.905 N·m) swung from hanging (−π/2) to upright (+π/2),
# rest to rest, |τ| ≤ 10 N·m. Bang–bang with one switch: T* = 0.662055738852 s; the midpoint
# scheme at N = 100 gives 0.6620715583 s (second order, 2.4e-5 above T*).
kind: optimize.path_timing
name: pendulum_topp
robot:
  name: pendulum
  gravity: [0, -9.81, 0]
  joints:
    - dh: {theta: 0, d: 0, a: 1, alpha: 0}
      link: {mass: 1, com: [-0.5, 0, 0], inertia: [0, 0.0833333333333333333, 0.0833333333333333333]}
model: {gravity: true, armature: none, friction: none}
path:
  type: line
  from: {deg: [-90]}
  to: {deg: [90]}
limits:
  qd_max: null
  tau_max: [10]
discretisation: {intervals: 100, scheme: midpoint}
method: both
output: {sample_dt: 0.005}
