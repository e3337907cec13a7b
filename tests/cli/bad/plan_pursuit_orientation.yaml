# exit: 2
# error: trajkit: error: tests/cli/bad/plan_pursuit_orientation.yaml:7:14: key 'orientation': 'orientation' does not apply to the pursuit (pursuit: true, book 4.5.1)
kind: plan.cartesian
robot: puma560
start: {deg: [0, -100, 170, 0, 60, 0]}
pursuit: true
orientation: paul
via_points:
  - {pos: {p: [-0.50, -0.05, -0.20], R: {euler_zyz: {deg: [-160, 120, -170]}}}}
