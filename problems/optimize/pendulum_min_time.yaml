# spec/70 §O7 R-P2: pendulum (uniform rod, m = 1 kg, L = 1 m, horizontal axis: τ = q̈/3 + 4.905 cos q),
# rest to rest from hanging (−π/2) to upright (+π/2) with |τ| ≤ 10 N·m. Continuous T* = 0.662055738852 s
# (bang–bang, one switch at t_s = 0.40395 s); Hermite–Simpson N = 100: 0.6620559852 s.
kind: optimize.trajectory
robot:
  name: pendulum
  description: uniform rod on a horizontal axis, gravity along −y of the base
  gravity: [0, -9.81, 0]
  joints:
    - dh: {theta: 0, d: 0, a: 1, alpha: 0}
      link: {mass: 1, com: [-0.5, 0, 0], inertia: [0, 0.083333333333333329, 0.083333333333333329]}
limits: {tau_max: 10}
start: {q: {deg: [-90]}}
goal: {q: {deg: [90]}}
objective: {time: 1}
regularisation: {torque: 0}
transcription: {scheme: hermite_simpson, intervals: 100}
