kind: control.simulate
description: >
  Operational-space control of constrained motion (6.101) on the PUMA 560: the tool pushes
  10 N along -z onto a table (K_E = 20000 N/m, 1 mm below the start) while x, y and the
  orientation hold their start values; K_P = 100, K_V = 20 (motion), K_vf = 50 N s/m (6.99),
  K_Pf = 0.5, K_If = 10 (6.100).
  The millimetre errors are the Coulomb friction under the held torque (a joint at rest sticks
  until the command exceeds it); with terms: {friction: false} they are ~1e-5.
robot: puma560
reference: {samples: [{t: 0, p: [0.596302, -0.15005, -0.014355]}]}
controller:
  type: opspace_constrained
  S: [1, 1, 0, 1, 1, 1]
  Kp: 100
  Kv: 20
  Kvf: 50
  KPF: 0.5
  KIF: 10
  F_a: [0, 0, -10, 0, 0, 0]
environment: [{normal: [0, 0, -1], point: [0, 0, -0.015355], stiffness: 20000}]
initial: {q: [0, 0.785398, 3.141593, 0, 0.785398, 0]}
duration: 2
