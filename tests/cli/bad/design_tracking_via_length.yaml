# exit: 2
# error: trajkit: error: tests/cli/bad/design_tracking_via_length.yaml:7:9: key 'reference.via[0]': expected a list of 2 numbers, got 3
kind: design.robot_tracking
robot: planar2r
reference:
  start: [0, 0]
  via: [[1, 0.5, 2]]
  qd_max: 2.0
  qdd_max: 8.0
control_period: 0.005
weights: {Q: 1000, R: 0.01}
initial_offset: {q: [0.01, 0.01]}
