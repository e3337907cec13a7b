name: place_luenberger_complex
description: >
  spec/50 REF-D2c with complex poles {-1 ± j, -2 ± 2j}: K_book = [[0, 0.5, -0.5, 0], [-18, -25, 3, -9]].
kind: design.place
system:
  A: [[1, 2, 0, 1], [0, -1, 1, 0], [2, 0, 0, 1], [1, 1, -1, 0]]
  B: [[1, 0], [0, 0], [0, 1], [1, 1]]
poles: [{re: -1, im: 1}, {re: -1, im: -1}, {re: -2, im: 2}, {re: -2, im: -2}]
method: luenberger
