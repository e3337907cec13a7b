kind: plan.collision_free
description: >
  spec/80 §S10 P12: a planar two-link arm whose joint 1 is continuous (`limits: {continuous:
  true}`, an SO(2) subspace in the planner, §S3.1), no obstacles. From q1 = -3.0 to q1 = 3.0 the
  short way crosses ±π: the path and the trajectory run monotonically from -3.0 to
  3.0 - 2π = -3.283185 (the goal modulo 2π, §S10 P2), a total |Δq1| of 2π - 6 = 0.283185.
robot:
  name: planar_continuous
  gravity: [0, 0, 0]
  joints:
    - dh: {theta: 0, d: 0, a: 0.5, alpha: 0}
      limits: {continuous: true, qd: 1, qdd: 1}
      link: {mass: 1.0, com: [-0.25, 0, 0], inertia: [0, 0.02, 0.02]}
    - dh: {theta: 0, d: 0, a: 0.4, alpha: 0}
      limits: {q: [-2, 2], qd: 1, qdd: 1}
      link: {mass: 1.0, com: [-0.2, 0, 0], inertia: [0, 0.0133, 0.0133]}
  geometry:
    links:
      - link: 1
        shapes: [{name: link1, type: capsule, radius: 0.03, from: [-0.5, 0, 0], to: [0, 0, 0]}]
      - link: 2
        shapes: [{name: link2, type: capsule, radius: 0.03, from: [-0.4, 0, 0], to: [0, 0, 0]}]
scene: {obstacles: []}
start: {q: [-3.0, 0]}
goal: {q: [3.0, 0]}
planner: {name: RRTConnect, seed: 42}
postprocess:
  trajectory: {method: parabolic}
