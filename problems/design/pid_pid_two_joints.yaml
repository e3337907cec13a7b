name: pid_pid_two_joints
description: >
  PID (D.115)-(D.121) for two coupled joints M q'' + D_v q' = tau, y = q (n = 2m = 4), with the
  LQ gain K_1 on x_1 = [integral of q; q; q']: for n = 2m the 3m kept eigenvalues are all of
  them, so the PID realises the state feedback exactly (empty residual spectrum, D.119).
  M = [[2, 0.5], [0.5, 1]], D_v = [[0.4, 0.1], [0.1, 0.2]].
kind: design.pid
structure: pid
system:
  A: [[0, 0, 1, 0], [0, 0, 0, 1], [0, 0, -0.2, 0], [0, 0, 0, -0.2]]     # -M^-1 D_v = -0.2 I
  B: [[0, 0], [0, 0], [0.5714285714285714, -0.2857142857142857], [-0.2857142857142857, 1.142857142857143]]     # M^-1
  C: [[1, 0, 0, 0], [0, 1, 0, 0]]
weights: {Q: {diag: [10, 10, 1, 1, 1, 1]}, R: {diag: [1, 1]}}
keep: dominant
