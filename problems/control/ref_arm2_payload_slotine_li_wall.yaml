kind: control.simulate
description: >
  Slotine-Li adaptive control of constrained motion (spec/40 4.5, (7.51)-(7.66)) on the contact
  task of T-22/T-23: 20 N along x against the wall x = 1.2 m (K_E = 5000 N/m) while y tracks
  0.6 + 0.05 sin t. The plant carries 0.5 kg at the tip (ref_arm2_payload), the controller starts
  from the nominal arm and adapts on the position direction (7.62); the force loop is feedforward
  plus P (7.63) with damping K_V2 = 30 N s/m, so the force keeps the force-row model error divided
  by 1 + K_P2.
robot: ref_arm2_payload
model_estimate: {robot: ref_arm2}
reference: {csv: ../../data/trajectories/ref_arm2_wall_y.csv}
controller:
  type: slotine_li_constrained
  task: [x, y]
  S: [0, 1]
  Lambda: 10
  KD: 40
  Gamma: 0.2
  F_a: [20, 0]
  KPF: 5
  Kvf: 30
environment: [{normal: [1, 0, 0], point: [1.2, 0, 0], stiffness: 5000}]
initial: {q: [-0.384223, 1.730221]}
duration: 6
integrator: {method: rk4, step: 0.0002}
