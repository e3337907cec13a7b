name: place_luenberger_d31
description: >
  spec/50 REF-D2b — controllability indices d = (3, 1), poles {-1, -2, -3, -4}, the book's
  Luenberger-form method: K_book = [[0, 2, -3, 4], [-10, -25, -50, -35]], K = -K_book.
kind: design.place
system:
  A: [[0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1], [1, -2, 3, -4]]
  B: [[0, 1], [0, 0], [0, 0], [1, 0]]
poles: [-1, -2, -3, -4]
method: luenberger
