kind: control.simulate
description: >
  Hybrid position/force control (spec/40 3.5, T-22): S = diag(0, 1), 20 N along x against the
  wall x = 1.2 m (K_E = 5000 N/m) while y tracks 0.6 + 0.05 sin t; joint PD 400/40 on the
  position part, force PI 0.5/20 with the error clamped at 50 N before integration, damping
  50 N s/m along the force direction.
robot: ref_arm2
reference: {csv: ../../data/trajectories/ref_arm2_wall_y.csv}
controller:
  type: hybrid
  task: [x, y]
  S: [0, 1]
  KP: 400
  KD: 40
  KPF: 0.5
  KIF: 20
  lim: 50
  Kvf: 50
  F_a: [20, 0]
environment: [{normal: [1, 0, 0], point: [1.2, 0, 0], stiffness: 5000}]
initial: {q: [-0.384223, 1.730221]}
duration: 6
integrator: {method: rk4, step: 0.0002}
