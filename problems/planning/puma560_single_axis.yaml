kind: plan.cartesian
description: >
  Book 4.5.1 with one time-varying rotation axis ((4.54), (4.58a)) and parabolic blends\n  (discontinuous acceleration) on the PUMA 560.
robot: puma560
start: {deg: [0, -100, 170, 0, 60, 0]}     # at rest; tool at (-0.474, -0.150, -0.259)
blend: parabolic
orientation: single_axis
limits: {v_max: 0.2, a_max: 1.0, w_max: 1.0, e_max: 4.0}
via_points:                                # goal tool frames in the base frame
  - {label: approach, pos: {p: [-0.55, -0.05, -0.20], R: {euler_zyz: {deg: [-160, 120, -170]}}}}
  - {label: above,    pos: {p: [-0.45,  0.10, -0.15], R: {euler_zyz: {deg: [-150, 140, 160]}}}}
  - {label: place,    pos: {p: [-0.45,  0.10, -0.30], R: {euler_zyz: {deg: [-150, 150, 140]}}}, exact: true}
  - {label: retreat,  pos: {p: [-0.40, -0.25, -0.25], R: {euler_zyz: {deg: [160, 125, -150]}}}}
sampling: {period: 0.01}
