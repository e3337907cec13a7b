kind: control.simulate
description: >
  Operational-space control of constrained motion (6.101) against a wall inclined by 30 deg
  (normal n = (cos 30, sin 30), K_E = 5000 N/m, through (1.2, 0.6)), with the task frame of
  (6.76)-(6.78): the rows of A_f are the K_f axes (x_f along the wall, y_f = z_0, z_f = n) and
  Sigma_f = (1, 1, 0), so S = A_f^T Sigma_f A_f leaves the force along n (20 N) and the motion
  along the wall (to the point (1.2, 0.6), 2.5 cm from the start). Gains as in T-23.
robot: ref_arm2
reference: {samples: [{t: 0, p: [1.2, 0.6]}]}
controller:
  type: opspace_constrained
  task: [x, y]
  Sigma_f: [1, 1, 0]
  A_f: [[-0.5, 0.8660254, 0], [0, 0, 1], [0.8660254, 0.5, 0]]
  Kp: 100
  Kv: 20
  Kvf: 30
  KPF: 0.5
  KIF: 10
  F_a: [17.320508, 10]
environment: [{normal: [0.8660254, 0.5, 0], point: [1.2, 0.6, 0], stiffness: 5000}]
initial: {q: [-0.384223, 1.730221]}
duration: 4
control_period: 0.0002
integrator: {method: rk4, step: 0.0002}
