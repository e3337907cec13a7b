name: observer_reduced_d22
description: >
  spec/50 REF-D3 (a) — A of REF-D2b, b = e4, C = [e1'; e4'], observability indices d = (2, 2),
  P_1 = s + 5, P_2 = s + 6: F = diag(-5, -6), G = [[-86/3, -1/3], [8/3, -23/3]], H = (-1/3, -16/3)'.
kind: design.observer
type: reduced
system:
  A: [[0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1], [1, -2, 3, -4]]
  B: [[0], [0], [0], [1]]
  C: [[1, 0, 0, 0], [0, 0, 0, 1]]
poles: [-5, -6]
