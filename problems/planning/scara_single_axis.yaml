kind: plan.cartesian
description: >
  The SCARA arm (T R R + roll, 4 joints): straight lines with the tool turning about z, single
  axis orientation (4.58a) with quartic blends; joint rates by consistent differentiation of
  the inverse geometry (a 4-joint Jacobian is not square).
robot: scara
start: [0.2, 0.523599, 1.047198, 0.174533]   # m, rad, rad, rad
orientation: single_axis
limits: {v_max: 0.25, a_max: 1.0, w_max: 1.0, e_max: 4.0}
via_points:
  - {label: A, pos: {p: [0.257, 0.606, 0.1], R: {euler_zyz: {deg: [0, 0, 70]}}}}
  - {label: B, pos: {p: [0.394, 0.369, 0.3], R: {euler_zyz: {deg: [0, 0, 120]}}}}
sampling: {period: 0.02}
