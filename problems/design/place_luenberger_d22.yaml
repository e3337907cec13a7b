name: place_luenberger_d22
description: >
  spec/50 REF-D2c — indices d = (2, 2), non-trivial T, poles {-1, -2, -3, -4}:
  K_book = [[0, 0.5, -0.5, 0], [-33, -58, 10, -20]]; with C = [[1,0,0,0],[0,0,1,0]] the
  reference gain (D.37a) is L = [[0, -1], [12, 29]].
kind: design.place
system:
  A: [[1, 2, 0, 1], [0, -1, 1, 0], [2, 0, 0, 1], [1, 1, -1, 0]]
  B: [[1, 0], [0, 0], [0, 1], [1, 1]]
  C: [[1, 0, 0, 0], [0, 0, 1, 0]]
poles: [-1, -2, -3, -4]
method: luenberger
