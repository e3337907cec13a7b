name: place_siso
description: >
  spec/50 REF-D2a — A = [[0, 1], [-2, -3]], b = (0, 1)', poles {-4, -5}:
  K = (18, 6) (book K_book = (-18, -6)); with C = (1, 0) the reference gain (D.37a) is L = 20.
kind: design.place
system:
  A: [[0, 1], [-2, -3]]
  B: [[0], [1]]
  C: [[1, 0]]
poles: [-4, -5]
method: ackermann
