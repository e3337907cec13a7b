name: dlqr_double_integrator
description: >
  spec/50 REF-G2 — the sampled double integrator (dt = 0.1), Q = I, R = 1:
  K = (0.917074563114, 1.635596185047), eig(A - BK) = 0.915927504340 ± 0.045853692377j.
kind: design.lqr
system:
  A: [[1, 0.1], [0, 1]]
  B: [[0.005], [0.1]]
  dt: 0.1
weights: {Q: {diag: [1, 1]}, R: 1}
