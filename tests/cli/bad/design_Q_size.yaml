# exit: 2
# error: trajkit: error: tests/cli/bad/design_Q_size.yaml:7:14: key 'weights.Q': expected the state weight Q of size 2x2, got 3x3
kind: design.lqr
system:
  A: [[0, 1], [0, 0]]
  B: [[0], [1]]
weights: {Q: {diag: [1, 1, 1]}, R: 1}
