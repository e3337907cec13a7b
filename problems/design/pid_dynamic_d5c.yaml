name: pid_dynamic_d5c
description: >
  spec/50 REF-D5c — dynamic compensator, p = 1 (D.79)-(D.110): K = (8, 10, 4) places
  {-1, -2, -3}; Lambda_p = {-1}, Lambda_m = {-2}; N = (-2, 4), A_r = [[2, 1], [-5, -2]]
  (static residual +-j), B0 = (1, -3); P0 = -5/6 places -0.5, eig(A_r1) = {-0.5, -1/3};
  L = -5, D = 5/6, H = -11/6, N_m = (-7/6, 3/2), N_p = (1/6, -1/2); z' = -11/6 z + 5/6 y,
  u = 1/3 z - 7/3 y; closed loop {-2, -1, -0.5, -1/3}.
kind: design.pid
structure: dynamic
system:
  A: [[0, 1, 0], [0, 0, 1], [2, -1, -2]]
  B: [[0], [0], [1]]
  C: [[1, 0, 0]]
poles: [-1, -2, -3]
keep: [-2]
compensator_poles: [-1]
residual_targets: [-0.5]
