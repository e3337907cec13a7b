kind: plan.cartesian
description: >
  Taylor's pursuit on a moving conveyor (book 4.5.1, spec/30 S7.2, corrected (4.67) [FIX-E2]):
  every 10 ms the commanded pose moves a fraction of the way toward a target that runs from the
  previous goal to the next one on the belt, so it follows the moving box without prediction;
  the final pose error is not zero but shrinks with the sampling period (T-C8). The belt runs,
  then stops from 2 s. Rates come from differences of the samples; the pursuit's velocity steps
  (it starts from rest with a finite velocity) give second differences above the joints'
  acceleration limits, which result.json reports (joints.within_limits: false).
robot: puma560
start: {deg: [0, -100, 170, 0, 60, 0]}
pursuit: true
limits: {v_max: 0.25, a_max: 1.0, w_max: 1.0, e_max: 4.0}
conveyor:
  origin: [-0.50, -0.35, -0.40]
  direction: [0, 1, 0]
  motion: {s0: 0, v: 0.04, stop_at: 2.0, decel: 0.1}   # runs at 0.04 m/s, stops from t = 2 s
via_points:
  - label: approach
    coord: &box {on_conveyor: {p: [0, 0.05, 0]}}
    pos: {p: [0, 0, 0.12], R: {euler_zyz: {deg: [-180, 160, -180]}}}
  - label: grasp
    coord: *box
    pos: {p: [0, 0, 0.03], R: {euler_zyz: {deg: [-180, 170, -180]}}}
hold: 0.5
sampling: {period: 0.01}
