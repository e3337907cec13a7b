kind: plan.joint
description: >
  Joint-space planning with a moving conveyor (book 4.4.2, Paul's method, spec/30 S5.3): the
  approach and grasp goals ride on a box carried by the belt; at every replanning the goals are
  solved for the predicted belt travel and the joints follow q(t) = P(t) + k (s(t) - s1), with
  the corrected replanning step [FIX-E4]. The belt runs at constant speed, so the prediction is
  exact and each unit's own function meets its goal on the moving box exactly at its T (T-J6);
  during the stop on the box the secant k leaves a sub-millimetre error.
robot: puma560
start: {deg: [0, -100, 170, 0, 60, 0]}
blend: quartic
conveyor:
  origin: [-0.50, -0.35, -0.40]
  direction: [0, 1, 0]
  motion: {s0: 0, v: 0.04}
conveyor_policy: corrected
via_points:
  - label: approach
    coord: &box {on_conveyor: {p: [0, 0.05, 0]}}
    pos: {p: [0, 0, 0.12], R: {euler_zyz: {deg: [-180, 160, -180]}}}
  - label: grasp
    coord: *box
    pos: {p: [0, 0, 0.03], R: {euler_zyz: {deg: [-180, 170, -180]}}}
    exact: true
  - {label: lift, q: {deg: [10, -105, 165, 5, 55, -10]}}
sampling: {period: 0.01}
