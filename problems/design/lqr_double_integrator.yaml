name: lqr_double_integrator
description: >
  spec/50 REF-G1 — continuous LQ for the double integrator, Q = I, R = 1:
  S = [[sqrt3, 1], [1, sqrt3]], K = (1, sqrt3), poles -0.866025403784 ± 0.5j.
kind: design.lqr
system:
  A: [[0, 1], [0, 0]]
  B: [[0], [1]]
weights: {Q: {diag: [1, 1]}, R: 1}
