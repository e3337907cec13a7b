# SCARA arm (Table 1.1, Ex. 1.14): T R R, a2 = 0.4 m, a3 = 0.3 m.
name: scara_arm
description: SCARA arm (Table 1.1), T R R, a2 = 0.4 m, a3 = 0.3 m
joints:
  - dh: {theta: 0, d: 0, a: 0, alpha: 0}
    variable: d
    limits: {q: [0, 0.5]}
  - dh: {theta: 0, d: 0, a: 0.4, alpha: 0}
  - dh: {theta: 0, d: 0, a: 0.3, alpha: 0}
