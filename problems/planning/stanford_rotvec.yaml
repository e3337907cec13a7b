kind: plan.cartesian
description: >
  The Stanford arm (R R T + Euler wrist) on straight Cartesian lines through three goal frames
  with the rotation-vector quartic (book 4.5.2); joint 3 is prismatic, so the start is written
  in radians and metres.
robot: stanford
start: [0.174533, -1.047198, 0.5, 0.0, 0.698132, 0.0]     # rad, rad, m, rad, rad, rad
orientation: rotvec_quartic
limits: {v_max: 0.3, a_max: 1.0, w_max: 1.0, e_max: 3.0}
via_points:
  - {label: A, pos: {p: [-0.473, -0.10, 0.386], R: {euler_zyz: {deg: [126.5, 15.3, -93.5]}}}}
  - {label: B, pos: {p: [-0.42, -0.157, 0.154], R: {euler_zyz: {deg: [-99.8, 13.5, 165.6]}}}}
  - {label: C, pos: {p: [-0.542, 0.15, 0.096], R: {euler_zyz: {deg: [180, 35, 180]}}}}
