kind: control.simulate
description: >
  Hybrid position/force control on the PUMA 560: the tool pushes 10 N along -z onto a table
  (K_E = 20000 N/m, 1 mm below the start) while x, y and the orientation hold their start values.
robot: puma560
reference: {samples: [{t: 0, p: [0.014354, -0.15005, 0.014354]}]}
controller:
  type: hybrid
  S: [1, 1, 0, 1, 1, 1]
  KP: [400, 400, 200, 50, 50, 50]
  KD: [40, 40, 20, 2, 2, 2]
  KPF: 0.5
  KIF: 20
  lim: 50
  Kvf: 100
  F_a: [0, 0, -10, 0, 0, 0]
environment: [{normal: [0, 0, -1], point: [0, 0, 0.0134], stiffness: 20000}]
initial: {q: [0, -0.785398, 1.570796, 0, 0.5, 0]}
duration: 2
