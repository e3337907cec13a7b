name: lqr_cross_term
description: >
  Continuous LQ with a cross weight N (cost x'Qx + u'Ru + 2x'Nu) on a two-input, three-state
  model; Schur solver. Checked against the N = 0 reduction A - B R^-1 N', Q - N R^-1 N'.
kind: design.lqr
system:
  A: [[0, 1, 0], [0, 0, 1], [-1, -2, -3]]
  B: [[0, 0], [1, 0], [0, 1]]
weights:
  Q: [[4, 1, 0], [1, 2, 0], [0, 0, 1]]
  R: [[2, 0.5], [0.5, 1]]
  N: [[0.5, 0], [0, 0.2], [0.1, 0.1]]
method: schur
