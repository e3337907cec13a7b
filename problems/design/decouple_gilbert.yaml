name: decouple_gilbert
description: >
  spec/50 REF-D4 — Gilbert decoupling with a non-minimum-phase zero (s = 1) and a fixed mode
  (s = -2): psi_1 = (s + 3)(s + 4), psi_2 = s + 5, unit static gain. K_book =
  [[-10, 0, 0, -20], [1, -2, -4, 2]], L = diag(-12, 5), eig(A + B K_book) = {-2, -3, -4, -5}.
kind: design.decouple
system:
  A: [[2, 0, 0, 0], [0, 0, -2, -2], [-1, 2, -1, -2], [1, 0, 0, 1]]
  B: [[1, 0], [1, 1], [0, 1], [0, 0]]
  C: [[1, 0, 0, 0], [0, 0, 1, 0]]
channel_poles: [[-3, -4], [-5]]
