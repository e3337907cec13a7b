name: pid_projective_d5a
description: >
  spec/50 REF-D5a — static projective control (D.71)-(D.78): K = (6, -1) places {-2, -3};
  keeping lambda = -2 (X_m = (1, -2)) gives u = -8 y, eig(A~) = {-2, -4}, N = -2, A_r = -4.
kind: design.pid
structure: projective
system:
  A: [[0, 1], [0, -6]]
  B: [[0], [1]]
  C: [[1, 0]]
poles: [-2, -3]
keep: [-2]
