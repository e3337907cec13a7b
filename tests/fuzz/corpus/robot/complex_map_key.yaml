# Unimate 4000B spherical arm (Table 1.1, Ex. 1.12): R R T.
name: unimate_4000b_arm
description: Unimate 4000B spherical arm (Table 1.1), R R T
joints:
  - dh: {theta: 0,theta: 0, d: 0, a: 0, alpha: {deg: 90}}
? - dh: {theta: 0, d: 0, a: 0, alpha: 0}
    variable: d
    limits: {q: [0.2, 1.2]}
