# exit: 2
# error: trajkit: error: tests/cli/bad/design_N_nonconvex.yaml:7:39: key 'weights.N': expected a cross weight N with [Q N; N^T R] positive semidefinite (a convex cost), but its smallest eigenvalue is -1
kind: design.lqr
system:
  A: [[0, 1], [0, 0]]
  B: [[0], [1]]
weights: {Q: {diag: [1, 1]}, R: 1, N: [[2], [0]]}
