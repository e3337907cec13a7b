# exit: 2
# error: trajkit: error: tests/cli/bad/design_tracking_period.yaml:10:17: key 'control_period': expected a positive number, got 0
kind: design.robot_tracking
robot: planar2r
reference:
  start: [0, 0]
  via: [[1, 0.5]]
  qd_max: 2.0
  qdd_max: 8.0
control_period: 0
weights: {Q: 1000, R: 0.01}
initial_offset: {q: [0.01, 0.01]}
