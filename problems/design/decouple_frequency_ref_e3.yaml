name: decouple_frequency_ref_e3
description: >
  spec/50 REF-E3 — Wolovich's partial-state feedback decoupling of W = diag(1/(s+1), 1/(s+2)) M,
  M = [1 1; 1 2] (realised as xdot = diag(-1, -2) x + M u, y = x): P_d = diag(s+3, s+4) gives
  G = M^-1 = [2 -1; -1 1] and the closed loop diag(1/(s+3), 1/(s+4)). trajkit's minimal
  factorisation is R = M, P = [s -2; 1 s+3], the spec's R = I, P = M^-1 diag(s+1, s+2) times the
  unimodular U = M, so its F = -2 I is the spec's F = M^-1 diag(-2, -2) = [-4 2; 2 -2] times U.
kind: design.decouple
method: frequency
system:
  A: [[-1, 0], [0, -2]]
  B: [[1, 1], [1, 2]]
  C: [[1, 0], [0, 1]]
channel_poles: [[-3], [-4]]
