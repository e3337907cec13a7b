name: kalman_scalar_cross
description: spec/50 REF-H — scalar with cross-covariance S = 0.5; P = sqrt3/2 = 0.866025403784, L = sqrt3 - 1.
kind: design.kalman
system: {A: 1, C: 1, dt: 1}
noise: {Qn: 1, Rn: 1, Nn: 0.5}
