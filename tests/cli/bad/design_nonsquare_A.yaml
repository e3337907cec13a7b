# exit: 2
# error: trajkit: error: tests/cli/bad/design_nonsquare_A.yaml:5:6: key 'system.A': expected a square state matrix A, got 2x3
kind: design.lqr
system:
  A: [[0, 1, 0], [0, 0, 1]]
  B: [[0], [1]]
weights: {Q: {diag: [1, 1]}, R: 1}
