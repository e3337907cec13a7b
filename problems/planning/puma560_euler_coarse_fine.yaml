kind: plan.cartesian
description: >
  Orientation by Euler ZYZ angles blended as fictitious joints (book 4.5 (i), Example 4.1) with\n  quartic blends, and the book's coarse/fine scheme: the planner and inverse geometry every\n  50 ms, the joint processors extrapolating linearly every 10 ms (book 4.5.2).
robot: puma560
start: {deg: [0, -100, 170, 0, 60, 0]}     # at rest; tool at (-0.474, -0.150, -0.259)
blend: quartic
orientation: euler_zyz
limits: {v_max: 0.2, a_max: 1.0, w_max: 1.0, e_max: 4.0}
via_points:                                # goal tool frames in the base frame
  - {label: approach, pos: {p: [-0.55, -0.05, -0.20], R: {euler_zyz: {deg: [-160, 120, -170]}}}}
  - {label: above,    pos: {p: [-0.45,  0.10, -0.15], R: {euler_zyz: {deg: [-150, 140, 160]}}}}
  - {label: place,    pos: {p: [-0.45,  0.10, -0.30], R: {euler_zyz: {deg: [-150, 150, 140]}}}, exact: true}
  - {label: retreat,  pos: {p: [-0.40, -0.25, -0.25], R: {euler_zyz: {deg: [160, 125, -150]}}}}
sampling: {period: 0.01, mode: coarse_fine, coarse_period: 0.05}
