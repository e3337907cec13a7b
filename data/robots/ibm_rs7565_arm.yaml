# IBM RS-7565 Cartesian arm (Table 1.1, Ex. 1.10): T T T, q1 = a1 (a joint along x).
name: ibm_rs7565_arm
description: IBM RS-7565 Cartesian arm (Table 1.1), T T T with q1 = a1
joints:
  - dh: {theta: 0, d: 0, a: 0, alpha: {deg: -90}}
    variable: a
    limits: {q: [0, 1.0]}
  - dh: {theta: 0, d: 0, a: 0, alpha: {deg: 90}}
    variable: d
    limits: {q: [0, 1.0]}
  - dh: {theta: 0, d: 0, a: 0, alpha: 0}
    variable: d
    limits: {q: [0, 1.0]}
