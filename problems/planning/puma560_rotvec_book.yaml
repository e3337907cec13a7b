kind: plan.cartesian
description: >
  The rotation-vector quartic of book 4.5.2 on the PUMA 560 sampled in the book's way
  (spec/30 S5.2 [IMPL], sampling mode book): every segment starts exactly on its replanning
  instant T - tau, steps by the period inside and shortens its last step onto the next switch.
  The exact goal 'place' has a minimum arrival time T_min; the stop on it still takes 2 tau
  (S3.2), and the final pose is held for 0.25 s.
robot: puma560
start: {deg: [0, -100, 170, 0, 60, 0]}     # at rest; tool at (-0.474, -0.150, -0.259)
orientation: rotvec_quartic
limits: {v_max: 0.2, a_max: 1.0, w_max: 1.0, e_max: 4.0}
via_points:                                # goal tool frames in the base frame
  - {label: approach, pos: {p: [-0.55, -0.05, -0.20], R: {euler_zyz: {deg: [-160, 120, -170]}}}}
  - {label: above,    pos: {p: [-0.45,  0.10, -0.15], R: {euler_zyz: {deg: [-150, 140, 160]}}}}
  - {label: place,    pos: {p: [-0.45,  0.10, -0.30], R: {euler_zyz: {deg: [-150, 150, 140]}}}, exact: true, T_min: 1.0}
  - {label: retreat,  pos: {p: [-0.40, -0.25, -0.25], R: {euler_zyz: {deg: [160, 125, -150]}}}}
hold: 0.25
sampling: {period: 0.01, mode: book}
