# exit: 1
# error: trajkit: numerical failure: tests/cli/bad/plan_unreachable_sample.yaml:8:5: key 'via_points[1]': Cartesian path unreachable at t = 2.77 s (segment toward via point 'right'), T_0m p = (-0.137749, -0.050333, -0.200195) m, rotation vector = (0.392701, -2.23471, 1.34238e-06) rad: inverse geometry unreachable (puma560 inverse: the wrist centre is closer than |d2 + d3| to the z0 axis)
kind: plan.cartesian
robot: puma560
start: {deg: [0, -100, 170, 0, 60, 0]}
via_points:
  - {label: left, pos: {p: [-0.40, -0.05, -0.20], R: {euler_zyz: {deg: [-170, 130, 170]}}}}
  - {label: right, pos: {p: [0.40, -0.05, -0.20], R: {euler_zyz: {deg: [-170, 130, 170]}}}}
