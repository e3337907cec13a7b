# exit: 2
# error: trajkit: error: tests/cli/bad/design_Q_not_symmetric.yaml:8:6: key 'weights.Q': expected the state weight Q to be symmetric (||M - M^T||_F = 0.7071067812)
kind: design.lqr
system:
  A: [[0, 1], [0, 0]]
  B: [[0], [1]]
weights:
  Q: [[1, 0.5], [0, 1]]
  R: 1
