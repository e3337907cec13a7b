# exit: 2
# error: trajkit: error: tests/cli/bad/design_tracking_Q_size.yaml:11:14: key 'weights.Q': expected the state weight Q of size 4x4, got 3x3
kind: design.robot_tracking
robot: planar2r
reference:
  start: [0, 0]
  via: [[1, 0.5]]
  qd_max: 2.0
  qdd_max: 8.0
control_period: 0.005
weights: {Q: {diag: [1, 1, 1]}, R: 0.01}
initial_offset: {q: [0.01, 0.01]}
