name: kalman_scalar
description: spec/50 REF-H — scalar A = C = Q = R = 1, S = 0; P = 1.618033988750, L = 0.618033988750 (REF-G2 by duality).
kind: design.kalman
system: {A: 1, C: 1, dt: 1}
noise: {Qn: 1, Rn: 1}
