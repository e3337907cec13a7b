# exit: 2
# error: trajkit: error: tests/cli/bad/topp_limit_length.yaml:5:18: key 'limits.qd_max': expected a list of 2 numbers, got 3
kind: optimize.path_timing
path: {type: line, from: [0, 0], to: [1, 1]}
limits: {qd_max: [1, 1, 1], qdd_max: [2, 2]}
