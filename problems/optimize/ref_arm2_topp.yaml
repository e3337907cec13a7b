# R-P3 (spec/70 §O7): REF-ARM2 (spec/40 §1.2: m = 1, l = 1, l_c = 0.5, I = 1/12, gravity −y)
# on the straight joint path (−π/2, 0) → (0, π/2) with τmax = (40, 15) N·m and q̇max = (3, 3)
# rad/s, rest to rest. Midpoint, N = 100: 0.7248548609 s (continuous optimum 0.724896 s).
kind: optimize.path_timing
name: ref_arm2_topp
robot:
  name: ref_arm2
  gravity: [0, -9.81, 0]
  joints:
    - dh: {theta: 0, d: 0, a: 1, alpha: 0}
      link: {mass: 1, com: [-0.5, 0, 0], inertia: [0, 0.0833333333333333333, 0.0833333333333333333]}
    - dh: {theta: 0, d: 0, a: 1, alpha: 0}
      link: {mass: 1, com: [-0.5, 0, 0], inertia: [0, 0.0833333333333333333, 0.0833333333333333333]}
model: {gravity: true, armature: none, friction: none}
path:
  type: line
  from: {deg: [-90, 0]}
  to: {deg: [0, 90]}
limits:
  qd_max: [3, 3]
  qdd_max: null
  tau_max: [40, 15]
discretisation: {intervals: 100, scheme: midpoint}
method: both
output: {sample_dt: 0.005}
