name: observer_reduced_d4
description: >
  spec/50 REF-D3 (c) — C = e1', d = (4), P_3 = s^3 + 6 s^2 + 11 s + 6 (poles -1, -2, -3):
  F = [[0, 0, -6], [1, 0, -11], [0, 1, -6]], G = (-11, -18, 2)', H = (1, 0, 0)'.
kind: design.observer
type: reduced
system:
  A: [[0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1], [1, -2, 3, -4]]
  B: [[0], [0], [0], [1]]
  C: [[1, 0, 0, 0]]
poles: [-1, -2, -3]
