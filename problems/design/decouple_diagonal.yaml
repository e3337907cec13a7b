name: decouple_diagonal
description: >
  spec/50 REF-E3 cross-check — x' = diag(-1, -2) x + M u, y = x with M = [[1, 1], [1, 2]];
  psi_i = s + 3, s + 4 and lambda_i = 1 give the book-form gain K_book = [[-4, 2], [2, -2]] (= F~ of
  REF-E3; K = -K_book) and L = M^-1 = [[2, -1], [-1, 1]].
kind: design.decouple
system:
  A: {diag: [-1, -2]}
  B: [[1, 1], [1, 2]]
  C: {diag: [1, 1]}
channel_poles: [[-3], [-4]]
static_gain: [1, 1]
