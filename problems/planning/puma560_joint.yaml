kind: plan.joint
description: >
  Joint-space planning on the PUMA 560 (book 4.4.1) with parabolic blends (discontinuous
  acceleration, tau = max qd_max/qdd_max by (4.18)/(4.44)): via points as joint vectors and as
  tool frames solved by inverse geometry on the branch nearest the previous point, one point
  passed exactly, one segment with a prescribed passage time; the book's sampling (every
  segment ends exactly on its switch instant).
robot: puma560                      # limits default to the robot file's qd/qdd per joint
start: {deg: [0, -100, 170, 0, 60, 0]}
blend: parabolic
via_points:
  - {label: lift, q: {deg: [20, -110, 160, 10, 50, -20]}}
  - {label: over, pos: {p: [-0.45, 0.10, -0.15], R: {euler_zyz: {deg: [-160, 130, 180]}}}}
  - {label: down, pos: {p: [-0.45, 0.10, -0.30], R: {euler_zyz: {deg: [-160, 140, 170]}}}, exact: true}
  - {label: back, q: {deg: [0, -100, 170, 0, 60, 0]}, time: 5.0}   # nominal passage at 5 s
sampling: {period: 0.01, mode: book}
