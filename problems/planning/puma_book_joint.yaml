kind: plan.joint
description: >
  The book's simplified PUMA 560 (Ex. 1.19-1.20) planned in joint space (4.4.1) through tool
  frames solved by its closed-form inverse geometry, quartic blends, a minimum segment time;
  the robot file has no velocity limits, so they are given here.
robot: puma_book
start: {deg: [0, 30, 60, 0, 40, 0]}
limits:
  qd_max: [1.5, 1.5, 1.5, 3, 3, 3]        # rad/s
  qdd_max: 4                              # rad/s², every joint
via_points:
  - {label: A, q: {deg: [20, 40, 50, 10, 50, -10]}}
  - {label: B, pos: {p: [0.84, 0.007, -0.287], R: {euler_zyz: {deg: [-5, 134.8, 17.1]}}}, T_min: 3.0}
  - {label: C, q: {deg: [-15, 20, 70, -10, 30, 20]}, duration: 2.5}
