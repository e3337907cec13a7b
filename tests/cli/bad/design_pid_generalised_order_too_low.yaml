# exit: 1
# error: trajkit: numerical failure: generalised PID (D.122): no p = dim z_1 in 1..1 gave a residual spectrum eig(A_r1) with Re < 0; best max Re = 2.35294 at p = 1; through P_0 only rank B_0 + rank A_12 - 1 poles can be placed (p = 1: 1 + 1 - 1)
kind: design.pid
structure: generalised
system:
  A: [[0, 1, 0], [0, 0, 1], [2, -1, -2]]
  B: [[0], [0], [1]]
  C: [[1, 0, 0]]
poles: [-1, -2, -3, -4]
keep: [-1, -2]
max_order: 1
