# exit: 2
# error: trajkit: error: tests/cli/bad/design_Q_indefinite.yaml:7:14: key 'weights.Q': expected the state weight Q to be positive semidefinite, but its smallest eigenvalue is -1
kind: design.lqr
system:
  A: [[0, 1], [0, 0]]
  B: [[0], [1]]
weights: {Q: [[1, 2], [2, 1]], R: 1}
