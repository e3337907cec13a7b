# exit: 2
# error: trajkit: error: tests/cli/bad/optimize_limit_wrong_length.yaml:6:11: key 'limits.qd_max': expected a list of 6 numbers, got 5
kind: optimize.trajectory
robot: puma560
limits:
  qd_max: [3, 3, 3, 6, 6]
start: {q: [0, 0, 0, 0, 0, 0]}
goal: {q: [0.1, 0, 0, 0, 0, 0]}
