kind: control.simulate
description: >
  Operational-space control of constrained motion (6.101), spec/40 T-23: S = diag(0, 1), 20 N
  along x against the wall x = 1.2 m (K_E = 5000 N/m) while y tracks 0.6 + 0.05 sin t;
  K_P = 100, K_V = 20 (motion), K_vf = 30 N s/m (damping in the force direction (6.99)),
  K_Pf = 0.5, K_If = 10 (6.100); evaluated every 0.2 ms.
robot: ref_arm2
reference: {csv: ../../data/trajectories/ref_arm2_wall_y.csv}
controller:
  type: opspace_constrained
  task: [x, y]
  S: [0, 1]
  Kp: 100
  Kv: 20
  Kvf: 30
  KPF: 0.5
  KIF: 10
  F_a: [20, 0]
environment: [{normal: [1, 0, 0], point: [1.2, 0, 0], stiffness: 5000}]
initial: {q: [-0.384223, 1.730221]}
duration: 6
control_period: 0.0002
integrator: {method: rk4, step: 0.0002}
