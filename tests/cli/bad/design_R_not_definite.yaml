# exit: 2
# error: trajkit: error: tests/cli/bad/design_R_not_definite.yaml:7:33: key 'weights.R': expected the input weight R to be positive definite, but its smallest eigenvalue is 0
kind: design.lqr
system:
  A: [[0, 1], [0, 0]]
  B: [[0], [1]]
weights: {Q: {diag: [1, 1]}, R: 0}
