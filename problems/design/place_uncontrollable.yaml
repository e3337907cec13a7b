name: place_uncontrollable
description: >
  spec/50 REF-D2d — A = diag(-1, -2, 1), b = (1, 1, 0)': only sigma_r = 2 poles can be placed,
  {-3, -4}; the mode +1 is fixed. K_book = (-6, 2, 0), eig(A + B K_book) = {-3, -4, +1}.
kind: design.place
system:
  A: {diag: [-1, -2, 1]}
  B: [[1], [1], [0]]
poles: [-3, -4]
method: luenberger
