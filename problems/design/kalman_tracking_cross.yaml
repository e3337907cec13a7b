name: kalman_tracking_cross
description: >
  spec/50 REF-H — the same data with S = (0.001, 0)': P = [[0.004442026680, 0.012017498359],
  [0.012017498359, 0.055284189083]], L = (0.460030760425, 0.832119938916)'. Doubling solver.
kind: design.kalman
system:
  A: [[1, 0.1], [0, 1]]
  C: [[1, 0]]
  dt: 0.1
noise: {Qn: {diag: [1.0e-4, 1.0e-2]}, Rn: 0.01, Nn: [[0.001], [0]]}
method: doubling
