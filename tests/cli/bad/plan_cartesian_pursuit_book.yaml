# exit: 2
# error: trajkit: error: tests/cli/bad/plan_cartesian_pursuit_book.yaml:20:32: key 'sampling.mode': mode: book does not apply to the pursuit (pursuit: true steps by the fixed period; use mode: fixed)
kind: plan.cartesian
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
sampling: {period: 0.01, mode: book}
