name: lqr_second_order
description: >
  spec/50 REF-G1 — A = [[0, 1], [-2, -3]], Q = diag(10, 1), R = 0.5:
  K = (2.898979485566, 1.098531318794) (K_1 = 2 sqrt6 - 2), poles -2.049265659397 ± 0.836355033932j.
  Solved by the book's Hamiltonian iteration (G.15)-(G.19) as a cross-check of the Schur solver.
kind: design.lqr
system:
  A: [[0, 1], [-2, -3]]
  B: [[0], [1]]
weights: {Q: {diag: [10, 1]}, R: 0.5}
method: book_iteration
