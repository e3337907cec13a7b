name: pid_generalised_fixes_pi
description: >
  Generalised PID (D.122) for the unstable PI of pid_pi_unstable.yaml: p = dim z_1 = 1 cannot
  stabilise the residual (rank B0 + rank A_12 - 1 = 1 pole, and no P0 works), p = 2
  (Lambda_p = {-3, -4}) places both residual poles at the default targets -6, -8; closed loop
  {-1, -2, -3, -4, -6, -8}.
kind: design.pid
structure: generalised
system:
  A: [[0, 1, 0], [0, 0, 1], [2, -1, -2]]
  B: [[0], [0], [1]]
  C: [[1, 0, 0]]
poles: [-1, -2, -3, -4]
keep: [-1, -2]
