name: pid_generalised_two_joints
description: >
  Generalised PID (D.122) for two coupled joints (the plant of pid_pid_two_joints.yaml) with
  the LQ gain K_1 on x_1 = [integral of q; q; q']. Keeping the four dominant eigenvalues (two
  complex pairs) in a plain PI leaves two unstable residual poles (static_residual); p = 1
  cannot move them (B0 is an eigenvector of A_r), p = 2 places them at -3, -4 (Re <= -2.5).
kind: design.pid
structure: generalised
system:
  A: [[0, 0, 1, 0], [0, 0, 0, 1], [0, 0, -0.2, 0], [0, 0, 0, -0.2]]     # -M^-1 D_v = -0.2 I
  B: [[0, 0], [0, 0], [0.5714285714285714, -0.2857142857142857], [-0.2857142857142857, 1.142857142857143]]     # M^-1
  C: [[1, 0, 0, 0], [0, 1, 0, 0]]
weights: {Q: {diag: [10, 10, 1, 1, 1, 1]}, R: {diag: [1, 1]}}
keep: dominant
residual_targets: [-3, -4]
residual_bound: -2.5
