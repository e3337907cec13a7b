# exit: 1
# error: trajkit: numerical failure: tests/cli/bad/plan_via_out_of_reach.yaml:8:23: key 'via_points[1].pos': via point 1 ('far') is out of reach at t = 4.2525 s: tool frame p = (-1.5, 0, -0.2): unreachable: puma560 inverse: branches d1=-1: the wrist centre is out of the arm's reach; branches d1=+1: the wrist centre is out of the arm's reach
kind: plan.cartesian
robot: puma560
start: {deg: [0, -100, 170, 0, 60, 0]}
via_points:
  - {label: near, pos: {p: [-0.50, -0.05, -0.20], R: {euler_zyz: {deg: [-160, 120, -170]}}}}
  - {label: far, pos: {p: [-1.50, 0.0, -0.20], R: {euler_zyz: {deg: [-160, 120, -170]}}}}
