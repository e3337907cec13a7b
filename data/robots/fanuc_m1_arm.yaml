# Fanuc M1 cylindrical arm (Table 1.1, Ex. 1.11): T R T, a2 = 0.2 m.
name: fanuc_m1_arm
description: Fanuc M1 cylindrical arm (Table 1.1), T R T, a2 = 0.2 m
joints:
  - dh: {theta: 0, d: 0, a: 0, alpha: 0}
    variable: d
    limits: {q: [0, 1.0]}
  - dh: {theta: 0, d: 0, a: 0.2, alpha: {deg: -90}}
  - dh: {theta: 0, d: 0, a: 0, alpha: 0}
    variable: d
    limits: {q: [0, 0.8]}
