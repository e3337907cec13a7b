name: place_robust
description: >
  Robust eigenstructure assignment (Kautsky-Nichols-Van Dooren) on REF-D2c's model with the
  poles {-1, -2, -3, -4} (method auto picks it): the same spectrum as the Luenberger method
  with a better-conditioned closed-loop eigenvector matrix; discrete-time use is the same algebra.
kind: design.place
system:
  A: [[1, 2, 0, 1], [0, -1, 1, 0], [2, 0, 0, 1], [1, 1, -1, 0]]
  B: [[1, 0], [0, 0], [0, 1], [1, 1]]
  C: [[1, 0, 0, 0], [0, 0, 1, 0]]
poles: [-1, -2, -3, -4]
