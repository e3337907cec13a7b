# exit: 1
# error: trajkit: numerical failure: CARE: no stabilising solution: (A,B) is not stabilisable: mode(s) {1} of A − BR⁻¹Nᵀ with Re λ ≥ 0 are uncontrollable
kind: design.lqr
system:
  A: {diag: [1, -1]}
  B: [[0], [1]]
weights: {Q: {diag: [1, 1]}, R: 1}
