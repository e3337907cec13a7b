name: kalman_bucy
description: >
  Continuous Kalman-Bucy filter for the double integrator with force noise through G = (0, 1)':
  Qn = 1, Rn = 1 gives P = [[sqrt2, 1], [1, sqrt2]], L = (sqrt2, 1)' (the dual of REF-G1's LQR).
kind: design.kalman
system:
  A: [[0, 1], [0, 0]]
  C: [[1, 0]]
noise: {G: [[0], [1]], Qn: 1, Rn: 1}
