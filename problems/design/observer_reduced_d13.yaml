name: observer_reduced_d13
description: >
  spec/50 REF-D3 (b) — C = [e1'; e2'], d = (1, 3), P_0 = 1, P_2 = s^2 + 9 s + 20 (poles -4, -5):
  F = [[0, -20], [1, -9]], G = [[1, -102], [0, -22]], H = (1, 0)'.
kind: design.observer
type: reduced
system:
  A: [[0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1], [1, -2, 3, -4]]
  B: [[0], [0], [0], [1]]
  C: [[1, 0, 0, 0], [0, 1, 0, 0]]
poles: [-4, -5]
