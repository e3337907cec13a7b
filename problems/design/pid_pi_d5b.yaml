name: pid_pi_d5b
description: >
  spec/50 REF-D5b — PI by projective control (D.111)-(D.114): K_1 = (10, 17, 2) for
  x_1 = [integral of y; x] places {-1, -2, -5}; keeping {-1, -2} gives A_I = 6, A_P = 11 and
  the closed loop {-1, -2, -3} (residual -3).
kind: design.pid
structure: pi
system:
  A: [[0, 1], [0, -6]]
  B: [[0], [1]]
  C: [[1, 0]]
K: [[10, 17, 2]]
keep: [-1, -2]
