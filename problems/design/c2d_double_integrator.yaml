name: c2d_double_integrator
description: spec/50 REF-F4 — singular A (double integrator), dt = 0.1 - Phi = [[1, 0.1], [0, 1]], Gamma = (0.005, 0.1)'.
kind: design.c2d
system:
  A: [[0, 1], [0, 0]]
  B: [[0], [1]]
dt: 0.1
